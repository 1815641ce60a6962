/// @file
/// rigid — Ceres Solver integration: SO3 and SE3 manifolds (ceres::Manifold) with analytic
/// Jacobians, and the common residuals as autodiff functors and as analytic cost functions.
///
/// Not included by rigid/rigid.hpp: it needs Ceres (>= 2.1, the ceres::Manifold API). Link
/// `rigid::ceres` (find_package(rigid COMPONENTS ceres)), which brings Ceres::ceres.
///
/// Layouts (the memory of rigid's types, so a parameter block is viewed in place with
/// Eigen::Map<SO3d> / Eigen::Map<SE3d>):
///
///     SO3: ambient 4 = (qx, qy, qz, qw), a unit Hamilton quaternion; tangent 3 = w.
///     SE3: ambient 7 = (qx, qy, qz, qw, tx, ty, tz); tangent 6 = (v, w), linear part first.
///
/// Perturbation: SO3Manifold, SE3Manifold are right-perturbation manifolds,
///
///     Plus(X, tau) = X exp(tau), Minus(Y, X) = log(X^-1 Y);
///
/// SO3LeftManifold, SE3LeftManifold the left ones,
///
///     Plus(X, tau) = exp(tau) X, Minus(Y, X) = log(Y X^-1).
///
/// See docs/ceres.md for the mapping to Ceres's, Sophus's and manif's manifolds.
#pragma once

#include <ceres/cost_function.h>
#include <ceres/manifold.h>
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "rigid/se3.hpp"
#include "rigid/so3.hpp"

namespace rigid::ceres {

/// @addtogroup ceres
/// @{

namespace detail {

/// d(q exp(d))/d d at d = 0 in (x, y, z, w) rows for right perturbation: q (d/2, 0), i.e.
/// 0.5 [[w I + hat(v)], [-v^T]] (4x3, column-major view written row by row by the caller);
/// for left perturbation (d/2, 0) q: 0.5 [[w I - hat(v)], [-v^T]].
template <bool Right>
Eigen::Matrix<double, 4, 3> quaternion_plus_jacobian(const double* q) noexcept {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double s = Right ? 1.0 : -1.0;
  Eigen::Matrix<double, 4, 3> j;
  j << w, -s * z, s * y,  //
      s * z, w, -s * x,   //
      -s * y, s * x, w,   //
      -x, -y, -z;
  return 0.5 * j;
}

/// d Minus(y, x)/d y at y = x for the rotation part (3x4): 2 [w I - hat(v), -v] (right,
/// log(x^-1 y)) or 2 [w I + hat(v), -v] (left, log(y x^-1)). Its product with the plus
/// Jacobian is I, and it is zero along y = x (the log of a quaternion does not see its norm).
template <bool Right>
Eigen::Matrix<double, 3, 4> quaternion_minus_jacobian(const double* q) noexcept {
  return 4.0 * quaternion_plus_jacobian<Right>(q).transpose();
}

/// Writes a column-major Eigen matrix into Ceres's row-major Jacobian array.
template <class M>
void write_row_major(const Eigen::MatrixBase<M>& m, double* out) noexcept {
  using RowMajor = Eigen::Matrix<double, M::RowsAtCompileTime, M::ColsAtCompileTime,
                                 M::ColsAtCompileTime == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
  Eigen::Map<RowMajor> view(out);
  view = m;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Manifolds
// ---------------------------------------------------------------------------------------------

/// SO3 as a ceres::Manifold: ambient (qx, qy, qz, qw), the storage of rigid::SO3d; tangent w.
/// Right = true: Plus(q, w) = q exp(w), Minus(p, q) = log(q^-1 p) (rigid's plus and minus);
/// Right = false: Plus(q, w) = exp(w) q, Minus(p, q) = log(p q^-1) (lplus, lminus).
/// PlusJacobian (4x3) and MinusJacobian (3x4) are analytic, at tau = 0 and y = x. Minus is
/// SO3's (angle in [0, pi]), so Plus(x, Minus(y, x)) is y or -y, the same rotation.
template <bool Right>
class SO3ManifoldT final : public ::ceres::Manifold {
 public:
  /// 4: the quaternion (qx, qy, qz, qw).
  int AmbientSize() const override { return 4; }
  /// 3: the rotation vector w (radians).
  int TangentSize() const override { return 3; }

  /// x_plus_delta = x exp(delta) (Right) or exp(delta) x; always succeeds.
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    const Eigen::Map<const SO3d> r(x);
    const Eigen::Map<const Eigen::Vector3d> d(delta);
    Eigen::Map<SO3d> out_map(x_plus_delta);
    out_map = Right ? r.plus(d) : r.lplus(d);
    return true;
  }

  /// d Plus(x, delta) / d delta at delta = 0: 4x3, row-major (Ceres's layout).
  bool PlusJacobian(const double* x, double* jacobian) const override {
    detail::write_row_major(detail::quaternion_plus_jacobian<Right>(x), jacobian);
    return true;
  }

  /// y_minus_x = log(x^-1 y) (Right) or log(y x^-1), angle in [0, pi]; always succeeds.
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    const Eigen::Map<const SO3d> ry(y), rx(x);
    Eigen::Map<Eigen::Vector3d> out_map(y_minus_x);
    out_map = Right ? ry.minus(rx) : ry.lminus(rx);
    return true;
  }

  /// d Minus(y, x) / d y at y = x: 3x4, row-major.
  bool MinusJacobian(const double* x, double* jacobian) const override {
    detail::write_row_major(detail::quaternion_minus_jacobian<Right>(x), jacobian);
    return true;
  }
};

/// SE3 as a ceres::Manifold: ambient (qx, qy, qz, qw, tx, ty, tz), the storage of rigid::SE3d;
/// tangent (v, w). Right = true: Plus(X, xi) = X exp(xi), Minus(Y, X) = log(X^-1 Y);
/// Right = false: Plus(X, xi) = exp(xi) X, Minus(Y, X) = log(Y X^-1). Analytic Jacobians:
/// right PlusJacobian = [[0, Q_r/2], [R, 0]], MinusJacobian = [[0, R^T], [2 Q_r^T, 0]];
/// left PlusJacobian = [[0, Q_l/2], [I, -hat(t)]], MinusJacobian = [[hat(t) M, I], [M, 0]]
/// with M = 2 Q_l^T (Q the 4x3 quaternion factors of detail::quaternion_plus_jacobian, x 2).
template <bool Right>
class SE3ManifoldT final : public ::ceres::Manifold {
 public:
  /// 7: (qx, qy, qz, qw, tx, ty, tz).
  int AmbientSize() const override { return 7; }
  /// 6: the twist (v, w), linear part first.
  int TangentSize() const override { return 6; }

  /// x_plus_delta = x exp(delta) (Right) or exp(delta) x; always succeeds.
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    const Eigen::Map<const SE3d> t(x);
    const Eigen::Map<const Vector6<double>> d(delta);
    Eigen::Map<SE3d> out_map(x_plus_delta);
    out_map = Right ? t.plus(d) : t.lplus(d);
    return true;
  }

  /// d Plus(x, delta) / d delta at delta = 0: 7x6, row-major (see the class comment).
  bool PlusJacobian(const double* x, double* jacobian) const override {
    Eigen::Matrix<double, 7, 6> j = Eigen::Matrix<double, 7, 6>::Zero();
    j.template block<4, 3>(0, 3) = detail::quaternion_plus_jacobian<Right>(x);
    if (Right) {
      j.template block<3, 3>(4, 0) = Eigen::Map<const SE3d>(x).rotation().matrix();
    } else {
      j.template block<3, 3>(4, 0).setIdentity();
      j.template block<3, 3>(4, 3) = -hat(Eigen::Map<const Eigen::Vector3d>(x + 4));
    }
    detail::write_row_major(j, jacobian);
    return true;
  }

  /// y_minus_x = log(x^-1 y) (Right) or log(y x^-1), as a twist (v, w); y's quaternion is
  /// normalised first. Always succeeds.
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    // y's quaternion normalised, so that Minus does not see its norm, as MinusJacobian says
    // (Ceres checks it by differences in the ambient space, off the unit sphere; the left
    // minus rotates x's translation by y's quaternion).
    const Eigen::Vector4d q = Eigen::Map<const Eigen::Vector4d>(y).normalized();
    const SE3d ty(SO3d::from_quaternion_unchecked(Quaterniond::from_xyzw(q(0), q(1), q(2), q(3))),
                  Eigen::Map<const Eigen::Vector3d>(y + 4));
    const Eigen::Map<const SE3d> tx(x);
    Eigen::Map<Vector6<double>> out_map(y_minus_x);
    out_map = Right ? ty.minus(tx) : ty.lminus(tx);
    return true;
  }

  /// d Minus(y, x) / d y at y = x: 6x7, row-major (see the class comment).
  bool MinusJacobian(const double* x, double* jacobian) const override {
    Eigen::Matrix<double, 6, 7> j = Eigen::Matrix<double, 6, 7>::Zero();
    const Eigen::Matrix<double, 3, 4> m = detail::quaternion_minus_jacobian<Right>(x);
    j.template block<3, 4>(3, 0) = m;
    if (Right) {
      j.template block<3, 3>(0, 4) = Eigen::Map<const SE3d>(x).rotation().matrix().transpose();
    } else {
      j.template block<3, 4>(0, 0) = hat(Eigen::Map<const Eigen::Vector3d>(x + 4)) * m;
      j.template block<3, 3>(0, 4).setIdentity();
    }
    detail::write_row_major(j, jacobian);
    return true;
  }
};

/// Right-perturbation SO3 manifold (X exp(tau)): `new rigid::ceres::SO3Manifold`.
using SO3Manifold = SO3ManifoldT<true>;
/// Left-perturbation SO3 manifold (exp(tau) X).
using SO3LeftManifold = SO3ManifoldT<false>;
/// Right-perturbation SE3 manifold (X exp(tau)): `new rigid::ceres::SE3Manifold`.
using SE3Manifold = SE3ManifoldT<true>;
/// Left-perturbation SE3 manifold (exp(tau) X).
using SE3LeftManifold = SE3ManifoldT<false>;

// ---------------------------------------------------------------------------------------------
// Residuals as functors templated on the scalar (for ceres::AutoDiffCostFunction)
// ---------------------------------------------------------------------------------------------

/// Relative-pose residual r = L log(T_ab_measured^-1 T_a^-1 T_b) (6, tangent order (v, w)),
/// L the square root of the information (L^T L = information). Parameter blocks: T_a, T_b
/// (7 each, SE3 layout). For `ceres::AutoDiffCostFunction<RelativePoseResidual, 6, 7, 7>`.
struct RelativePoseResidual {
  /// The measured relative pose T_ab = T_a^-1 T_b.
  SE3d T_ab_measured;
  /// L, the square root of the 6x6 information matrix in tangent order (v, w).
  Matrix6<double> sqrt_information = Matrix6<double>::Identity();

  /// residual (6) from the parameter blocks a = T_a and b = T_b (7 scalars each); T is double
  /// or a ceres::Jet. Always succeeds.
  template <class T>
  bool operator()(const T* a, const T* b, T* residual) const {
    const Eigen::Map<const SE3<T>> T_a(a), T_b(b);
    const SE3<T> e = T_ab_measured.inverse().template cast<T>() * (T_a.inverse() * T_b);
    Eigen::Map<Vector6<T>> out_map(residual);
    out_map = sqrt_information.template cast<T>() * e.log();
    return true;
  }
};

/// Rotation prior r = L log(R_prior^-1 R) (3), one SO3 parameter block (4).
/// For `ceres::AutoDiffCostFunction<RotationPriorResidual, 3, 4>`.
struct RotationPriorResidual {
  /// The prior rotation.
  SO3d R_prior;
  /// L, the square root of the 3x3 information matrix (radians^-1).
  Matrix3<double> sqrt_information = Matrix3<double>::Identity();

  /// residual (3) from the parameter block r = R (4 scalars, qx qy qz qw). Always succeeds.
  template <class T>
  bool operator()(const T* r, T* residual) const {
    const Eigen::Map<const SO3<T>> R(r);
    const SO3<T> e = R_prior.inverse().template cast<T>() * R;
    Eigen::Map<Vector3<T>> out_map(residual);
    out_map = sqrt_information.template cast<T>() * e.log();
    return true;
  }
};

/// Point-to-point residual r = L (T p - q) (3): the point p (frame b) carried by T = T_ab onto
/// its match q (frame a). One SE3 parameter block (7).
/// For `ceres::AutoDiffCostFunction<PointToPointResidual, 3, 7>`.
struct PointToPointResidual {
  /// The point in frame b.
  Eigen::Vector3d p;
  /// Its match in frame a.
  Eigen::Vector3d q;
  /// L, the square root of the 3x3 information matrix (1/m).
  Matrix3<double> sqrt_information = Matrix3<double>::Identity();

  /// residual (3) from the parameter block t = T_ab (7 scalars). Always succeeds.
  template <class T>
  bool operator()(const T* t, T* residual) const {
    const Eigen::Map<const SE3<T>> T_ab(t);
    const Vector3<T> d = T_ab * p.template cast<T>() - q.template cast<T>();
    Eigen::Map<Vector3<T>> out_map(residual);
    out_map = sqrt_information.template cast<T>() * d;
    return true;
  }
};

// ---------------------------------------------------------------------------------------------
// The same residuals with rigid's analytic Jacobians
// ---------------------------------------------------------------------------------------------
// Ceres asks a cost function for Jacobians with respect to the ambient parameters (7 or 4
// columns) and multiplies them by the manifold's PlusJacobian. The tangent Jacobian J (right
// perturbation) is lifted as J MinusJacobian(x): MinusJacobian(x) PlusJacobian(x) = I, and
// MinusJacobian's rows are derivatives of the chart log(x^-1 y), so J MinusJacobian(x) is the
// true derivative along every direction that keeps the quaternion unit. The cost functions
// therefore work with SE3Manifold, SE3LeftManifold and Ceres's own quaternion manifolds alike.

namespace detail {
/// J (tangent, right perturbation of an SE3 block at x) lifted to the 7 ambient columns.
template <int Rows>
void lift_se3(const Eigen::Matrix<double, Rows, 6>& j, const double* x, double* out) noexcept {
  Eigen::Matrix<double, 6, 7> m = Eigen::Matrix<double, 6, 7>::Zero();
  m.template block<3, 3>(0, 4) = Eigen::Map<const SE3d>(x).rotation().matrix().transpose();
  m.template block<3, 4>(3, 0) = quaternion_minus_jacobian<true>(x);
  write_row_major(j * m, out);
}
}  // namespace detail

/// RelativePoseResidual with analytic Jacobians: F = T_a^-1 T_b, E = Z^-1 F (Z the
/// measurement), r = L log(E); dr/dT_a = L J_r^-1(log E) (-Ad_{F^-1}), dr/dT_b = L J_r^-1(log E)
/// (right perturbations, through rigid's between and log Jacobians), lifted to 7 columns.
class RelativePoseCost final : public ::ceres::SizedCostFunction<6, 7, 7> {
 public:
  /// The residual of RelativePoseResidual for the measurement T_ab_measured and L.
  RelativePoseCost(const SE3d& T_ab_measured, const Matrix6<double>& sqrt_information)
      : Z_inv_(T_ab_measured.inverse()), L_(sqrt_information) {}

  /// ceres::CostFunction::Evaluate: the residuals, and the row-major Jacobians w.r.t. the
  /// ambient parameters where jacobians and its entries are not null. Always succeeds.
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const SE3d> T_a(parameters[0]), T_b(parameters[1]);
    Matrix6<double> J_fa, J_fb, J_log;
    const bool want = jacobians != nullptr && (jacobians[0] != nullptr || jacobians[1] != nullptr);
    const SE3d f = want ? T_a.between(T_b, J_fa, J_fb) : T_a.between(T_b);
    // E = Z^-1 F: a right perturbation of F moves E by the same tangent (J_other = I).
    const SE3d e = Z_inv_ * f;
    Eigen::Map<Vector6<double>> r(residuals);
    if (!want) {
      r = L_ * e.log();
      return true;
    }
    r = L_ * e.log(J_log);
    const Matrix6<double> lj = L_ * J_log;
    if (jacobians[0] != nullptr) detail::lift_se3<6>(lj * J_fa, parameters[0], jacobians[0]);
    if (jacobians[1] != nullptr) detail::lift_se3<6>(lj * J_fb, parameters[1], jacobians[1]);
    return true;
  }

 private:
  SE3d Z_inv_;
  Matrix6<double> L_;
};

/// RotationPriorResidual with analytic Jacobians: dr/dR = L J_r^-1(log(R_prior^-1 R)),
/// lifted to the 4 ambient columns.
class RotationPriorCost final : public ::ceres::SizedCostFunction<3, 4> {
 public:
  /// The residual of RotationPriorResidual for R_prior and L.
  RotationPriorCost(const SO3d& R_prior, const Matrix3<double>& sqrt_information)
      : P_inv_(R_prior.inverse()), L_(sqrt_information) {}

  /// ceres::CostFunction::Evaluate: the residuals, and the row-major Jacobians w.r.t. the
  /// ambient parameters where jacobians and its entries are not null. Always succeeds.
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const SO3d> R(parameters[0]);
    const SO3d e = P_inv_ * R;
    Eigen::Map<Eigen::Vector3d> r(residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) {
      r = L_ * e.log();
      return true;
    }
    Matrix3<double> J_log;
    r = L_ * e.log(J_log);
    detail::write_row_major(
        Eigen::Matrix<double, 3, 4>(L_ * J_log * detail::quaternion_minus_jacobian<true>(R.data())),
        jacobians[0]);
    return true;
  }

 private:
  SO3d P_inv_;
  Matrix3<double> L_;
};

/// PointToPointResidual with analytic Jacobians: dr/dT = L [R, -R hat(p)] (rigid's act),
/// lifted to the 7 ambient columns.
class PointToPointCost final : public ::ceres::SizedCostFunction<3, 7> {
 public:
  /// The residual of PointToPointResidual for the point p (frame b), its match q (frame a) and
  /// L.
  PointToPointCost(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                   const Matrix3<double>& sqrt_information)
      : p_(p), q_(q), L_(sqrt_information) {}

  /// ceres::CostFunction::Evaluate: the residuals, and the row-major Jacobians w.r.t. the
  /// ambient parameters where jacobians and its entries are not null. Always succeeds.
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const SE3d> T_ab(parameters[0]);
    Eigen::Map<Eigen::Vector3d> r(residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) {
      r = L_ * (T_ab * p_ - q_);
      return true;
    }
    Eigen::Matrix<double, 3, 6> J_act;
    r = L_ * (T_ab.act(p_, J_act) - q_);
    detail::lift_se3<3>(L_ * J_act, parameters[0], jacobians[0]);
    return true;
  }

 private:
  Eigen::Vector3d p_, q_;
  Matrix3<double> L_;
};

/// @}

}  // namespace rigid::ceres
