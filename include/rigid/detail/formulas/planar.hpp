// rigid — internal: the planar formulas shared by the scalar API (SO2, SE2) and the batch
// kernels (rigid/batch/so2.hpp, rigid/batch/se2.hpp). Each is a template over its lane type V
// (a scalar, an autodiff scalar, or a SIMD lane type of detail/simd/lanes.hpp), with selects
// instead of branches; where the scalar side calls libm and the batch side a polynomial, the
// sine, cosine or angle comes in as an argument.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include "rigid/detail/math.hpp"
#include "rigid/detail/simd/lanes.hpp"
#include "rigid/detail/traits.hpp"

namespace rigid::detail {

/// The product of the unit complex numbers (ac, as) (bc, bs) = (ac bc - as bs, ac bs + as bc),
/// scaled by one Newton step towards unit norm (unit_norm_correction): after any number of
/// products |z| stays within a few ulp of 1.
template <class V>
EIGEN_ALWAYS_INLINE void so2_product(V ac, V as, V bc, V bs, V& oc, V& os) noexcept {
  const V c = ac * bc - as * bs;
  const V s = ac * bs + as * bc;
  V k;
  unit_norm_correction<V>(c * c + s * s, k);
  oc = c * k;
  os = s * k;
}

/// R p + o for R = [[c, -s], [s, c]]: the rotation of a point (o = 0) or the action of a planar
/// pose on it (o its translation).
template <class V>
EIGEN_ALWAYS_INLINE void so2_apply(V c, V s, V px, V py, V ox, V oy, V& qx, V& qy) noexcept {
  qx = (c * px - s * py) + ox;
  qy = (s * px + c * py) + oy;
}

/// The angle atan2(s, c) in (-pi, pi] of the unit complex number (c, s), from the caller's
/// atan2 (libm's or the polynomial's) as `atan2_fn(y, x)`: s + 0 turns a stored -0 into +0, so
/// that the half turn (-1, -0) gives +pi like (-1, +0) and log's range is (-pi, pi].
template <class V, class Atan2>
EIGEN_ALWAYS_INLINE V so2_angle(V c, V s, Atan2&& atan2_fn) noexcept {
  return atan2_fn(V(s + splat_as(s, 0.0)), c);
}

/// The coefficients a = sin t / t and b = (1 - cos t) / t of SE2's exp, V(t) = [[a, -b], [b, a]],
/// from t and the caller's c = cos t, s = sin t. Below t^2 < eps, a = 1 - t^2/6 (next term
/// t^4/120 < eps^2). b never cancels: for c >= 0 it is a s / (1 + c) (1 - c = s^2/(1 + c)),
/// for c < 0 it is (1 - c)/t with 1 - c >= 1; both are a few roundings, so a few ulp at every
/// t, tiny, near a half turn or beyond (t is not reduced). For an autodiff scalar a is
/// sinc_series(t^2) for t^2 < 1 (exact to long double): the derivative of s/t,
/// (c t - s)/t^2, cancels to an absolute error of eps/t, which V(t) v carries unscaled into
/// the translation's derivative; the series' derivative does not cancel, and b's derivative
/// then has none either. (The series are exact to long double only, so a wider scalar keeps
/// the closed forms.) (For float and double the series would cost speed and buy nothing.)
template <class V>
EIGEN_ALWAYS_INLINE void se2_exp_coefficients(V t, V c, V s, V& a, V& b) noexcept {
  using S = lane_scalar_t<V>;
  const V t2 = t * t;
  if constexpr (is_autodiff<V>) {
    if (t2 < S(1))
      a = sinc_series(t2);
    else
      a = s / t;
  } else {
    const auto tiny = t2 < epsilon<S>();
    a = tiny ? V(S(1) - t2 / S(6)) : V(s / t);
  }
  const auto right_half = c >= S(0);
  b = right_half ? V(a * s / (S(1) + c)) : V((S(1) - c) / t);
}

/// The coefficient alpha = (t/2) cot(t/2) of SE2's log, V(t)^-1 = [[alpha, t/2], [-t/2, alpha]],
/// from the angle t = atan2(s, c) of the unit complex (c, s). cot(t/2) = (1 + c)/s = s/(1 - c):
/// the first for c >= 0, the second for c < 0, so neither cancels and alpha keeps a few ulp up
/// to the half turn, where it goes to 0 (alpha = 0 exactly at t = pi). Below t^2 < eps the
/// series 1 - t^2/12 (next term t^4/720 < eps^2) also covers s = 0 at t = 0. For an autodiff
/// scalar and t^2 < 1 it is 1 - t^2 k(t^2), k = (1 - alpha)/t^2 the series
/// inverse_jacobian_series (which SE2's inverse Jacobian shares): the derivatives of
/// (t/2)(1 + c)/s cancel to an absolute error of eps/t, the series' do not.
template <class V>
EIGEN_ALWAYS_INLINE V se2_log_coefficient(V t, V c, V s) noexcept {
  using S = lane_scalar_t<V>;
  const V h = t / S(2);
  const V t2 = t * t;
  const auto right_half = c >= S(0);
  if constexpr (is_autodiff<V>) {
    if (t2 < S(1)) return V(S(1) - t2 * inverse_jacobian_series(t2));
    return right_half ? V(h * (S(1) + c) / s) : V(h * s / (S(1) - c));
  } else {
    const auto tiny = t2 < epsilon<S>();
    const V general = right_half ? V(h * (S(1) + c) / s) : V(h * s / (S(1) - c));
    return tiny ? V(S(1) - t2 / S(12)) : general;
  }
}

/// The unit quaternion (0, 0, z, w) (x = y = 0) of the rotation about the z axis by the angle
/// of the unit complex (c, s): w = cos(t/2), z = sin(t/2) with w >= 0 for t in (-pi, pi), from
/// c and s without a trigonometric call. Whichever of 1 + c and 1 - c is the larger gives its
/// half-angle factor by a square root; the other follows from s = 2 z w without cancellation.
/// At the half turn (c = -1, s = +-0) it is (0, 0, 1, 0).
template <class T>
void so2_half_angle(T c, T s, T& z, T& w) noexcept {
  using std::sqrt;
  if (c >= T(0)) {
    w = sqrt((T(1) + c) / T(2));
    z = s / (T(2) * w);
  } else {
    z = sqrt((T(1) - c) / T(2));
    if (s < T(0)) z = -z;
    w = s / (T(2) * z);
  }
}

}  // namespace rigid::detail
