// rigid — internal numerics: the accurate kernels behind exp, log and the Jacobians.
// Every function here is written so that an autodiff scalar (ceres::Jet) compiles:
// `using std::...;` and unqualified calls, comparisons only on values.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <cmath>
#include <cstddef>
#include <limits>

#include "rigid/common.hpp"
#include "rigid/detail/simd/lanes.hpp"

namespace rigid::detail {

/// Euclidean norm of a 3-vector without overflow or underflow: the plain formula when the
/// squared norm is a normal number far from overflow, else scaled by the largest component.
template <class T>
T stable_norm3(T x, T y, T z) {
  using std::abs;
  using std::sqrt;
  const T n2 = x * x + y * y + z * z;
  // The plain sum is exact to rounding unless a square under- or overflowed.
  const T lo = std::numeric_limits<T>::min() / epsilon<T>();
  const T hi = std::numeric_limits<T>::max() * epsilon<T>();
  if (n2 > lo && n2 < hi) return sqrt(n2);
  T m = abs(x);
  if (abs(y) > m) m = abs(y);
  if (abs(z) > m) m = abs(z);
  if (!(m > T(0)) || m == std::numeric_limits<T>::infinity()) return m;
  x /= m;
  y /= m;
  z /= m;
  return m * sqrt(x * x + y * y + z * z);
}

/// Norm of a 4-vector (w, x, y, z) without overflow or underflow, as `stable_norm3`.
template <class T>
T stable_norm4(T w, T x, T y, T z) {
  using std::abs;
  using std::sqrt;
  const T n2 = w * w + x * x + y * y + z * z;
  const T lo = std::numeric_limits<T>::min() / epsilon<T>();
  const T hi = std::numeric_limits<T>::max() * epsilon<T>();
  if (n2 > lo && n2 < hi) return sqrt(n2);
  T m = abs(w);
  if (abs(x) > m) m = abs(x);
  if (abs(y) > m) m = abs(y);
  if (abs(z) > m) m = abs(z);
  if (!(m > T(0)) || m == std::numeric_limits<T>::infinity()) return m;
  w /= m;
  x /= m;
  y /= m;
  z /= m;
  return m * sqrt(w * w + x * x + y * y + z * z);
}

/// The factor (3 - n2)/2 that scales a vector of squared norm n2 = (1 + d)^2 to norm
/// 1 - (3/2) d^2 + O(d^3): one Newton step of 1/sqrt(n2) from 1. It keeps a quaternion unit
/// to rounding when |d| < sqrt(eps), with a multiply instead of a square root and a division.
/// T is a scalar or a lane type.
template <class T>
EIGEN_ALWAYS_INLINE void unit_norm_correction(const T& n2, T& k) noexcept {
  // = (3 - n2) / 2 bit for bit (halving commutes with rounding), as one multiply-add.
  T three_halves, half;
  splat_to(three_halves, 1.5);
  splat_to(half, 0.5);
  k = three_halves - half * n2;
}

/// sin|v|/|v| from n2 = |v|^2 for n2 <= (pi/2)^2 (precondition): the Taylor polynomial
/// sum_k (-1)^k n2^k/(2k+1)! through n2^11, whose remainder is below 1e-18 relative at
/// n2 = (pi/2)^2 and below 1/25! < 1e-25 for n2 < 1 (exact to long double there, and so are
/// its derivatives under an autodiff scalar: no s/t whose derivative cancels). Pure
/// arithmetic: serves scalars and lanes (unit_exp_series, SE2's exp coefficient).
template <class T>
EIGEN_ALWAYS_INLINE T sinc_series(T n2) {
  static constexpr long double d[] = {
      -3.868170170630684037717e-23L, 1.957294106339126123085e-20L,  -8.220635246624329716956e-18L,
      2.811457254345520763199e-15L,  -7.647163731819816475901e-13L, 1.605904383682161459939e-10L,
      -2.505210838544171877505e-8L,  2.755731922398589065256e-6L,   -1.984126984126984126984e-4L,
      8.333333333333333333333e-3L,   -1.666666666666666666667e-1L,  1.0L};
  T ps = constant<T>(d[0]);
#pragma GCC unroll 16  // straight-line code, so that loops over it vectorise even at -O2
  for (int k = 1; k < 12; ++k) ps = constant<T>(d[k]) + n2 * ps;
  return ps;
}

/// Unit quaternion exp(pure(v)) = (cos|v|, sin|v| v/|v|), written into w and the factor
/// `s = sin|v|/|v|` that multiplies v, from n2 = |v|^2. Both are even in |v|, so for
/// |v| <= pi/2 (rotation angles up to pi) they are polynomials in n2: the Taylor series
/// through n2^11, whose remainder at |v| = pi/2 is below 2e-17 (cos) and 1e-18 (sinc). That
/// needs no square root, division or libm call, and loops over it vectorise. Near |v| = pi/2
/// cos is small and keeps an absolute error of about eps, which the rotation (and log's
/// atan) inherits as an absolute angle error of about 2 eps. Beyond, libm's sin and cos of
/// |v| = stable_norm3(vx, vy, vz) (n2 itself overflows for |v| > 1e154).
/// The branch-free part of `unit_exp_coefficients` for n2 <= (pi/2)^2: w = cos|v| and
/// s = sin|v|/|v| as the Taylor polynomials in n2 (see there for the error bound; s is
/// sinc_series). Pure arithmetic, so loops over it vectorise (rigid/batch.hpp).
template <class T>
void unit_exp_series(T n2, T& w, T& s) {
  // Horner in n2 of sum_k (-1)^k n2^k/(2k)!.
  static constexpr long double c[] = {-8.896791392450573286749e-22L,
                                      4.110317623312164858478e-19L,
                                      -1.561920696858622646222e-16L,
                                      4.779477332387385297438e-14L,
                                      -1.147074559772972471385e-11L,
                                      2.087675698786809897921e-9L,
                                      -2.755731922398589065256e-7L,
                                      2.480158730158730158730e-5L,
                                      -1.388888888888888888889e-3L,
                                      4.166666666666666666667e-2L,
                                      -0.5L,
                                      1.0L};
  T pc = constant<T>(c[0]);
#pragma GCC unroll 16  // straight-line code, so that loops over it vectorise even at -O2
  for (int k = 1; k < 12; ++k) pc = constant<T>(c[k]) + n2 * pc;
  w = pc;
  s = sinc_series(n2);
}

template <class T>
void unit_exp_coefficients(T n2, T& w, T& s, T vx, T vy, T vz) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (n2 <= T(2.4674)) {  // (pi/2)^2 = 2.4674011...
    unit_exp_series(n2, w, s);
  } else {
    const T n = stable_norm3(vx, vy, vz);
    w = cos(n);
    s = sin(n) / n;
  }
}

/// c w = 1 - |v|^2/(3 w^2) (n2 = |v|^2): the small-angle series of unit_log_coefficient's c,
/// times w (the callers divide by w). V is a scalar (autodiff ones included) or a lane type
/// (the batch log kernel).
template <class V>
EIGEN_ALWAYS_INLINE V unit_log_series_times_w(V n2, V w) {
  using S = lane_scalar_t<V>;
  return S(1) - n2 / (S(3) * w * w);
}

/// For a unit quaternion (w, v) with w >= 0: the factor c with log = c v, i.e.
/// c = atan(|v|/w)/|v| (the half angle over |v|). Below |v|^2 < eps the series
/// (1 - |v|^2/(3 w^2))/w is exact to rounding (next term |v|^4/5 < eps^2/5); this also
/// avoids forming |v| where |v|^2 underflows. At w = 0 (a half turn) c = (pi/2)/|v|.
template <class T>
T unit_log_coefficient(T n2, T w) {
  using std::atan;
  using std::atan2;
  using std::sqrt;
  if (n2 < epsilon<T>()) return unit_log_series_times_w(n2, w) / w;
  const T n = sqrt(n2);
  // The angles are named Ts: an autodiff quotient of a temporary would refer into it.
  if (w > T(0)) {
    const T a = atan(T(n / w));
    return a / n;
  }
  // atan2(n, 0) / n = (pi/2)/n, with the derivative in w that an autodiff scalar carries.
  const T a = atan2(n, w);
  return a / n;
}

/// (1 - cos t)/t^2 from t^2, written as sin(t/2)^2/(t^2/4)/2 so that it never cancels.
template <class T>
T one_minus_cos_over_t2(T t2) {
  using std::sin;
  using std::sqrt;
  if (t2 < epsilon<T>()) return T(0.5) - t2 / T(24);
  const T h = sqrt(t2) / T(2);
  const T sh = sin(h) / h;
  return T(0.5) * sh * sh;
}

/// (t - sin t)/t^3 from t^2. For t < 1 the Taylor series 1/3! - t^2/5! + t^4/7! - ... up to
/// t^16/19! (remainder < 1/21! < eps/6 relative); above, t - sin t loses at most a factor
/// t/(t - sin t) < 6.3 of sin's half-ulp error, i.e. a few ulp.
template <class T>
T t_minus_sin_over_t3(T t2) {
  using std::sin;
  using std::sqrt;
  if (t2 < T(1)) {
    // Horner in t^2 of sum_k (-1)^k t^(2k) / (2k+3)!.
    T r = T(1) / constant<T>(121645100408832000.0L);      // 1/19!
    r = T(1) / constant<T>(355687428096000.0L) - t2 * r;  // 1/17!
    r = T(1) / constant<T>(1307674368000.0L) - t2 * r;    // 1/15!
    r = T(1) / constant<T>(6227020800.0L) - t2 * r;       // 1/13!
    r = T(1) / constant<T>(39916800.0L) - t2 * r;         // 1/11!
    r = T(1) / constant<T>(362880.0L) - t2 * r;           // 1/9!
    r = T(1) / constant<T>(5040.0L) - t2 * r;             // 1/7!
    r = T(1) / constant<T>(120.0L) - t2 * r;              // 1/5!
    return T(1) / T(6) - t2 * r;
  }
  const T t = sqrt(t2);
  return (t - sin(t)) / (t2 * t);
}

/// One level of Estrin's scheme: the polynomial sum_i c[i] p^i (c lowest degree first) as the
/// polynomial of half the degree in p^2 with coefficients c[2i] + c[2i+1] p.
template <std::size_t N, class T>
EIGEN_ALWAYS_INLINE T estrin_reduce(const T (&c)[N], T p) noexcept {
  if constexpr (N == 1) {
    return c[0];
  } else {
    T d[(N + 1) / 2];
#pragma GCC unroll 16
    for (std::size_t i = 0; i < N / 2; ++i) d[i] = c[2 * i] + c[2 * i + 1] * p;
    if constexpr (N % 2 == 1) d[N / 2] = c[N - 1];
    const T p2 = p * p;
    return estrin_reduce(d, p2);
  }
}

/// a0 + sum_{i=1..N} hi[N - i] x^i (hi highest degree first, as the series are tabulated) by
/// Estrin's scheme: depth log2(N + 1) multiply-adds instead of Horner's N, for the series on
/// the dependency chain of SE3's log (the batch kernel and the scalar log with its
/// Jacobian). For positive x and coefficients (the use here) every
/// operation adds positive terms, so the rounding error stays a few ulp.
template <class T, std::size_t N>
EIGEN_ALWAYS_INLINE T estrin(T x, T a0, const long double (&hi)[N]) noexcept {
  T c[N + 1];
  c[0] = a0;
#pragma GCC unroll 32
  for (std::size_t i = 0; i < N; ++i) c[i + 1] = LaneConstant<T>::of(hi[N - 1 - i]);
  return estrin_reduce(c, x);
}

/// The series branch of `inverse_jacobian_coefficient`, for t^2 < 4 (precondition): pure
/// arithmetic, so loops over it vectorise (rigid/batch.hpp). Forced inline: a call left in
/// the lane loop of batch::log<SE3> stops its vectorisation.
template <class T>
EIGEN_ALWAYS_INLINE T inverse_jacobian_series(T t2) {
  static constexpr long double c[] = {
      1.455172475614864901866e-27L, 5.744790668872202445264e-26L, 2.267952452337683060311e-24L,
      8.953517427037546850403e-23L, 3.534707039629467471693e-21L, 1.395446468581252334071e-19L,
      5.509002828360229515203e-18L, 2.174868698558061873042e-16L, 8.586062056277844564136e-15L,
      3.389680296322582866830e-13L, 1.338253653068467883283e-11L, 5.284190138687493184848e-10L,
      2.087675698786809897921e-8L,  8.267195767195767195767e-7L,  3.306878306878306878307e-5L,
      1.388888888888888888889e-3L};
  // Straight-line code: loops over it vectorise.
  return estrin(t2, T(LaneConstant<T>::of(1) / LaneConstant<T>::of(12)), c);
}

/// (1 - (t/2) cot(t/2))/t^2 from t^2: the hat(w)^2 coefficient of the inverse SO3 Jacobian,
/// finite on t < 2 pi (at t = pi it is 1/pi^2). Its Taylor series is
/// sum_n |B_2n| t^(2n-2)/(2n)! (Bernoulli numbers), whose terms shrink by t^2/(4 pi^2); for
/// t < 2 seventeen terms leave a remainder below eps/3. Above, 1 - h cot h (h = t/2) cancels
/// by at most a factor 2.8, and cos/sin of h avoid dividing by sin t.
template <class T>
T inverse_jacobian_coefficient(T t2) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (t2 < T(4)) return inverse_jacobian_series(t2);
  const T h = sqrt(t2) / T(2);
  return (T(1) - h * cos(h) / sin(h)) / t2;
}

}  // namespace rigid::detail

// ---------------------------------------------------------------------------------------------
// SE3: the coefficients of exp, log and the Jacobians' Q(rho, theta) block.
// ---------------------------------------------------------------------------------------------
namespace rigid::detail {

/// (t - sin t)/t^3 for t^2 < 4 (precondition) by its series through t^24 (the b of
/// `se3_exp_coefficients`, which states the error bound): pure arithmetic, so loops over it
/// vectorise (rigid/batch.hpp).
template <class T>
T t_minus_sin_over_t3_series(T t2) {
  // Horner in t^2 of sum_k (-1)^k t^(2k) / (2k+3)!, k = 0..12.
  static constexpr long double c[] = {
      9.183689863795546148426e-29L, 6.446950284384473396195e-26L, 3.868170170630684037717e-23L,
      1.957294106339126123085e-20L, 8.220635246624329716956e-18L, 2.811457254345520763199e-15L,
      7.647163731819816475901e-13L, 1.605904383682161459939e-10L, 2.505210838544171877505e-8L,
      2.755731922398589065256e-6L,  1.984126984126984126984e-4L,  8.333333333333333333333e-3L};
  using C = LaneConstant<T>;
  T r = C::of(c[0]);
#pragma GCC unroll 16  // straight-line code, so that loops over it vectorise even at -O2
  for (int i = 1; i < 12; ++i) r = C::of(c[i]) - t2 * r;
  return C::of(1) / C::of(6) - t2 * r;
}

/// The coefficients of `se3_exp_coefficients` (below, which states the method and the error
/// bounds) from t^2, t = |w| and the sine and cosine of the half angle h = t/2, which the
/// caller supplies: libm's on the scalar path, the polynomial's on the batch lanes. Selects
/// on values: V is a scalar or a lane type.
template <class V>
EIGEN_ALWAYS_INLINE void se3_exp_coefficients_from_sincos(V t2, V t, V sin_h, V cos_h, V& cos_half,
                                                          V& sinc_half, V& a, V& b) {
  using S = lane_scalar_t<V>;
  const V h2 = t2 / S(4);
  const V h = t / S(2);
  const auto tiny = h2 < epsilon<S>();
  cos_half = tiny ? V(S(1) - h2 / S(2)) : cos_h;
  sinc_half = tiny ? V(S(1) - h2 / S(6)) : V(sin_h / h);
  a = sinc_half * sinc_half / S(2);
  const V b_small = t_minus_sin_over_t3_series(t2);
  const V b_big = (t - S(2) * (sinc_half * h) * cos_half) / (t2 * t);
  b = t2 < S(4) ? b_small : b_big;
}

/// Every coefficient of SE3's exp from one sine-cosine pair of the half angle h = t/2, given
/// t^2 = |w|^2: cos_half = cos h, sinc_half = sin(h)/h (the quaternion is (cos h, sinc_half
/// w/2)), a = (1 - cos t)/t^2 = sinc_half^2/2 and b = (t - sin t)/t^3, so that
/// J_l(w) = I + a hat(w) + b hat(w)^2. Below h^2 < eps the half-angle series 1 - h^2/2,
/// 1 - h^2/6 are exact to rounding (next terms < eps^2/24). For t^2 < 4, b is the series
/// sum_k (-1)^k t^(2k)/(2k+3)! through k = 12 (remainder < 5e-23 relative, under the epsilon of
/// long double); above, t - sin t with sin t = 2 sin h cos h cancels by at most
/// sin(2)/(2 - sin 2) < 0.84, so b keeps the few-ulp accuracy of the product.
template <class T>
void se3_exp_coefficients(T t2, T& cos_half, T& sinc_half, T& a, T& b) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T t = sqrt(t2);
  const T h = t / T(2);  // = sqrt(t2 / 4): scaling by 4 commutes with the rounded sqrt
  se3_exp_coefficients_from_sincos<T>(t2, t, sin(h), cos(h), cos_half, sinc_half, a, b);
}

/// o = v + alpha (w x v) + beta w x (w x v), i.e. (I + alpha hat(w) + beta hat(w)^2) v: the
/// translation of SE3's exp (alpha = a, beta = b: J_l(w) v) and of its log (alpha = -1/2,
/// beta = the inverse coefficient: J_l(w)^-1 t), on the scalar path and the batch lanes.
template <class V>
EIGEN_ALWAYS_INLINE void so3_jacobian_form_apply(V w0, V w1, V w2, V v0, V v1, V v2, V alpha,
                                                 V beta, V& o0, V& o1, V& o2) noexcept {
  const V c0 = w1 * v2 - w2 * v1, c1 = w2 * v0 - w0 * v2, c2 = w0 * v1 - w1 * v0;
  const V d0 = w1 * c2 - w2 * c1, d1 = w2 * c0 - w0 * c2, d2 = w0 * c1 - w1 * c0;
  o0 = v0 + alpha * c0 + beta * d0;
  o1 = v1 + alpha * c1 + beta * d1;
  o2 = v2 + alpha * c2 + beta * d2;
}

/// The hat(w)^2 coefficient of the inverse SO3 Jacobian, (1 - (t/2) cot(t/2))/t^2, as
/// `inverse_jacobian_coefficient(t2)`, when h cot h (h = t/2) is already known, e.g. from a
/// unit quaternion (cos h, sin h u) as h cos h / sin h: the same series below t^2 < 4; above,
/// 1 - h cot h cancels by at most 1/(1 - cot 1) < 2.8 and no trigonometric function is called.
/// Near t = pi, h cot h -> 0 and the result -> 1/pi^2 without any division by sin t.
/// Selects on values: T is a scalar or a lane type (the batch log).
template <class T>
EIGEN_ALWAYS_INLINE T inverse_jacobian_coefficient_from_cot(T t2, T h_cot_h) {
  using S = lane_scalar_t<T>;
  const T series = inverse_jacobian_series(t2);
  const T closed = (S(1) - h_cot_h) / t2;
  return t2 < S(4) ? series : closed;
}

/// (t^2 + 2 cos t - 2)/(2 t^4) from t^2 (the third coefficient of SE3's Q block, 1/24 at 0).
/// With h = t/2: t^2 + 2 cos t - 2 = t^2 - 4 sin^2 h = 4 (h - sin h)(h + sin h), so the value is
/// ((h - sin h)/h^3) (1 + sin(h)/h)/8: a product of two terms that never cancel
/// (`t_minus_sin_over_t3` is accurate), where the closed form loses 1/t^4 digits.
template <class T>
T t2_plus_2cos_minus_2_over_2t4(T t2) {
  using std::sin;
  using std::sqrt;
  const T h2 = t2 / T(4);
  T sinc_half;
  if (h2 < epsilon<T>()) {
    sinc_half = T(1) - h2 / T(6);  // next term h^4/120 < eps^2/120
  } else {
    const T h = sqrt(h2);
    sinc_half = sin(h) / h;
  }
  return t_minus_sin_over_t3(h2) * (T(1) + sinc_half) / T(8);
}

/// (2 t - 3 sin t + t cos t)/(2 t^5) from t^2 (the fourth coefficient of SE3's Q block, 1/120
/// at 0). It equals (3 b - a)/(2 t^2) with a = (1 - cos t)/t^2, b = (t - sin t)/t^3. For
/// t^2 < 10 (all of [0, pi]) the series sum_{n>=2} (-1)^n (n-1) t^(2n-4)/(2n+1)! through n = 16:
/// its terms shrink by at least 0.48 each and the remainder is < 4e-22 relative (under the
/// epsilon of long double). Above, 3 b - a cancels by at most a factor 3.
template <class T>
T two_t_minus_3sin_plus_tcos_over_2t5(T t2) {
  if (t2 < T(10)) {
    // Horner in t^2 of sum_{n=2..16} (-1)^n (n - 1) t^(2n-4) / (2n + 1)!.
    static constexpr long double c[] = {
        1.727450343115792542088e-36L, 1.702575058174925129482e-33L, 1.470295175238203201103e-30L,
        1.102042783655465537811e-27L, 7.091645312822920735814e-25L, 3.868170170630684037717e-22L,
        1.761564695705213510776e-19L, 6.576508197299463773565e-17L, 1.968020078041864534239e-14L,
        4.588298239091889885541e-12L, 8.029521918410807299696e-10L, 1.002084335417668751002e-7L,
        8.267195767195767195767e-6L,  3.968253968253968253968e-4L};
    T r = constant<T>(c[0]);
    for (int i = 1; i < 14; ++i) r = constant<T>(c[i]) - t2 * r;
    return T(1) / T(120) - t2 * r;
  }
  return (T(3) * t_minus_sin_over_t3(t2) - one_minus_cos_over_t2(t2)) / (T(2) * t2);
}

}  // namespace rigid::detail

// ---------------------------------------------------------------------------------------------
// SE3 Jacobians: derivatives with respect to t^2 of the coefficients above. The off-diagonal
// block of an SE3 Jacobian is the derivative of the SO3 block along v (see se3.hpp), so it
// needs d/d(t^2) of each coefficient.
// ---------------------------------------------------------------------------------------------
namespace rigid::detail {

/// c'(t^2) = d/d(t^2) of c = (1 - h cot h)/t^2 (`inverse_jacobian_coefficient`, h = t/2):
/// c' = (h^2/(2 sin^2 h) + (h cot h)/2 - 1)/t^4, 1/720 at 0, given h/sin h and h cot h
/// (from a unit quaternion (cos h, sin h u): h/|v| and h w/|v|, as SE3::log has them), so
/// that no trigonometric function is called. For t^2 < 4 the Taylor series
/// sum_{n>=2} (n-1) |B_2n| t^(2n-4)/(2n)! (Bernoulli numbers) through n = 19: terms shrink by
/// t^2/(4 pi^2) < 0.11 and the remainder is < 2^-54 relative. Above, the closed form cancels
/// by at most a factor 37 (at t = 2; 5.3 at t = pi), i.e. about 5 bits.
template <class T>
EIGEN_ALWAYS_INLINE T inverse_jacobian_coefficient_derivative(T t2, T h_over_sin_h, T h_cot_h) {
  // Both forms, then a select: whether |w| < 2 is random in a loop over poses, and a branch on
  // it mispredicts often. Forced inline: SE3's log with its Jacobian otherwise calls it.
  static constexpr long double c[] = {
      1.680612166277108040966e-29L, 6.266191399131027302909e-28L, 2.328275960983783842986e-26L,
      8.617186003308303667896e-25L, 3.175133433272756284435e-23L, 1.163957265514881090552e-21L,
      4.241648447555360966032e-20L, 1.534991115439377567478e-18L, 5.509002828360229515203e-17L,
      1.957381828702255685737e-15L, 6.868849645022275651309e-14L, 2.372776207425808006781e-12L,
      8.029521918410807299696e-11L, 2.642095069343746592424e-9L,  8.350702795147239591684e-8L,
      2.480158730158730158730e-6L,  6.613756613756613756614e-5L};
  const T series = estrin(t2, T(T(1) / T(720)), c);
  const T closed = (h_over_sin_h * h_over_sin_h / T(2) + h_cot_h / T(2) - T(1)) / (t2 * t2);
  return t2 < T(4) ? series : closed;
}

/// The derivatives with respect to t^2 of SE3's exp coefficients a = (1 - cos t)/t^2 and
/// b = (t - sin t)/t^3 (`se3_exp_coefficients`), given a and b: a' = (1 - 2a - t^2 b)/(2 t^2)
/// (-1/24 at 0) and b' = (a - 3b)/(2 t^2) (-1/120 at 0). For t^2 < 10 (all of t <= pi) a' is
/// the series sum_{k>=1} (-1)^k k t^(2k-2)/(2k+2)! through k = 15 (remainder < 2^-64
/// relative) and b' is minus `two_t_minus_3sin_plus_tcos_over_2t5`'s series. Above, the
/// closed forms: they cancel by a factor 6 (a') and 3 (b') near t = pi and keep an absolute
/// error of a few eps/t^2 beyond (a' vanishes at t = 2 pi, so not a relative one there).
template <class T>
void se3_exp_coefficient_derivatives(T t2, T a, T b, T& da, T& db) {
  if (t2 < T(10)) {
    static constexpr long double c[] = {
        5.700586132282115388891e-35L, 5.277982680342267901394e-32L, 4.263856008190789283198e-29L,
        2.975515515869756952090e-26L, 1.772911328205730183954e-23L, 8.896791392450573286749e-21L,
        3.699285860980948372630e-18L, 1.249536557486898116977e-15L, 3.345634132671169708207e-13L,
        6.882447358637834828311e-11L, 1.043837849393404948961e-8L,  1.102292768959435626102e-6L,
        7.440476190476190476190e-5L,  2.777777777777777777778e-3L};
    T r = constant<T>(c[0]);
    for (int i = 1; i < 14; ++i) r = constant<T>(c[i]) - t2 * r;
    da = t2 * r - T(1) / T(24);
    db = -two_t_minus_3sin_plus_tcos_over_2t5(t2);
    return;
  }
  da = (T(1) - T(2) * a - t2 * b) / (T(2) * t2);
  db = (a - T(3) * b) / (T(2) * t2);
}

/// max_j |a(n-1, j) - delta_{j, n-1}|: how far the bottom row of an n x n homogeneous matrix is
/// from (0, ..., 0, 1), the test every group's from_matrix applies to it.
template <class Derived>
typename Derived::Scalar homogeneous_bottom_row_error(
    const Eigen::MatrixBase<Derived>& a) noexcept {
  using std::abs;
  using T = typename Derived::Scalar;
  constexpr int n = Derived::RowsAtCompileTime;
  T err = abs(T(a(n - 1, n - 1) - T(1)));
  for (int j = 0; j < n - 1; ++j)
    if (abs(a(n - 1, j)) > err) err = abs(a(n - 1, j));
  return err;
}

}  // namespace rigid::detail
