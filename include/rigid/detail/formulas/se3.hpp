// rigid — internal: SE3's exp and log with their optional Jacobians, as one out-of-line
// function each.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>

#include "rigid/common.hpp"
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/formulas/se3_jacobian.hpp"
#include "rigid/detail/math.hpp"

// Why out of line: exp(xi) and exp(xi, J) (log() and log(J)) must return the same bits. Inlined
// into its callers, one source is compiled differently in each of them: GCC contracts products
// into multiply-adds (its default -ffp-contract=fast) and groups scalars into vectors by what
// surrounds them (the Jacobian code, the caller's own code), and every such choice can move the
// last bit. One out-of-line function is one instruction sequence for the value in every call,
// with or without J, and the Jacobian, behind one well-predicted branch on J, takes the shared
// scalars in registers. The call costs little next to the libm calls inside (sin and cos, atan).

/// The attribute of a function that must exist as one copy: not inlined, and with GCC not
/// cloned either (`noipa`: its interprocedural constant propagation would otherwise specialise
/// a copy for the calls without J, compiled apart from the one for the calls with J).
#if defined(__GNUC__) && !defined(__clang__)
#define RIGID_DETAIL_ONE_COPY __attribute__((noipa))
#else
#define RIGID_DETAIL_ONE_COPY EIGEN_DONT_INLINE
#endif

namespace rigid::detail {

/// J_r(xi) of SE3's exp for the twist xi = (v, w) stored at xi, given t2 = |w|^2 and exp's
/// coefficients a, b (`se3_exp_coefficients`). Out of line, so that se3_exp keeps the registers
/// of its value for the calls without J.
template <class T>
EIGEN_DONT_INLINE void se3_exp_jacobian(const T* xi, T t2, T a, T b,
                                        OptionalJacobian<T, 6, 6> J) noexcept {
  T da, db;
  se3_exp_coefficient_derivatives(t2, a, b, da, db);
  se3_jacobian_blocks<T>(Vector3<T>(xi[0], xi[1], xi[2]), Vector3<T>(xi[3], xi[4], xi[5]), -a, b,
                         -da, db, *J);
}

/// J_r(xi)^-1 of SE3's log for xi = (v, w), given t2 = |w|^2, c = h/|v_q|, aw = |w_q| and
/// cinv (see Se3Base::log). Out of line, as se3_exp_jacobian.
template <class T>
EIGEN_DONT_INLINE void se3_log_jacobian(const Vector3<T>& v, const Vector3<T>& w, T t2, T c, T aw,
                                        T cinv, OptionalJacobian<T, 6, 6> J) noexcept {
  const T dc = inverse_jacobian_coefficient_derivative<T>(t2, c, c * aw);
  se3_jacobian_blocks(v, w, T(0.5), cinv, T(0), dc, *J);
}

/// SE3's exp of the twist (v, w) stored at xi (see SE3::exp): the 7 coefficients (unit
/// quaternion (x, y, z, w), then translation J_l(w) v) into out, and J = J_r(xi) when bound.
template <class T>
RIGID_DETAIL_ONE_COPY void se3_exp(const T* xi, Eigen::Matrix<T, 7, 1>& out,
                                   OptionalJacobian<T, 6, 6> J) noexcept {
  const Vector3<T> v(xi[0], xi[1], xi[2]);
  const Vector3<T> w(xi[3], xi[4], xi[5]);
  const T t2 = w.squaredNorm();
  T cos_half, sinc_half, a, b;
  se3_exp_coefficients(t2, cos_half, sinc_half, a, b);
  const T k = sinc_half / T(2);
  T t0, t1, t2o;
  so3_jacobian_form_apply(w(0), w(1), w(2), v(0), v(1), v(2), a, b, t0, t1, t2o);
  out << k * w(0), k * w(1), k * w(2), cos_half, t0, t1, t2o;
  if (J) se3_exp_jacobian(xi, t2, a, b, J);
}

/// SE3's log of the pose stored as (qx, qy, qz, qw, tx, ty, tz) at d (see SE3Base::log): the
/// twist (v, w), and J = J_r(xi)^-1 when bound.
template <class T>
RIGID_DETAIL_ONE_COPY Vector6<T> se3_log(const T* d, OptionalJacobian<T, 6, 6> J) noexcept {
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
  if (J) se3_log_jacobian(v, w, t2, c, aw, cinv, J);
  return stack(v, w);
}

}  // namespace rigid::detail
