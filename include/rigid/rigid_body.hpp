/// @file
/// rigid::RigidBody — mass properties and the Newton-Euler equations of a free rigid body,
/// with inertia-tensor helpers (rotation, parallel-axis shift, principal axes, validity).
///
/// The state is (p_w, v_w, R_w_b, w_b): the centre of mass's position and velocity in world
/// axes, the orientation of the body frame b (origin at the centre of mass) in the world, and
/// the body angular velocity w_b = vee(R^T Rdot). The equations (the lecture notes'
/// Newton-Euler equations) are
///
///     m p_ddot = F_w,   R_dot = R hat(w_b),   I w_b_dot + w_b x (I w_b) = M_b,
///
/// with I the inertia tensor about the centre of mass in body axes (any symmetric positive
/// definite tensor, not only a principal one), F_w the resultant force in world axes and M_b
/// the resultant moment about the centre of mass in body axes. SI units.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "rigid/common.hpp"
#include "rigid/detail/traits.hpp"
#include "rigid/kinematics.hpp"
#include "rigid/so3.hpp"

namespace rigid {

/// @addtogroup kinematics
/// @{

template <class T>
class RigidBody;

/// RigidBody over double and over float.
///@{
using RigidBodyd = RigidBody<double>;
using RigidBodyf = RigidBody<float>;
///@}

// ---------------------------------------------------------------------------------------------
// Inertia helpers
// ---------------------------------------------------------------------------------------------

/// The same inertia tensor (about the same point) expressed in frame a: I_a = R_a_b I_b R_a_b^T,
/// so that I_a (R w) = R (I_b w) and w^T I_b w = (R w)^T I_a (R w).
template <class OtherDerived, class InertiaDerived>
Matrix3<typename SO3Base<OtherDerived>::Scalar> rotate_inertia(
    const SO3Base<OtherDerived>& R_a_b, const Eigen::MatrixBase<InertiaDerived>& I_b) noexcept {
  using T = typename SO3Base<OtherDerived>::Scalar;
  const Matrix3<T> r = R_a_b.matrix();
  return r * Matrix3<T>(I_b) * r.transpose();
}

/// Parallel-axis (Huygens-Steiner) theorem: the inertia about a point P of a body of mass
/// `mass` whose inertia about its centre of mass is I_c, I_P = I_c + m (|d|^2 I - d d^T), where
/// d is the offset between P and the centre of mass (either sign), all in the same axes. The
/// shift only adds inertia: the centre of mass has the smallest tensor of all points.
template <class InertiaDerived, class RotationDerived>
Matrix3<typename InertiaDerived::Scalar> parallel_axis(
    const Eigen::MatrixBase<InertiaDerived>& I_c, typename InertiaDerived::Scalar mass,
    const Eigen::MatrixBase<RotationDerived>& d) noexcept {
  using T = typename InertiaDerived::Scalar;
  static_assert(RotationDerived::RowsAtCompileTime == 3 && RotationDerived::ColsAtCompileTime == 1,
                "d is a 3-vector");
  const Vector3<T> v = d;
  return Matrix3<T>(I_c) + mass * (v.squaredNorm() * Matrix3<T>::Identity() - v * v.transpose());
}

/// Principal moments (ascending) and principal axes of an inertia tensor: I_b = R_b_p
/// diag(moments) R_b_p^T, the columns of R_b_p being the principal axes in body axes, made
/// right-handed (det = +1). For repeated moments the axes in that eigenspace are one valid
/// choice among many.
template <class T>
struct PrincipalInertia {
  /// The principal moments of inertia (kg m^2), ascending.
  Vector3<T> moments;
  /// The principal axes: the rotation from the principal frame p to the body frame b.
  SO3<T> R_b_p;
};

namespace detail {

/// Why the tensor is not an inertia tensor, or an empty string when it is one (tol as
/// check_inertia). The tests look at values only: for an autodiff scalar they run on the values
/// of its entries (scalar_value), in the builtin type of T's precision, so the eigensolver is
/// never instantiated for the autodiff type; for float, double and long double that is T.
template <class T>
std::string inertia_problem(const Matrix3<T>& I_in, T tol_in) {
  using V = literal_t<T>;
  Matrix3<V> I;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) I(r, c) = scalar_value(I_in(r, c));
  const V tol = scalar_value(tol_in);
  std::ostringstream os;
  if (!I.allFinite()) return "it has a non-finite entry (NaN or inf); expected a finite matrix";
  const V asym = (I - I.transpose()).norm();
  if (!(asym <= tol * I.norm())) {
    os << "it is not symmetric: |I - I^T| = " << asym << " exceeds tol |I| = " << tol * I.norm()
       << "; expected a symmetric matrix";
    return os.str();
  }
  const Matrix3<V> s = (I + I.transpose()) / V(2);
  Eigen::SelfAdjointEigenSolver<Matrix3<V>> es(s, Eigen::EigenvaluesOnly);
  const Vector3<V> m = es.eigenvalues();  // ascending
  if (!(m(0) > tol * m(2))) {
    os << "it is not positive definite: principal moments (" << m(0) << ", " << m(1) << ", " << m(2)
       << "); expected every principal moment > 0 (above tol times the largest)";
    return os.str();
  }
  if (!(m(0) + m(1) - m(2) >= -tol * m(2))) {
    os << "it violates the triangle inequality: principal moments " << m(0) << " + " << m(1)
       << " < " << m(2) << "; expected each principal moment <= the sum of the other two";
    return os.str();
  }
  return {};
}

}  // namespace detail

/// True when I is an inertia tensor: finite, symmetric (|I - I^T| <= tol |I|, Frobenius),
/// positive definite (smallest principal moment > tol times the largest: Euler's equations
/// need I invertible) and obeying the triangle inequality I_1 + I_2 >= I_3 (1 - tol) for the
/// principal moments (equality is a lamina). Default tol sqrt(epsilon).
template <class InertiaDerived>
bool is_valid_inertia(
    const Eigen::MatrixBase<InertiaDerived>& I,
    typename InertiaDerived::Scalar tol = default_tolerance<typename InertiaDerived::Scalar>()) {
  using T = typename InertiaDerived::Scalar;
  return detail::inertia_problem<T>(Matrix3<T>(I), tol).empty();
}

/// Throws std::invalid_argument, saying which test failed (non-finite, not symmetric, not
/// positive definite, triangle inequality), unless is_valid_inertia(I, tol).
template <class InertiaDerived>
void check_inertia(
    const Eigen::MatrixBase<InertiaDerived>& I,
    typename InertiaDerived::Scalar tol = default_tolerance<typename InertiaDerived::Scalar>()) {
  using T = typename InertiaDerived::Scalar;
  const std::string p = detail::inertia_problem<T>(Matrix3<T>(I), tol);
  if (!p.empty())
    RIGID_THROW(std::invalid_argument,
                "rigid::check_inertia: the matrix is not an inertia tensor: " + p);
}

namespace detail {

/// The symmetric eigen-decomposition (I + I^T)/2 = axes diag(moments) axes^T behind
/// principal_axes, for a builtin floating type T: moments ascending, the axes' third column
/// negated if needed to make det(axes) = +1.
template <class T>
void principal_decomposition(const Matrix3<T>& I, Vector3<T>& moments, Matrix3<T>& axes) {
  Eigen::SelfAdjointEigenSolver<Matrix3<T>> es((I + I.transpose()) / T(2));
  axes = es.eigenvectors();
  if (axes.determinant() < T(0)) axes.col(2) = -axes.col(2);
  moments = es.eigenvalues();
}

/// principal_axes for a first-order autodiff scalar T (autodiff_parts): the decomposition of
/// the values (principal_decomposition, so the values are the builtin type's bit for bit),
/// then the derivatives by first-order perturbation theory, direction by direction. With
/// dS = (dI + dI^T)/2, M = V^T dS V (V the axes, columns v_i) and moments l_i:
/// dl_i = M_ii, and dV = V hat(omega) with hat(omega)_ji = M_ji/(l_i - l_j) (j != i), i.e.
/// dv_i = sum_j M_ji/(l_i - l_j) v_j, so that R_b_p(e) = R_b_p exp(e omega) and the
/// quaternion moves as dq = q (omega/2, 0). Moments within `gap` of each other form a cluster
/// (a repeated moment): within it hat(omega)_ji = 0 and dl is the ascending eigenvalues of
/// the cluster's block of M.
template <class T>
PrincipalInertia<T> principal_axes_autodiff(const Matrix3<T>& I, literal_t<T> gap_tol) {
  using Parts = autodiff_parts<T>;
  using U = typename Parts::Value;
  using D = typename Parts::Derivatives;
  static_assert(std::is_floating_point_v<U>,
                "principal_axes takes float, double, long double or a first-order autodiff "
                "scalar (ceres::Jet, Eigen::AutoDiffScalar) whose value is one of them");
  Matrix3<U> value;
  Eigen::Index n = D::RowsAtCompileTime == Eigen::Dynamic ? 0 : D::RowsAtCompileTime;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      value(r, c) = Parts::value(I(r, c));
      n = std::max<Eigen::Index>(n, Parts::derivatives(I(r, c)).size());
    }
  Vector3<U> l;
  Matrix3<U> V;
  principal_decomposition(value, l, V);
  const SO3<U> R = SO3<U>::from_matrix_unchecked(V);
  const Eigen::Matrix<U, 4, 1> q = R.coeffs();  // x, y, z, w
  // Cluster ids: neighbours (ascending) closer than the gap share one.
  const U gap = static_cast<U>(gap_tol) * l(2);
  const int id[3] = {0, l(1) - l(0) <= gap ? 0 : 1,
                     (l(1) - l(0) <= gap ? 0 : 1) + (l(2) - l(1) <= gap ? 0 : 1)};
  const auto omega_ji = [&](const Matrix3<U>& M, int j, int i) {
    return id[j] == id[i] ? U(0) : U(M(j, i) / (l(i) - l(j)));
  };
  std::array<D, 3> dl;
  std::array<D, 4> dq;
  for (auto& d : dl) d = D::Zero(n);
  for (auto& d : dq) d = D::Zero(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    Matrix3<U> dI;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) {
        const D& d = Parts::derivatives(I(r, c));
        dI(r, c) = k < d.size() ? U(d(k)) : U(0);
      }
    const Matrix3<U> M = V.transpose() * ((dI + dI.transpose()) / U(2)) * V;
    Vector3<U> m = M.diagonal();
    if (id[2] == 0) {  // all three repeated: the eigenvalues of dS itself
      m = Eigen::SelfAdjointEigenSolver<Matrix3<U>>(M, Eigen::EigenvaluesOnly).eigenvalues();
    } else {
      for (int i = 0; i < 2; ++i)
        if (id[i] == id[i + 1]) {  // a pair: the 2x2 block's eigenvalues, ascending
          using std::hypot;
          const U mean = (M(i, i) + M(i + 1, i + 1)) / U(2);
          const U radius = hypot((M(i, i) - M(i + 1, i + 1)) / U(2), M(i, i + 1));
          m(i) = mean - radius;
          m(i + 1) = mean + radius;
        }
    }
    const Vector3<U> w(omega_ji(M, 2, 1), omega_ji(M, 0, 2), omega_ji(M, 1, 0));
    // dq = q (w/2, 0): vector part (q_w w + q_v x w)/2, scalar part -q_v . w/2.
    const Vector3<U> qv = q.template head<3>();
    const Vector3<U> dv = (q(3) * w + qv.cross(w)) / U(2);
    for (int i = 0; i < 3; ++i) {
      dl[size_t(i)](k) = m(i);
      dq[size_t(i)](k) = dv(i);
    }
    dq[3](k) = -qv.dot(w) / U(2);
  }
  const Vector3<T> moments(T(l(0), dl[0]), T(l(1), dl[1]), T(l(2), dl[2]));
  return {moments, SO3<T>::from_quaternion_unchecked(Quaternion<T>::from_xyzw(
                       T(q(0), dq[0]), T(q(1), dq[1]), T(q(2), dq[2]), T(q(3), dq[3])))};
}

/// principal_axes without the validation, I a valid inertia tensor (precondition): the
/// decomposition itself for a builtin floating type, principal_axes_autodiff for an autodiff
/// scalar (gap_tol its relative threshold for repeated moments).
template <class T>
PrincipalInertia<T> principal_axes_unchecked(const Matrix3<T>& I, literal_t<T> gap_tol) {
  if constexpr (std::is_floating_point_v<T>) {
    Vector3<T> moments;
    Matrix3<T> v;
    principal_decomposition(I, moments, v);
    return {moments, SO3<T>::from_matrix_unchecked(v)};
  } else {
    return principal_axes_autodiff(I, gap_tol);
  }
}

}  // namespace detail

/// Principal moments (ascending) and axes of the inertia tensor I_b by a symmetric
/// eigen-decomposition (of (I + I^T)/2). Validates I_b as check_inertia and throws
/// std::invalid_argument if it is not an inertia tensor.
///
/// T is float, double, long double, or a first-order autodiff scalar (ceres::Jet,
/// Eigen::AutoDiffScalar). For an autodiff scalar the values are those of the decomposition
/// in the value type, bit for bit (the same sign and ordering convention), and the
/// derivatives follow by first-order perturbation theory (detail::principal_axes_autodiff):
/// d moment_i = v_i^T dS v_i and d v_i = sum_{j != i} (v_j^T dS v_i)/(moment_i - moment_j) v_j
/// (dS the derivative of (I + I^T)/2, v_i the axes), i.e. R_b_p moves as R_b_p exp(e omega),
/// the derivative of the continuous branch through the returned axes. Moments closer than
/// tol times the largest count as repeated; there the axes within the repeated eigenspace are
/// not differentiable (any rotation inside it is as valid), so their derivative is defined as
/// the one that does not turn them inside it (the eigenspace itself still moves exactly as the
/// tensor requires), and the derivatives of the repeated moments are the ascending eigenvalues
/// of dS projected on the eigenspace: for each seeded direction separately, the exact one-sided
/// derivative of the ascending moments along it (the moments are not differentiable there
/// either, so the derivatives of several directions are not one linear map).
template <class InertiaDerived>
PrincipalInertia<typename InertiaDerived::Scalar> principal_axes(
    const Eigen::MatrixBase<InertiaDerived>& I_b,
    typename InertiaDerived::Scalar tol = default_tolerance<typename InertiaDerived::Scalar>()) {
  using T = typename InertiaDerived::Scalar;
  const Matrix3<T> I = I_b;
  const std::string p = detail::inertia_problem<T>(I, tol);
  if (!p.empty())
    RIGID_THROW(std::invalid_argument,
                "rigid::principal_axes: the matrix is not an inertia tensor: " + p);
  return detail::principal_axes_unchecked(I, detail::scalar_value(tol));
}

// ---------------------------------------------------------------------------------------------
// State, derivative, wrench
// ---------------------------------------------------------------------------------------------

/// The state of a free rigid body: the centre of mass's position p_w (m) and velocity v_w
/// (m/s) in world axes, the orientation R_w_b of the body frame (origin at the centre of mass)
/// and the body angular velocity w_b = vee(R^T Rdot) (rad/s, body axes).
template <class T>
struct RigidBodyState {
  /// Position of the centre of mass in world axes (m).
  Vector3<T> p_w = Vector3<T>::Zero();
  /// Velocity of the centre of mass in world axes (m/s).
  Vector3<T> v_w = Vector3<T>::Zero();
  /// Orientation of the body frame in the world frame (maps body to world coordinates).
  SO3<T> R_w_b = SO3<T>();
  /// Body angular velocity, w_b = vee(R_w_b^T R_w_b_dot), in body axes (rad/s).
  Vector3<T> w_b = Vector3<T>::Zero();
};

/// The time derivative of a RigidBodyState: p_w_dot = v_w, v_w_dot = F_w/m, the attitude rate
/// as the body angular velocity (R_dot = R hat(w_b): see rotation_derivative_body) and w_b_dot
/// from Euler's equations.
template <class T>
struct RigidBodyStateDerivative {
  /// d p_w / dt = v_w (m/s, world axes).
  Vector3<T> p_w_dot = Vector3<T>::Zero();
  /// d v_w / dt = F_w / m (m/s^2, world axes).
  Vector3<T> v_w_dot = Vector3<T>::Zero();
  /// The attitude rate as the body angular velocity: R_w_b_dot = R_w_b hat(w_b) (rad/s).
  Vector3<T> w_b = Vector3<T>::Zero();
  /// d w_b / dt = I^-1 (M_b - w_b x I w_b), Euler's equations (rad/s^2, body axes).
  Vector3<T> w_b_dot = Vector3<T>::Zero();
};

/// A resultant force in world axes (N) and moment about the centre of mass in body axes (N m).
template <class T>
struct Wrench {
  /// The resultant force in world axes (N).
  Vector3<T> force_w = Vector3<T>::Zero();
  /// The resultant moment about the centre of mass in body axes (N m).
  Vector3<T> moment_b = Vector3<T>::Zero();
};

// ---------------------------------------------------------------------------------------------
// RigidBody
// ---------------------------------------------------------------------------------------------

/// A rigid body of mass m (kg) and inertia tensor I (kg m^2) about its centre of mass in body
/// axes, with the Newton-Euler state derivative and a fourth-order Lie-group integrator
/// (RKMK4, as rkmk4_step_body: the attitude advances by R exp(u), so it stays a rotation).
template <class T>
class RigidBody {
 public:
  /// The scalar type.
  using Scalar = T;
  /// A 3-vector over T.
  using Vector3 = rigid::Vector3<T>;
  /// A 3x3 matrix over T (inertia tensors).
  using Matrix3 = rigid::Matrix3<T>;
  /// The state (p_w, v_w, R_w_b, w_b).
  using State = RigidBodyState<T>;
  /// The state's time derivative.
  using Derivative = RigidBodyStateDerivative<T>;

  /// A body of the given mass and inertia about the centre of mass (body axes). The tensor is
  /// stored symmetrised. Throws std::invalid_argument unless mass is finite and > 0 and the
  /// tensor passes check_inertia(inertia_b, tol).
  RigidBody(T mass, const Matrix3& inertia_b, T tol = default_tolerance<T>())
      : mass_(checked_mass(mass)),
        inertia_(checked_inertia(inertia_b, tol)),
        inertia_inverse_(inertia_.inverse()) {}

  /// Mass m (kg).
  T mass() const noexcept { return mass_; }
  /// Inertia tensor about the centre of mass, body axes (kg m^2).
  const Matrix3& inertia() const noexcept { return inertia_; }
  /// Its inverse, computed once.
  const Matrix3& inertia_inverse() const noexcept { return inertia_inverse_; }
  /// The principal moments (ascending) and axes of inertia(), as rigid::principal_axes with
  /// the default tolerance for repeated moments (the tensor is valid: no validation).
  PrincipalInertia<T> principal_axes() const {
    return detail::principal_axes_unchecked(inertia_, detail::scalar_value(default_tolerance<T>()));
  }

  /// Euler's equations solved for the angular acceleration: w_b_dot = I^-1 (M_b - w_b x I w_b)
  /// (body axes, rad/s^2). With principal I = diag(I1, I2, I3) this is the notes' component
  /// form I1 w1_dot + (I3 - I2) w2 w3 = M1 (and cyclically).
  Vector3 angular_acceleration(const Vector3& w_b, const Vector3& moment_b) const noexcept {
    return inertia_inverse_ * (moment_b - w_b.cross(inertia_ * w_b));
  }

  /// State derivative under a resultant force F_w (world axes) and moment M_b about the
  /// centre of mass (body axes).
  Derivative derivative(const State& s, const Vector3& force_w,
                        const Vector3& moment_b) const noexcept {
    Derivative d;
    d.p_w_dot = s.v_w;
    d.v_w_dot = force_w / mass_;
    d.w_b = s.w_b;
    d.w_b_dot = angular_acceleration(s.w_b, moment_b);
    return d;
  }

  /// State derivative under a force F_b given in body axes (applied at the centre of mass:
  /// F_w = R F_b) and a body moment M_b.
  Derivative derivative_body_force(const State& s, const Vector3& force_b,
                                   const Vector3& moment_b) const noexcept {
    return derivative(s, Vector3(s.R_w_b * force_b), moment_b);
  }

  /// Kinetic energy 1/2 m |v_w|^2 + 1/2 w_b^T I w_b (J).
  T kinetic_energy(const State& s) const noexcept {
    return (mass_ * s.v_w.squaredNorm() + s.w_b.dot(inertia_ * s.w_b)) / T(2);
  }
  /// Rotational kinetic energy 1/2 w_b^T I w_b (J).
  T rotational_energy(const Vector3& w_b) const noexcept { return w_b.dot(inertia_ * w_b) / T(2); }
  /// Linear momentum m v_w (world axes, kg m/s).
  Vector3 linear_momentum(const State& s) const noexcept { return mass_ * s.v_w; }
  /// Angular momentum about the centre of mass in body axes, I w_b (kg m^2/s).
  Vector3 angular_momentum_body(const Vector3& w_b) const noexcept { return inertia_ * w_b; }
  /// Angular momentum about the centre of mass in world axes, R I w_b: constant under
  /// torque-free motion.
  Vector3 angular_momentum_world(const State& s) const noexcept {
    return s.R_w_b * Vector3(inertia_ * s.w_b);
  }

  /// One RKMK4 step of dt seconds from time t, the wrench given by `wrench(t, state)`
  /// (returning a Wrench<T>) at each of the four stages. The translational part is classical
  /// RK4; the attitude is R exp(u) at every stage, u from the stage rates through
  /// J_r^-1(u) w = w + u x w/2 + u x (u x w)/12. Global error O(dt^4).
  template <class F>
  State step(const State& s, T t, T dt, F&& wrench) const {
    const T h2 = dt / T(2);
    auto f = [&](T ts, const State& x) {
      const Wrench<T> w = wrench(ts, x);
      return derivative(x, w.force_w, w.moment_b);
    };
    const Derivative k1 = f(t, s);
    const Vector3 a1 = k1.w_b;
    const Vector3 u2 = h2 * a1;
    const Derivative k2 = f(t + h2, stage(s, k1, h2, u2));
    const Vector3 a2 = detail::dexpinv_body(u2, k2.w_b);
    const Vector3 u3 = h2 * a2;
    const Derivative k3 = f(t + h2, stage(s, k2, h2, u3));
    const Vector3 a3 = detail::dexpinv_body(u3, k3.w_b);
    const Vector3 u4 = dt * a3;
    const Derivative k4 = f(t + dt, stage(s, k3, dt, u4));
    const Vector3 a4 = detail::dexpinv_body(u4, k4.w_b);
    const T h6 = dt / T(6);
    State out;
    out.p_w = s.p_w + h6 * (k1.p_w_dot + T(2) * (k2.p_w_dot + k3.p_w_dot) + k4.p_w_dot);
    out.v_w = s.v_w + h6 * (k1.v_w_dot + T(2) * (k2.v_w_dot + k3.v_w_dot) + k4.v_w_dot);
    out.R_w_b = s.R_w_b * SO3<T>::exp(Vector3(h6 * (a1 + T(2) * (a2 + a3) + a4)));
    out.w_b = s.w_b + h6 * (k1.w_b_dot + T(2) * (k2.w_b_dot + k3.w_b_dot) + k4.w_b_dot);
    return out;
  }

  /// One RKMK4 step of dt seconds under a wrench held constant over the step: the force fixed
  /// in world axes, the moment fixed in body axes (it turns with the body).
  State step(const State& s, T dt, const Vector3& force_w, const Vector3& moment_b) const noexcept {
    const Wrench<T> w{force_w, moment_b};
    return step(s, T(0), dt, [&w](T, const State&) noexcept { return w; });
  }

 private:
  static State stage(const State& s, const Derivative& k, T h, const Vector3& u) noexcept {
    State x;
    x.p_w = s.p_w + h * k.p_w_dot;
    x.v_w = s.v_w + h * k.v_w_dot;
    x.R_w_b = s.R_w_b * SO3<T>::exp(u);
    x.w_b = s.w_b + h * k.w_b_dot;
    return x;
  }

  static T checked_mass(T mass) {
    using std::isfinite;
    if (!isfinite(mass) || !(mass > T(0))) {
      std::ostringstream os;
      os << "rigid::RigidBody: the mass is " << mass << "; expected a finite mass > 0 (kg)";
      RIGID_THROW(std::invalid_argument, os.str());
    }
    return mass;
  }

  static Matrix3 checked_inertia(const Matrix3& I, T tol) {
    const std::string p = detail::inertia_problem<T>(I, tol);
    if (!p.empty())
      RIGID_THROW(std::invalid_argument,
                  "rigid::RigidBody: the inertia is not an inertia tensor: " + p);
    return (I + I.transpose()) / T(2);
  }

  T mass_;
  Matrix3 inertia_;
  Matrix3 inertia_inverse_;
};

/// @}

}  // namespace rigid
