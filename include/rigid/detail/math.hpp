// rigid — internal numerics: the accurate kernels behind exp, log and the Jacobians.
// Every function here is written so that an autodiff scalar (ceres::Jet) compiles:
// `using std::...;` and unqualified calls, comparisons only on values.
#pragma once

#include <cmath>
#include <limits>

#include "rigid/common.hpp"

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
template <class T>
T unit_norm_correction(T n2) {
  return (T(3) - n2) / T(2);
}

/// Unit quaternion exp(pure(v)) = (cos|v|, sin|v| v/|v|), written into w and the factor
/// `s = sin|v|/|v|` that multiplies v. Below |v|^2 < eps the series 1 - |v|^2/6 (and
/// 1 - |v|^2/2 for cos) is exact to rounding: the next terms are below eps^2/100.
template <class T>
void unit_exp_coefficients(T n2, T& w, T& s) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (n2 < epsilon<T>()) {
    w = T(1) - n2 / T(2);
    s = T(1) - n2 / T(6);
  } else {
    const T n = sqrt(n2);
    // 1/n is formed while sin and cos are computed, off the critical path (one more
    // rounding than sin(n)/n: half an ulp).
    const T inv = T(1) / n;
    w = cos(n);
    s = sin(n) * inv;
  }
}

/// For a unit quaternion (w, v) with w >= 0: the factor c with log = c v, i.e.
/// c = atan(|v|/w)/|v| (the half angle over |v|). Below |v|^2 < eps the series
/// (1 - |v|^2/(3 w^2))/w is exact to rounding (next term |v|^4/5 < eps^2/5); this also
/// avoids forming |v| where |v|^2 underflows. At w = 0 (a half turn) c = (pi/2)/|v|.
template <class T>
T unit_log_coefficient(T n2, T w) {
  using std::atan;
  using std::sqrt;
  if (n2 < epsilon<T>()) return (T(1) - n2 / (T(3) * w * w)) / w;
  const T n = sqrt(n2);
  if (w > T(0)) return atan(n / w) / n;
  return pi<T>() / (T(2) * n);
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
    T r = T(1) / T(121645100408832000.0L);      // 1/19!
    r = T(1) / T(355687428096000.0L) - t2 * r;  // 1/17!
    r = T(1) / T(1307674368000.0L) - t2 * r;    // 1/15!
    r = T(1) / T(6227020800.0L) - t2 * r;       // 1/13!
    r = T(1) / T(39916800.0L) - t2 * r;         // 1/11!
    r = T(1) / T(362880.0L) - t2 * r;           // 1/9!
    r = T(1) / T(5040.0L) - t2 * r;             // 1/7!
    r = T(1) / T(120.0L) - t2 * r;              // 1/5!
    return T(1) / T(6) - t2 * r;
  }
  const T t = sqrt(t2);
  return (t - sin(t)) / (t2 * t);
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
  if (t2 < T(4)) {
    static constexpr long double c[] = {
        1.455172475614864901866e-27L, 5.744790668872202445264e-26L, 2.267952452337683060311e-24L,
        8.953517427037546850403e-23L, 3.534707039629467471693e-21L, 1.395446468581252334071e-19L,
        5.509002828360229515203e-18L, 2.174868698558061873042e-16L, 8.586062056277844564136e-15L,
        3.389680296322582866830e-13L, 1.338253653068467883283e-11L, 5.284190138687493184848e-10L,
        2.087675698786809897921e-8L,  8.267195767195767195767e-7L,  3.306878306878306878307e-5L,
        1.388888888888888888889e-3L};
    T r = T(c[0]);
    for (int i = 1; i < 16; ++i) r = T(c[i]) + t2 * r;
    return T(1) / T(12) + t2 * r;
  }
  const T h = sqrt(t2) / T(2);
  return (T(1) - h * cos(h) / sin(h)) / t2;
}

}  // namespace rigid::detail
