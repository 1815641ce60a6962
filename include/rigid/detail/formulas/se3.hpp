// rigid — internal: the values of SE3's exp and log, with the scalars that their Jacobians
// reuse, as one out-of-line function each.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>

#include "rigid/common.hpp"
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/math.hpp"

// Why out of line: exp(xi) and exp(xi, J) (log() and log(J)) must return the same bits. Inlined
// into its callers, one source is compiled differently in each of them: GCC contracts products
// into multiply-adds (its default -ffp-contract=fast) and groups scalars into vectors by what
// surrounds them (the Jacobian code, the caller's own code), and every such choice can move the
// last bit. One out-of-line function is one instruction sequence for every call, with or
// without J; the Jacobian is then built beside it from the scalars it returns. The call costs
// little next to the libm calls inside (sin and cos, atan).

namespace rigid::detail {

/// SE3's exp(xi), xi = (v, w), and what its Jacobian reuses.
template <class T>
struct Se3ExpParts {
  /// The result: the unit quaternion (x, y, z, w) of exp(w), then the translation J_l(w) v.
  Eigen::Matrix<T, 7, 1> coeffs;
  /// t2 = |w|^2, and a = (1 - cos t)/t^2, b = (t - sin t)/t^3 (t = |w|): the coefficients of
  /// J_l(w) = I + a hat(w) + b hat(w)^2 (`se3_exp_coefficients`).
  T t2, a, b;
};

/// The value of SE3's exp (see SE3::exp) of the twist (v, w) stored at xi, and its
/// coefficients, into out.
template <class T>
EIGEN_DONT_INLINE void se3_exp_parts(const T* xi, Se3ExpParts<T>& out) noexcept {
  const Vector3<T> v(xi[0], xi[1], xi[2]);
  const Vector3<T> w(xi[3], xi[4], xi[5]);
  const T t2 = w.squaredNorm();
  T cos_half, sinc_half, a, b;
  se3_exp_coefficients(t2, cos_half, sinc_half, a, b);
  const T k = sinc_half / T(2);
  T t0, t1, t2o;
  so3_jacobian_form_apply(w(0), w(1), w(2), v(0), v(1), v(2), a, b, t0, t1, t2o);
  out.coeffs << k * w(0), k * w(1), k * w(2), cos_half, t0, t1, t2o;
  out.t2 = t2;
  out.a = a;
  out.b = b;
}

/// SE3's log of the pose stored as (qx, qy, qz, qw, tx, ty, tz), and what its Jacobian reuses.
template <class T>
struct Se3LogParts {
  /// The result: the twist (v, w), linear part first.
  Vector6<T> xi;
  /// t2 = |w|^2.
  T t2;
  /// c = h/|v_q| (h the half angle, v_q the canonical quaternion's vector part), aw = |w_q| its
  /// scalar part (so that c aw = h cot h), and cinv = (1 - h cot h)/t^2, the hat(w)^2
  /// coefficient of J_l(w)^-1.
  T c, aw, cinv;
};

/// The value of SE3's log (see SE3Base::log) of the 7 scalars at d, and its coefficients, into
/// out.
template <class T>
EIGEN_DONT_INLINE void se3_log_parts(const T* d, Se3LogParts<T>& out) noexcept {
  const T x = d[0], y = d[1], z = d[2], qw = d[3];
  const T n2 = x * x + y * y + z * z;
  const T sg = canonical_sign(x, y, z, qw);
  const T aw = sg * qw;  // |qw|, also in its derivative at the half turn (see SO3::log)
  const T c = unit_log_coefficient(n2, aw);  // h / |v_q|
  const T k = T(2) * sg * c;
  const Vector3<T> w(k * x, k * y, k * z);
  const T t2 = w.squaredNorm();
  const T cinv = inverse_jacobian_coefficient_from_cot<T>(t2, c * aw);
  Vector3<T> v;
  so3_jacobian_form_apply(w(0), w(1), w(2), d[4], d[5], d[6], T(-0.5), cinv, v(0), v(1), v(2));
  out.xi.template head<3>() = v;
  out.xi.template tail<3>() = w;
  out.t2 = t2;
  out.c = c;
  out.aw = aw;
  out.cinv = cinv;
}

}  // namespace rigid::detail
