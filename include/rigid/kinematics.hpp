/// @file
/// rigid — kinematics: angular velocity of a rotating frame, quaternion kinematics, exact
/// integration for constant rates (SO3, unit quaternions, SE3), a fourth-order Lie-group
/// integrator for time-varying rates, twists of moving frames and point kinematics in a moving
/// frame.
///
/// Conventions (docs/conventions.md, "Angular velocity"): for the orientation R = R_w_b of a body
/// frame b in a world (spatial) frame w,
///
///     body    w_b = vee(R^T Rdot),  Rdot = R hat(w_b),
///     spatial w_s = vee(Rdot R^T),  Rdot = hat(w_s) R,   w_s = R w_b,
///     qdot = 1/2 q (0, w_b) = 1/2 (0, w_s) q   (Hamilton quaternions),
///
/// and for a pose T = T_w_b the body twist xi_b = vee(T^-1 Tdot), the spatial twist
/// xi_s = vee(Tdot T^-1), xi_s = Ad_T xi_b, twists ordered linear part first: xi = (v, w).
/// Radians, seconds, metres.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "rigid/common.hpp"
#include "rigid/quaternion.hpp"
#include "rigid/se3.hpp"
#include "rigid/so3.hpp"

namespace rigid {

/// @addtogroup kinematics
/// @{

namespace detail {

template <class OtherDerived>
constexpr bool is_vector3 =
    OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1;
template <class OtherDerived>
constexpr bool is_matrix3 =
    OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 3;
template <class OtherDerived>
constexpr bool is_matrix4 =
    OtherDerived::RowsAtCompileTime == 4 && OtherDerived::ColsAtCompileTime == 4;

/// Throws std::invalid_argument unless the symmetric part of M (R^T Rdot or Rdot R^T) is
/// small against |Rdot|: |M + M^T|/2 <= tol |Rdot| (Frobenius). The test is relative because
/// Rdot scales with the rate; Rdot = 0 passes.
template <class T>
void check_tangent(const Matrix3<T>& m, const Matrix3<T>& r_dot, T tol, const char* fn,
                   const char* product, const char* expected) {
  using std::isfinite;
  const T sym = (m + m.transpose()).norm() / T(2);
  const T scale = r_dot.norm();
  if (!isfinite(scale) || !isfinite(sym)) {
    RIGID_THROW(std::invalid_argument,
                std::string("rigid::") + fn +
                    ": R_dot has a non-finite entry (NaN or inf); expected a finite "
                    "3x3 matrix");
  }
  if (!(sym <= tol * scale)) {
    std::ostringstream os;
    os << "rigid::" << fn << ": R_dot is not tangent to SO3 at R: the symmetric part of " << product
       << " has norm " << sym << ", above tol |R_dot| = " << tol * scale << "; expected "
       << expected;
    RIGID_THROW(std::invalid_argument, os.str());
  }
}

/// u' = J_r(u)^-1 w for R(s) = R0 exp(u(s)) with body rate w, J_r(u)^-1 = I + hat(u)/2 +
/// hat(u)^2/12 + O(|u|^4). The dropped terms are O(h^4) when u = O(h), so they change a step
/// of a fourth-order scheme by O(h^5): the truncation keeps the order (Munthe-Kaas 1999:
/// order p needs the terms up to hat(u)^(p-2)) and costs two cross products.
template <class T>
Vector3<T> dexpinv_body(const Vector3<T>& u, const Vector3<T>& w) noexcept {
  const Vector3<T> uw = u.cross(w);
  return w + uw / T(2) + u.cross(uw) / T(12);
}

/// u' = J_l(u)^-1 w for R(s) = exp(u(s)) R0 with spatial rate w (J_l(u) = J_r(-u)), truncated
/// as dexpinv_body.
template <class T>
Vector3<T> dexpinv_spatial(const Vector3<T>& u, const Vector3<T>& w) noexcept {
  const Vector3<T> uw = u.cross(w);
  return w - uw / T(2) + u.cross(uw) / T(12);
}

/// Calls a rate w(t) or w(t, X): the attitude X is built (by make_x) only when the rate needs
/// it, so a time-only rate costs no stage exponentials.
template <class T, class F, class MakeX>
Vector3<T> call_rate(F& f, T t, MakeX&& make_x) {
  if constexpr (std::is_invocable_v<F&, T>) {
    (void)make_x;
    return Vector3<T>(f(t));
  } else {
    return Vector3<T>(f(t, make_x()));
  }
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// 1. Angular velocity of a rotating frame
// ---------------------------------------------------------------------------------------------

/// Body angular velocity w_b = vee(R^T Rdot) (rad/s, in body axes) of R = R_w_b with time
/// derivative R_dot. vee takes the skew-symmetric part, so a symmetric error in R_dot (a
/// finite-difference R_dot, a slightly non-orthonormal R) is projected away; see
/// body_angular_velocity_checked to reject an R_dot that is not tangent.
template <class RotationDerived, class RateDerived,
          std::enable_if_t<detail::is_matrix3<RotationDerived>, int> = 0>
Vector3<typename RotationDerived::Scalar> body_angular_velocity(
    const Eigen::MatrixBase<RotationDerived>& R_w_b,
    const Eigen::MatrixBase<RateDerived>& R_w_b_dot) noexcept {
  static_assert(detail::is_matrix3<RateDerived>, "R_dot is a 3x3 matrix");
  return vee(Matrix3<typename RotationDerived::Scalar>(R_w_b.transpose() * R_w_b_dot));
}
/// Body angular velocity vee(R^T Rdot) of an SO3 R_w_b with matrix derivative R_w_b_dot.
template <class OtherDerived, class RateDerived>
Vector3<typename SO3Base<OtherDerived>::Scalar> body_angular_velocity(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<RateDerived>& R_w_b_dot) noexcept {
  return body_angular_velocity(R_w_b.matrix(), R_w_b_dot);
}

/// Spatial angular velocity w_s = vee(Rdot R^T) (rad/s, in world axes) of R = R_w_b; the
/// skew-symmetric part is used, as in body_angular_velocity.
template <class RotationDerived, class RateDerived,
          std::enable_if_t<detail::is_matrix3<RotationDerived>, int> = 0>
Vector3<typename RotationDerived::Scalar> spatial_angular_velocity(
    const Eigen::MatrixBase<RotationDerived>& R_w_b,
    const Eigen::MatrixBase<RateDerived>& R_w_b_dot) noexcept {
  static_assert(detail::is_matrix3<RateDerived>, "R_dot is a 3x3 matrix");
  return vee(Matrix3<typename RotationDerived::Scalar>(R_w_b_dot * R_w_b.transpose()));
}
/// Spatial angular velocity vee(Rdot R^T) of an SO3 R_w_b with matrix derivative R_w_b_dot.
template <class OtherDerived, class RateDerived>
Vector3<typename SO3Base<OtherDerived>::Scalar> spatial_angular_velocity(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<RateDerived>& R_w_b_dot) noexcept {
  return spatial_angular_velocity(R_w_b.matrix(), R_w_b_dot);
}

/// body_angular_velocity that first checks its input: throws std::invalid_argument when R is
/// not a rotation within tol (|R^T R - I|, det R > 0), when an entry is not finite, or when
/// R_dot is not tangent to SO3 at R: |sym(R^T R_dot)| > tol |R_dot| (Frobenius norms).
/// Default tol sqrt(epsilon): 1.5e-8 for double, 3.5e-4 for float.
template <class RotationDerived, class RateDerived,
          std::enable_if_t<detail::is_matrix3<RotationDerived>, int> = 0>
Vector3<typename RotationDerived::Scalar> body_angular_velocity_checked(
    const Eigen::MatrixBase<RotationDerived>& R_w_b,
    const Eigen::MatrixBase<RateDerived>& R_w_b_dot,
    typename RotationDerived::Scalar tol = default_tolerance<typename RotationDerived::Scalar>()) {
  using T = typename RotationDerived::Scalar;
  const Matrix3<T> r = R_w_b;
  const Matrix3<T> rd = R_w_b_dot;
  detail::check_rotation_matrix(r, tol, "rigid::body_angular_velocity_checked");
  const Matrix3<T> m = r.transpose() * rd;
  detail::check_tangent(m, rd, tol, "body_angular_velocity_checked", "R^T R_dot",
                        "R_dot = R hat(w_b)");
  return vee(m);
}
/// As above for an SO3 R_w_b (a rotation by construction: only R_dot is checked).
template <class OtherDerived, class RateDerived>
Vector3<typename SO3Base<OtherDerived>::Scalar> body_angular_velocity_checked(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<RateDerived>& R_w_b_dot,
    typename SO3Base<OtherDerived>::Scalar tol =
        default_tolerance<typename SO3Base<OtherDerived>::Scalar>()) {
  using T = typename SO3Base<OtherDerived>::Scalar;
  const Matrix3<T> rd = R_w_b_dot;
  const Matrix3<T> m = R_w_b.matrix().transpose() * rd;
  detail::check_tangent(m, rd, tol, "body_angular_velocity_checked", "R^T R_dot",
                        "R_dot = R hat(w_b)");
  return vee(m);
}

/// spatial_angular_velocity that checks its input as body_angular_velocity_checked, with the
/// tangency test |sym(R_dot R^T)| <= tol |R_dot|. Throws std::invalid_argument.
template <class RotationDerived, class RateDerived,
          std::enable_if_t<detail::is_matrix3<RotationDerived>, int> = 0>
Vector3<typename RotationDerived::Scalar> spatial_angular_velocity_checked(
    const Eigen::MatrixBase<RotationDerived>& R_w_b,
    const Eigen::MatrixBase<RateDerived>& R_w_b_dot,
    typename RotationDerived::Scalar tol = default_tolerance<typename RotationDerived::Scalar>()) {
  using T = typename RotationDerived::Scalar;
  const Matrix3<T> r = R_w_b;
  const Matrix3<T> rd = R_w_b_dot;
  detail::check_rotation_matrix(r, tol, "rigid::spatial_angular_velocity_checked");
  const Matrix3<T> m = rd * r.transpose();
  detail::check_tangent(m, rd, tol, "spatial_angular_velocity_checked", "R_dot R^T",
                        "R_dot = hat(w_s) R");
  return vee(m);
}
/// As above for an SO3 R_w_b (only R_dot is checked).
template <class OtherDerived, class RateDerived>
Vector3<typename SO3Base<OtherDerived>::Scalar> spatial_angular_velocity_checked(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<RateDerived>& R_w_b_dot,
    typename SO3Base<OtherDerived>::Scalar tol =
        default_tolerance<typename SO3Base<OtherDerived>::Scalar>()) {
  using T = typename SO3Base<OtherDerived>::Scalar;
  const Matrix3<T> rd = R_w_b_dot;
  const Matrix3<T> m = rd * R_w_b.matrix().transpose();
  detail::check_tangent(m, rd, tol, "spatial_angular_velocity_checked", "R_dot R^T",
                        "R_dot = hat(w_s) R");
  return vee(m);
}

/// Rdot = R hat(w_b): the derivative of R = R_w_b under the body angular velocity w_b.
template <class RotationDerived, class OmegaDerived,
          std::enable_if_t<detail::is_matrix3<RotationDerived>, int> = 0>
Matrix3<typename RotationDerived::Scalar> rotation_derivative_body(
    const Eigen::MatrixBase<RotationDerived>& R_w_b,
    const Eigen::MatrixBase<OmegaDerived>& w_b) noexcept {
  return R_w_b * hat(w_b);
}
/// Rdot = R hat(w_b) for an SO3 R_w_b.
template <class OtherDerived, class OmegaDerived>
Matrix3<typename SO3Base<OtherDerived>::Scalar> rotation_derivative_body(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<OmegaDerived>& w_b) noexcept {
  return R_w_b.matrix() * hat(w_b);
}

/// Rdot = hat(w_s) R: the derivative of R = R_w_b under the spatial angular velocity w_s.
template <class RotationDerived, class OmegaDerived,
          std::enable_if_t<detail::is_matrix3<RotationDerived>, int> = 0>
Matrix3<typename RotationDerived::Scalar> rotation_derivative_spatial(
    const Eigen::MatrixBase<RotationDerived>& R_w_b,
    const Eigen::MatrixBase<OmegaDerived>& w_s) noexcept {
  return hat(w_s) * R_w_b;
}
/// Rdot = hat(w_s) R for an SO3 R_w_b.
template <class OtherDerived, class OmegaDerived>
Matrix3<typename SO3Base<OtherDerived>::Scalar> rotation_derivative_spatial(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<OmegaDerived>& w_s) noexcept {
  return hat(w_s) * R_w_b.matrix();
}

/// w_s = R w_b: the body angular velocity re-expressed in world axes (the same vector).
template <class RotationDerived, class OmegaDerived,
          std::enable_if_t<detail::is_matrix3<RotationDerived>, int> = 0>
Vector3<typename RotationDerived::Scalar> to_spatial(
    const Eigen::MatrixBase<RotationDerived>& R_w_b,
    const Eigen::MatrixBase<OmegaDerived>& w_b) noexcept {
  static_assert(detail::is_vector3<OmegaDerived>, "w_b is a 3-vector");
  return R_w_b * w_b;
}
/// w_s = R w_b for an SO3 R_w_b.
template <class OtherDerived, class OmegaDerived,
          std::enable_if_t<detail::is_vector3<OmegaDerived>, int> = 0>
Vector3<typename SO3Base<OtherDerived>::Scalar> to_spatial(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<OmegaDerived>& w_b) noexcept {
  return R_w_b * w_b;
}

/// w_b = R^T w_s: the spatial angular velocity re-expressed in body axes.
template <class RotationDerived, class OmegaDerived,
          std::enable_if_t<detail::is_matrix3<RotationDerived>, int> = 0>
Vector3<typename RotationDerived::Scalar> to_body(
    const Eigen::MatrixBase<RotationDerived>& R_w_b,
    const Eigen::MatrixBase<OmegaDerived>& w_s) noexcept {
  static_assert(detail::is_vector3<OmegaDerived>, "w_s is a 3-vector");
  return R_w_b.transpose() * w_s;
}
/// w_b = R^T w_s for an SO3 R_w_b.
template <class OtherDerived, class OmegaDerived,
          std::enable_if_t<detail::is_vector3<OmegaDerived>, int> = 0>
Vector3<typename SO3Base<OtherDerived>::Scalar> to_body(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<OmegaDerived>& w_s) noexcept {
  return R_w_b.inverse() * w_s;
}

// ---------------------------------------------------------------------------------------------
// 2. Quaternion kinematics
// ---------------------------------------------------------------------------------------------

/// qdot = 1/2 q (0, w_b): the derivative of the unit quaternion q of R_w_b under the body
/// angular velocity w_b. In Euler-parameter form q = (eta, eps): eta_dot = -1/2 eps^T w_b,
/// eps_dot = 1/2 (eta I + hat(eps)) w_b.
template <class T, class OmegaDerived>
Quaternion<T> quaternion_derivative_body(const Quaternion<T>& q_w_b,
                                         const Eigen::MatrixBase<OmegaDerived>& w_b) noexcept {
  static_assert(detail::is_vector3<OmegaDerived>, "w_b is a 3-vector");
  return q_w_b * Quaternion<T>::pure(Vector3<T>(w_b / T(2)));
}

/// qdot = 1/2 (0, w_s) q: the derivative of q = q_w_b under the spatial angular velocity w_s.
/// In Euler-parameter form: eta_dot = -1/2 eps^T w_s, eps_dot = 1/2 (eta I - hat(eps)) w_s.
template <class T, class OmegaDerived>
Quaternion<T> quaternion_derivative_spatial(const Quaternion<T>& q_w_b,
                                            const Eigen::MatrixBase<OmegaDerived>& w_s) noexcept {
  static_assert(detail::is_vector3<OmegaDerived>, "w_s is a 3-vector");
  return Quaternion<T>::pure(Vector3<T>(w_s / T(2))) * q_w_b;
}

/// Body angular velocity from q and its derivative: w_b = 2 vec(q* qdot)/|q|^2, the inverse
/// of quaternion_derivative_body. The component of qdot along q (a change of |q|, not a
/// rotation) only feeds the real part of q* qdot, which is discarded; dividing by |q|^2 makes
/// the result that of the rotation q/|q|, so q need not be exactly unit. Precondition: q != 0.
template <class T>
Vector3<T> body_angular_velocity(const Quaternion<T>& q_w_b,
                                 const Quaternion<T>& q_w_b_dot) noexcept {
  return (T(2) / q_w_b.squared_norm()) * (q_w_b.conjugate() * q_w_b_dot).vec();
}

/// Spatial angular velocity from q and its derivative: w_s = 2 vec(qdot q*)/|q|^2, the inverse
/// of quaternion_derivative_spatial (the radial part of qdot is discarded, as above).
template <class T>
Vector3<T> spatial_angular_velocity(const Quaternion<T>& q_w_b,
                                    const Quaternion<T>& q_w_b_dot) noexcept {
  return (T(2) / q_w_b.squared_norm()) * (q_w_b_dot * q_w_b.conjugate()).vec();
}

/// The 4x3 matrix G_b(q) with d/dt q.wxyz() = G_b w_b: in Euler-parameter form q = (eta, eps),
/// G_b = 1/2 [[-eps^T], [eta I + hat(eps)]]. Rows in (w, x, y, z) order, the order of the
/// lecture notes (not the storage order). G_b^T G_b = I/4 for unit q.
template <class T>
Eigen::Matrix<T, 4, 3> quaternion_rate_matrix_body_wxyz(const Quaternion<T>& q_w_b) noexcept {
  Eigen::Matrix<T, 4, 3> g;
  g.row(0) = -q_w_b.vec().transpose() / T(2);
  g.template bottomRows<3>() = (q_w_b.w() * Matrix3<T>::Identity() + hat(q_w_b.vec())) / T(2);
  return g;
}

/// The 4x3 matrix G_s(q) with d/dt q.wxyz() = G_s w_s: G_s = 1/2 [[-eps^T], [eta I - hat(eps)]].
/// Rows in (w, x, y, z) order.
template <class T>
Eigen::Matrix<T, 4, 3> quaternion_rate_matrix_spatial_wxyz(const Quaternion<T>& q_w_b) noexcept {
  Eigen::Matrix<T, 4, 3> g;
  g.row(0) = -q_w_b.vec().transpose() / T(2);
  g.template bottomRows<3>() = (q_w_b.w() * Matrix3<T>::Identity() - hat(q_w_b.vec())) / T(2);
  return g;
}

// ---------------------------------------------------------------------------------------------
// 3. Integration
// ---------------------------------------------------------------------------------------------

/// Exact step for a constant body angular velocity w_b over dt seconds: R(t + dt) =
/// R exp(w_b dt). No truncation error: the only error is rounding, and SO3's product pulls
/// the quaternion back to unit norm each step, so |q| stays within a few ulp of 1 over any
/// number of steps (tested to 4 eps over 10^6 steps).
template <class OtherDerived, class OmegaDerived>
SO3<typename SO3Base<OtherDerived>::Scalar> integrate_body_rate(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<OmegaDerived>& w_b,
    typename SO3Base<OtherDerived>::Scalar dt) noexcept {
  using T = typename SO3Base<OtherDerived>::Scalar;
  return R_w_b * SO3<T>::exp(Vector3<T>(w_b * dt));
}

/// Exact step for a constant spatial angular velocity w_s over dt: R(t + dt) = exp(w_s dt) R.
template <class OtherDerived, class OmegaDerived>
SO3<typename SO3Base<OtherDerived>::Scalar> integrate_spatial_rate(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<OmegaDerived>& w_s,
    typename SO3Base<OtherDerived>::Scalar dt) noexcept {
  using T = typename SO3Base<OtherDerived>::Scalar;
  return SO3<T>::exp(Vector3<T>(w_s * dt)) * R_w_b;
}

/// Exact step of a unit quaternion for a constant body rate: q(t + dt) = q exp((0, w_b dt/2)),
/// with the same one-multiply norm correction as SO3's product (|q| stays within a few ulp of
/// 1). Precondition: q is unit (to rounding); q and -q stay distinct (no canonicalisation).
template <class T, class OmegaDerived>
Quaternion<T> integrate_body_rate(const Quaternion<T>& q_w_b,
                                  const Eigen::MatrixBase<OmegaDerived>& w_b,
                                  typename Quaternion<T>::Scalar dt) noexcept {
  return integrate_body_rate(SO3<T>::from_quaternion_unchecked(q_w_b), w_b, dt).quaternion();
}

/// Exact step of a unit quaternion for a constant spatial rate: q(t + dt) = exp((0, w_s dt/2)) q.
template <class T, class OmegaDerived>
Quaternion<T> integrate_spatial_rate(const Quaternion<T>& q_w_b,
                                     const Eigen::MatrixBase<OmegaDerived>& w_s,
                                     typename Quaternion<T>::Scalar dt) noexcept {
  return integrate_spatial_rate(SO3<T>::from_quaternion_unchecked(q_w_b), w_s, dt).quaternion();
}

/// Exact step for a constant body twist xi_b = (v_b, w_b) over dt: T(t + dt) = T exp(xi_b dt)
/// (a screw motion). SE3's product corrects the quaternion's norm, so it stays unit to a few
/// ulp over any number of steps.
template <class OtherDerived, class DX>
SE3<typename SE3Base<OtherDerived>::Scalar> integrate_body_twist(
    const SE3Base<OtherDerived>& T_w_b, const Eigen::MatrixBase<DX>& xi_b,
    typename SE3Base<OtherDerived>::Scalar dt) noexcept {
  using T = typename SE3Base<OtherDerived>::Scalar;
  static_assert(DX::RowsAtCompileTime == 6 && DX::ColsAtCompileTime == 1, "xi_b is a 6-vector");
  return T_w_b * SE3<T>::exp(Vector6<T>(xi_b * dt));
}

/// Exact step for a constant spatial twist xi_s = (v_s, w_s) over dt: T(t + dt) =
/// exp(xi_s dt) T.
template <class OtherDerived, class DX>
SE3<typename SE3Base<OtherDerived>::Scalar> integrate_spatial_twist(
    const SE3Base<OtherDerived>& T_w_b, const Eigen::MatrixBase<DX>& xi_s,
    typename SE3Base<OtherDerived>::Scalar dt) noexcept {
  using T = typename SE3Base<OtherDerived>::Scalar;
  static_assert(DX::RowsAtCompileTime == 6 && DX::ColsAtCompileTime == 1, "xi_s is a 6-vector");
  return SE3<T>::exp(Vector6<T>(xi_s * dt)) * T_w_b;
}

/// One step of Runge-Kutta-Munthe-Kaas of order 4 (RKMK4) for Rdot = R hat(w_b(t, R)): the
/// classical RK4 tableau applied to u' = dexp_u^-1 w_b in the Lie algebra, for
/// R(t + s) = R exp(u(s)), u(0) = 0:
///
///     k1 = w(t, R),  k2 = J_r^-1(h/2 k1) w(t + h/2, R exp(h/2 k1)),
///     k3 = J_r^-1(h/2 k2) w(t + h/2, R exp(h/2 k2)),  k4 = J_r^-1(h k3) w(t + h, R exp(h k3)),
///     R(t + h) = R exp(h/6 (k1 + 2 k2 + 2 k3 + k4)),
///
/// with J_r^-1(u) w = w + u x w/2 + u x (u x w)/12 (enough for order 4).
/// Why RKMK4: every stage is R exp(u), so the state is a rotation at every stage (no
/// projection, no drift off SO3); the rate may depend on the attitude as well as on time (as
/// in a rigid body's coupled equations), where a Magnus expansion would not apply; it is
/// exact for a constant rate (all stages agree, the step is R exp(w h)); and a rate that
/// depends on time only (`w_b(t)`) costs a single exponential per step, since the stage
/// attitudes are then never formed.
/// `w_b` is callable as `w_b(t)` or `w_b(t, const SO3<T>& R_w_b)` and returns the body angular
/// velocity (rad/s) as a 3-vector. Global error O(dt^4).
template <class OtherDerived, class F>
SO3<typename SO3Base<OtherDerived>::Scalar> rkmk4_step_body(
    const SO3Base<OtherDerived>& R_w_b, F&& w_b, typename SO3Base<OtherDerived>::Scalar t,
    typename SO3Base<OtherDerived>::Scalar dt) {
  using T = typename SO3Base<OtherDerived>::Scalar;
  using V = Vector3<T>;
  const SO3<T> r0 = R_w_b;
  const T h2 = dt / T(2);
  const V k1 = detail::call_rate<T>(w_b, t, [&] { return r0; });
  const V u2 = h2 * k1;
  const V k2 = detail::dexpinv_body(
      u2, detail::call_rate<T>(w_b, t + h2, [&] { return SO3<T>(r0 * SO3<T>::exp(u2)); }));
  const V u3 = h2 * k2;
  const V k3 = detail::dexpinv_body(
      u3, detail::call_rate<T>(w_b, t + h2, [&] { return SO3<T>(r0 * SO3<T>::exp(u3)); }));
  const V u4 = dt * k3;
  const V k4 = detail::dexpinv_body(
      u4, detail::call_rate<T>(w_b, t + dt, [&] { return SO3<T>(r0 * SO3<T>::exp(u4)); }));
  const V u = (dt / T(6)) * (k1 + T(2) * (k2 + k3) + k4);
  return r0 * SO3<T>::exp(u);
}

/// RKMK4 for Rdot = hat(w_s(t, R)) R (spatial rate), with R(t + s) = exp(u(s)) R and
/// u' = J_l^-1(u) w_s = w - u x w/2 + u x (u x w)/12; otherwise as rkmk4_step_body.
/// `w_s` is callable as `w_s(t)` or `w_s(t, const SO3<T>& R_w_b)`.
template <class OtherDerived, class F>
SO3<typename SO3Base<OtherDerived>::Scalar> rkmk4_step_spatial(
    const SO3Base<OtherDerived>& R_w_b, F&& w_s, typename SO3Base<OtherDerived>::Scalar t,
    typename SO3Base<OtherDerived>::Scalar dt) {
  using T = typename SO3Base<OtherDerived>::Scalar;
  using V = Vector3<T>;
  const SO3<T> r0 = R_w_b;
  const T h2 = dt / T(2);
  const V k1 = detail::call_rate<T>(w_s, t, [&] { return r0; });
  const V u2 = h2 * k1;
  const V k2 = detail::dexpinv_spatial(
      u2, detail::call_rate<T>(w_s, t + h2, [&] { return SO3<T>(SO3<T>::exp(u2) * r0); }));
  const V u3 = h2 * k2;
  const V k3 = detail::dexpinv_spatial(
      u3, detail::call_rate<T>(w_s, t + h2, [&] { return SO3<T>(SO3<T>::exp(u3) * r0); }));
  const V u4 = dt * k3;
  const V k4 = detail::dexpinv_spatial(
      u4, detail::call_rate<T>(w_s, t + dt, [&] { return SO3<T>(SO3<T>::exp(u4) * r0); }));
  const V u = (dt / T(6)) * (k1 + T(2) * (k2 + k3) + k4);
  return SO3<T>::exp(u) * r0;
}

/// rkmk4_step_body for a unit quaternion q_w_b (the stages are unit quaternions). `w_b` is
/// callable as `w_b(t)` or `w_b(t, const Quaternion<T>& q_w_b)`.
template <class T, class F>
Quaternion<T> rkmk4_step_body(const Quaternion<T>& q_w_b, F&& w_b, typename Quaternion<T>::Scalar t,
                              typename Quaternion<T>::Scalar dt) {
  const SO3<T> r = SO3<T>::from_quaternion_unchecked(q_w_b);
  if constexpr (std::is_invocable_v<F&, T>) {
    return rkmk4_step_body(r, w_b, t, dt).quaternion();
  } else {
    auto f = [&](T s, const SO3<T>& x) { return Vector3<T>(w_b(s, x.quaternion())); };
    return rkmk4_step_body(r, f, t, dt).quaternion();
  }
}

/// rkmk4_step_spatial for a unit quaternion q_w_b. `w_s` is callable as `w_s(t)` or
/// `w_s(t, const Quaternion<T>& q_w_b)`.
template <class T, class F>
Quaternion<T> rkmk4_step_spatial(const Quaternion<T>& q_w_b, F&& w_s,
                                 typename Quaternion<T>::Scalar t,
                                 typename Quaternion<T>::Scalar dt) {
  const SO3<T> r = SO3<T>::from_quaternion_unchecked(q_w_b);
  if constexpr (std::is_invocable_v<F&, T>) {
    return rkmk4_step_spatial(r, w_s, t, dt).quaternion();
  } else {
    auto f = [&](T s, const SO3<T>& x) { return Vector3<T>(w_s(s, x.quaternion())); };
    return rkmk4_step_spatial(r, f, t, dt).quaternion();
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Twists and moving frames
// ---------------------------------------------------------------------------------------------

/// Body twist xi_b = vee(T^-1 Tdot) = (R^T tdot, vee(R^T Rdot)) of T = T_w_b = (R, t) with
/// derivative T_dot (4x4; its bottom row is ignored): v_b is the velocity of the body origin
/// and w_b the angular velocity, both in body axes. The rotation block's skew part is used.
template <class OtherDerived, class RateDerived>
Vector6<typename SE3Base<OtherDerived>::Scalar> body_twist(
    const SE3Base<OtherDerived>& T_w_b, const Eigen::MatrixBase<RateDerived>& T_w_b_dot) noexcept {
  using T = typename SE3Base<OtherDerived>::Scalar;
  static_assert(detail::is_matrix4<RateDerived>, "T_dot is a 4x4 matrix");
  const Matrix3<T> rt = T_w_b.rotation().matrix().transpose();
  return detail::stack(rt * T_w_b_dot.template topRightCorner<3, 1>(),
                       vee(Matrix3<T>(rt * T_w_b_dot.template topLeftCorner<3, 3>())));
}
/// Body twist vee(T^-1 Tdot) of a homogeneous matrix T_w_b (assumed a rigid motion).
template <class DT, class RateDerived, std::enable_if_t<detail::is_matrix4<DT>, int> = 0>
Vector6<typename DT::Scalar> body_twist(const Eigen::MatrixBase<DT>& T_w_b,
                                        const Eigen::MatrixBase<RateDerived>& T_w_b_dot) noexcept {
  using T = typename DT::Scalar;
  static_assert(detail::is_matrix4<RateDerived>, "T_dot is a 4x4 matrix");
  const Matrix3<T> rt = T_w_b.template topLeftCorner<3, 3>().transpose();
  return detail::stack(rt * T_w_b_dot.template topRightCorner<3, 1>(),
                       vee(Matrix3<T>(rt * T_w_b_dot.template topLeftCorner<3, 3>())));
}

/// Spatial twist xi_s = vee(Tdot T^-1) = (tdot - w_s x t, vee(Rdot R^T)) of T = T_w_b: w_s is
/// the angular velocity in world axes and v_s the velocity of the body point that is
/// momentarily at the world origin. The rotation block's skew part is used.
template <class OtherDerived, class RateDerived>
Vector6<typename SE3Base<OtherDerived>::Scalar> spatial_twist(
    const SE3Base<OtherDerived>& T_w_b, const Eigen::MatrixBase<RateDerived>& T_w_b_dot) noexcept {
  using T = typename SE3Base<OtherDerived>::Scalar;
  static_assert(detail::is_matrix4<RateDerived>, "T_dot is a 4x4 matrix");
  const Vector3<T> w = vee(
      Matrix3<T>(T_w_b_dot.template topLeftCorner<3, 3>() * T_w_b.rotation().matrix().transpose()));
  return detail::stack(Vector3<T>(T_w_b_dot.template topRightCorner<3, 1>()) -
                           w.cross(Vector3<T>(T_w_b.translation())),
                       w);
}
/// Spatial twist vee(Tdot T^-1) of a homogeneous matrix T_w_b (assumed a rigid motion).
template <class DT, class RateDerived, std::enable_if_t<detail::is_matrix4<DT>, int> = 0>
Vector6<typename DT::Scalar> spatial_twist(
    const Eigen::MatrixBase<DT>& T_w_b, const Eigen::MatrixBase<RateDerived>& T_w_b_dot) noexcept {
  using T = typename DT::Scalar;
  static_assert(detail::is_matrix4<RateDerived>, "T_dot is a 4x4 matrix");
  const Vector3<T> w = vee(Matrix3<T>(T_w_b_dot.template topLeftCorner<3, 3>() *
                                      T_w_b.template topLeftCorner<3, 3>().transpose()));
  return detail::stack(Vector3<T>(T_w_b_dot.template topRightCorner<3, 1>()) -
                           w.cross(Vector3<T>(T_w_b.template topRightCorner<3, 1>())),
                       w);
}

/// Tdot = T hat(xi_b) (4x4): the derivative of T = T_w_b under the body twist xi_b = (v_b, w_b).
template <class OtherDerived, class DX>
Matrix4<typename SE3Base<OtherDerived>::Scalar> pose_derivative_body(
    const SE3Base<OtherDerived>& T_w_b, const Eigen::MatrixBase<DX>& xi_b) noexcept {
  static_assert(DX::RowsAtCompileTime == 6 && DX::ColsAtCompileTime == 1, "xi_b is a 6-vector");
  return T_w_b.matrix() * hat(xi_b);
}

/// Tdot = hat(xi_s) T (4x4): the derivative of T = T_w_b under the spatial twist xi_s.
template <class OtherDerived, class DX>
Matrix4<typename SE3Base<OtherDerived>::Scalar> pose_derivative_spatial(
    const SE3Base<OtherDerived>& T_w_b, const Eigen::MatrixBase<DX>& xi_s) noexcept {
  static_assert(DX::RowsAtCompileTime == 6 && DX::ColsAtCompileTime == 1, "xi_s is a 6-vector");
  return hat(xi_s) * T_w_b.matrix();
}

/// xi_s = Ad_T xi_b = (R v_b + t x (R w_b), R w_b): the body twist of T = T_w_b as a spatial
/// twist.
template <class OtherDerived, class DX, std::enable_if_t<DX::RowsAtCompileTime == 6, int> = 0>
Vector6<typename SE3Base<OtherDerived>::Scalar> to_spatial(
    const SE3Base<OtherDerived>& T_w_b, const Eigen::MatrixBase<DX>& xi_b) noexcept {
  return T_w_b.apply_adjoint(xi_b);
}

/// xi_b = Ad_T^-1 xi_s = (R^T (v_s - t x w_s), R^T w_s): the spatial twist of T = T_w_b as a
/// body twist.
template <class OtherDerived, class DX, std::enable_if_t<DX::RowsAtCompileTime == 6, int> = 0>
Vector6<typename SE3Base<OtherDerived>::Scalar> to_body(
    const SE3Base<OtherDerived>& T_w_b, const Eigen::MatrixBase<DX>& xi_s) noexcept {
  using T = typename SE3Base<OtherDerived>::Scalar;
  const SO3<T> rt = T_w_b.rotation().inverse();
  const Vector3<T> w = xi_s.template tail<3>();
  const Vector3<T> v =
      Vector3<T>(xi_s.template head<3>()) - Vector3<T>(T_w_b.translation()).cross(w);
  return detail::stack(rt * v, rt * w);
}

/// Velocity in world axes of a point P that moves in a moving frame b (the lecture notes'
/// v_P = v_O + w x r + r_dot_rel): the frame's origin O moves with velocity v_o_w (world
/// axes), the frame turns with R_w_b and body angular velocity w_b, and P sits at r_b from O
/// with rate r_dot_b (both in frame-b coordinates, r_dot_b the derivative of those
/// coordinates). v_P_w = v_o_w + R (w_b x r_b + r_dot_b).
template <class OtherDerived, class D1, class D2, class D3, class D4>
Vector3<typename SO3Base<OtherDerived>::Scalar> point_velocity(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<D1>& v_o_w,
    const Eigen::MatrixBase<D2>& w_b, const Eigen::MatrixBase<D3>& r_b,
    const Eigen::MatrixBase<D4>& r_dot_b) noexcept {
  using T = typename SO3Base<OtherDerived>::Scalar;
  const Vector3<T> w = w_b;
  const Vector3<T> r = r_b;
  return Vector3<T>(v_o_w) + R_w_b * Vector3<T>(w.cross(r) + r_dot_b);
}

/// Acceleration in world axes of a point P moving in a moving frame b (the notes'
/// a_P = a_O + r_ddot_rel + 2 w x r_dot_rel + alpha x r + w x (w x r)): a_o_w is the origin's
/// acceleration (world axes); w_b and alpha_b = d/dt w_b the frame's angular velocity and
/// acceleration in body axes (alpha_b is also R^T d/dt w_s); r_b, r_dot_b, r_ddot_b the point's
/// frame-b coordinates and their derivatives. The terms in the bracket are the relative,
/// Coriolis, Euler and centripetal accelerations, computed in body axes and rotated once.
template <class OtherDerived, class D1, class D2, class D3, class D4, class D5, class D6>
Vector3<typename SO3Base<OtherDerived>::Scalar> point_acceleration(
    const SO3Base<OtherDerived>& R_w_b, const Eigen::MatrixBase<D1>& a_o_w,
    const Eigen::MatrixBase<D2>& w_b, const Eigen::MatrixBase<D3>& alpha_b,
    const Eigen::MatrixBase<D4>& r_b, const Eigen::MatrixBase<D5>& r_dot_b,
    const Eigen::MatrixBase<D6>& r_ddot_b) noexcept {
  using T = typename SO3Base<OtherDerived>::Scalar;
  const Vector3<T> w = w_b;
  const Vector3<T> r = r_b;
  const Vector3<T> rel = Vector3<T>(r_ddot_b) + T(2) * w.cross(Vector3<T>(r_dot_b)) +
                         Vector3<T>(alpha_b).cross(r) + w.cross(w.cross(r));
  return Vector3<T>(a_o_w) + R_w_b * rel;
}

/// @}

}  // namespace rigid
