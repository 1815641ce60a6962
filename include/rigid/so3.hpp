/// @file
/// rigid::SO3 — rotations of 3-space, stored as a unit quaternion.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "rigid/common.hpp"
#include "rigid/detail/errors.hpp"
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/formulas/rotation_matrix.hpp"
#include "rigid/detail/io.hpp"
#include "rigid/detail/map.hpp"
#include "rigid/detail/math.hpp"
#include "rigid/quaternion.hpp"

namespace rigid {

/// @addtogroup lie_groups
/// @{

template <class T>
class SO3;

/// SO3 over double and over float.
///@{
using SO3d = SO3<double>;
using SO3f = SO3<float>;
///@}

/// An axis and an angle: the rotation by `angle` radians about the unit vector `axis`
/// (right-hand rule).
template <class T>
struct AxisAngle {
  /// The unit rotation axis.
  Vector3<T> axis;
  /// The angle in radians, about `axis` by the right-hand rule.
  T angle;

  /// Prints "AxisAngle(x: .., y: .., z: .., angle: ..)" (the axis, then the angle in radians)
  /// with the stream's precision; rigid::from_string reads it back (rigid/io.hpp).
  friend std::ostream& operator<<(std::ostream& os, const AxisAngle& a) {
    return detail::write_text(os, a);
  }
};

/// hat(a) = [[0, -a3, a2], [a3, 0, -a1], [-a2, a1, 0]], so that hat(a) b = a x b.
template <
    class Derived,
    std::enable_if_t<Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 1, int> = 0>
Matrix3<typename Derived::Scalar> hat(const Eigen::MatrixBase<Derived>& a) noexcept {
  using T = typename Derived::Scalar;
  Matrix3<T> m;
  m << T(0), -a(2), a(1), a(2), T(0), -a(0), -a(1), a(0), T(0);
  return m;
}

/// vee(M): the vector a with hat(a) = (M - M^T)/2, the skew-symmetric part of M; the
/// inverse of hat on skew-symmetric matrices.
template <
    class Derived,
    std::enable_if_t<Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 3, int> = 0>
Vector3<typename Derived::Scalar> vee(const Eigen::MatrixBase<Derived>& m) noexcept {
  using T = typename Derived::Scalar;
  return Vector3<T>(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) / T(2);
}

/// Lie bracket of so(3): [a, b] = vee(hat(a) hat(b) - hat(b) hat(a)) = a x b.
template <
    class DerivedA, class DerivedB,
    std::enable_if_t<DerivedA::RowsAtCompileTime == 3 && DerivedA::ColsAtCompileTime == 1, int> = 0>
Vector3<typename DerivedA::Scalar> lie_bracket(const Eigen::MatrixBase<DerivedA>& a,
                                               const Eigen::MatrixBase<DerivedB>& b) noexcept {
  return a.cross(b);
}

namespace detail {
template <class T>
struct traits<SO3<T>> {
  using Scalar = T;
  using Coeffs = Vector4<T>;
};
}  // namespace detail

/// Storage-agnostic rotation operations shared by SO3<T>, Eigen::Map<SO3<T>> and
/// Eigen::Map<const SO3<T>>. Derived provides `coeffs()`: the unit quaternion (x, y, z, w).
/// The quaternion is kept unit by construction; products correct the norm to first
/// order (see operator*), so long chains stay unit without `normalize()`.
template <class Derived>
class SO3Base {
 public:
  /// The scalar type (float, double, an autodiff scalar).
  using Scalar = typename detail::traits<Derived>::Scalar;
  /// Short for Scalar.
  using T = Scalar;
  /// A 3-vector over T (points, rotation vectors).
  using Vector3 = rigid::Vector3<T>;
  /// A 3x3 matrix over T (rotation matrices, Jacobians).
  using Matrix3 = rigid::Matrix3<T>;
  /// The tangent (Lie algebra) vector: the rotation vector w = angle * axis, in radians.
  using Tangent = Vector3;
  /// The owning type SO3<T> that every operation returns (also for a Map).
  using Plain = SO3<T>;
  /// Degrees of freedom: the tangent dimension.
  static constexpr int DoF = 3;
  /// Number of stored scalars: the unit quaternion (x, y, z, w).
  static constexpr int num_parameters = 4;

  /// The unit quaternion (x, y, z, w) as stored.
  decltype(auto) coeffs() const noexcept { return derived().coeffs(); }

  /// Prints "SO3(w: .., x: .., y: .., z: ..)", the stored unit quaternion (w may be negative),
  /// with the stream's precision; at std::numeric_limits<T>::max_digits10 digits
  /// rigid::from_string reads back the same bits (rigid/io.hpp).
  friend std::ostream& operator<<(std::ostream& os, const SO3Base& r) {
    return detail::write_text(os, r.derived());
  }
  /// Pointer to the 4 stored scalars in memory order (x, y, z, w).
  const T* data() const noexcept { return coeffs().data(); }

  /// The unit quaternion q (w may be negative; q and -q are the same rotation).
  Quaternion<T> quaternion() const noexcept {
    const auto& c = coeffs();
    return Quaternion<T>::from_xyzw(c[0], c[1], c[2], c[3]);
  }

  /// The rotation matrix R(q), with R p = q p q* (active), R_ab maps frame-b coordinates
  /// into frame a. J (9x3) = d vec(R exp(d))/d d at d = 0, vec column-major: column i is
  /// vec(R hat(e_i)), whose j-th 3-block is R (e_i x e_j).
  Matrix3 matrix(OptionalJacobian<T, 9, 3> J = {}) const noexcept {
    const auto& c = coeffs();
    Matrix3 r;
    detail::quat_to_matrix_entries(c[0], c[1], c[2], c[3], r.data());
    if (J) {
      auto j = *J;
      j.template block<3, 1>(0, 0).setZero();
      j.template block<3, 1>(3, 0) = r.col(2);
      j.template block<3, 1>(6, 0) = -r.col(1);
      j.template block<3, 1>(0, 1) = -r.col(2);
      j.template block<3, 1>(3, 1).setZero();
      j.template block<3, 1>(6, 1) = r.col(0);
      j.template block<3, 1>(0, 2) = r.col(1);
      j.template block<3, 1>(3, 2) = -r.col(0);
      j.template block<3, 1>(6, 2).setZero();
    }
    return r;
  }

  /// Logarithm: the rotation vector w = angle * axis with |w| in [0, pi], so exp(log R) = R.
  /// The angle comes from atan(|v|/|w|) of the canonical (w >= 0) quaternion, accurate to a
  /// few ulp everywhere. At exactly pi (w = 0) the axis sign is chosen so that its first
  /// non-zero component is positive. J = J_r^-1(w) = I + hat(w)/2 + ((1 - (t/2) cot(t/2))/t^2)
  /// hat(w)^2 (t = |w|), finite at t = pi, where the derivative is one-sided: log jumps from
  /// w to -w across the half turn.
  Tangent log(OptionalJacobian<T, 3, 3> J = {}) const noexcept {
    using std::abs;
    const auto& c = coeffs();
    const T n2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    const T sg = canonical_sign();
    // sg w = |w|, also in its derivative at w = 0 (the half turn), where abs has none.
    const T h = detail::unit_log_coefficient<T>(n2, sg * c[3]);
    const T k = T(2) * sg * h;
    const Tangent w(k * c[0], k * c[1], k * c[2]);
    if (J) {
      // J_r^-1 = (t/2) cot(t/2) I + (1 - (t/2) cot(t/2)) u u^T + hat(w)/2, u = v/|v| the axis.
      // h = (t/2)/sin(t/2) = (t/2)/|v| for the unit quaternion (cos(t/2), sin(t/2) u), so
      // (t/2) cot(t/2) = h |w_q| and J = P + h Q with P = u u^T = v v^T/n2 and
      // Q = |w_q| (I - P) + s hat(v) (s the canonical sign): no trigonometric call and no
      // division by sin t. P and Q do not wait for the atan inside h, so only the last nine
      // multiply-adds do (built from h throughout, all of J would wait for it). J's absolute
      // error is a few eps at every t.
      const T r = n2 > std::numeric_limits<T>::min() ? T(1) / n2 : T(0);
      const T x = c[0], y = c[1], z = c[2], aw = abs(c[3]);
      const T rx = r * x, ry = r * y, rz = r * z;
      const T pxx = rx * x, pyy = ry * y, pzz = rz * z, pxy = rx * y, pxz = rx * z, pyz = ry * z;
      const T sx = sg * x, sy = sg * y, sz = sg * z;
      Matrix3 j;
      j << pxx + h * (aw - aw * pxx), pxy - h * (aw * pxy + sz), pxz - h * (aw * pxz - sy),
          pxy - h * (aw * pxy - sz), pyy + h * (aw - aw * pyy), pyz - h * (aw * pyz + sx),
          pxz - h * (aw * pxz + sy), pyz - h * (aw * pyz - sx), pzz + h * (aw - aw * pzz);
      *J = j;
    }
    return w;
  }

  /// Rotation angle in [0, pi]: 2 atan2(|v|, |w|).
  T angle() const noexcept {
    using std::abs;
    using std::atan2;
    const auto& c = coeffs();
    return T(2) * atan2(detail::stable_norm3(c[0], c[1], c[2]), abs(c[3]));
  }

  /// Axis and angle with the angle in [0, pi] and a unit axis: the axis of `log()`. At
  /// angle 0 the axis is (1, 0, 0); at pi its first non-zero component is positive.
  AxisAngle<T> axis_angle() const noexcept {
    using std::abs;
    using std::atan2;
    const auto& c = coeffs();
    const T n = detail::stable_norm3(c[0], c[1], c[2]);
    if (!(n > T(0))) return {Vector3::UnitX(), T(0)};
    // Divide each component (1/n would overflow for a subnormal n).
    const T sg = canonical_sign();
    return {Vector3(sg * (c[0] / n), sg * (c[1] / n), sg * (c[2] / n)), T(2) * atan2(n, abs(c[3]))};
  }

  /// The inverse rotation R^-1 = R^T, the conjugate quaternion. J = -Ad_R = -R.
  Plain inverse(OptionalJacobian<T, 3, 3> J = {}) const noexcept {
    const auto& c = coeffs();
    if (J) *J = -matrix();
    return Plain::from_quaternion_unchecked(Quaternion<T>::from_xyzw(-c[0], -c[1], -c[2], c[3]));
  }

  /// Composition R_ac = R_ab * R_bc (apply R_bc first): the Hamilton product, followed by
  /// one Newton step towards unit norm (a multiply by (3 - |q|^2)/2, no square root). Errors
  /// therefore do not accumulate: after any number of products |q| stays within a few ulp
  /// of 1 (tested over 10^6 products), where a plain product drifts linearly.
  template <class Other>
  Plain operator*(const SO3Base<Other>& o) const noexcept {
    const auto& a = coeffs();
    const auto& b = o.coeffs();
    T x, y, z, w;  // the product of every batch tier, on the stored coefficients
    detail::quat_product(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], x, y, z, w);
    return Plain::from_quaternion_unchecked(Quaternion<T>::from_xyzw(x, y, z, w));
  }

  /// Rotates a vector (or point): R p, via the quaternion (15 multiplications).
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 3 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector3 operator*(const Eigen::MatrixBase<OtherDerived>& p) const noexcept {
    const auto& c = coeffs();
    // Written out on scalars (detail::quat_rotate): scalar code vectorises best here.
    Vector3 out;
    detail::quat_rotate(T(c[0]), T(c[1]), T(c[2]), T(c[3]), T(p(0)), T(p(1)), T(p(2)), out(0),
                        out(1), out(2));
    return out;
  }

  /// Adjoint matrix Ad_R = R: R exp(w) R^-1 = exp(Ad_R w).
  Matrix3 adjoint() const noexcept { return matrix(); }

  // ------------------------------------------------------------------------------------------
  // Operations with optional Jacobians. Convention (Sola, Deray & Atchuthan 2018): right
  // Jacobians J = d(f(X (+) d) (-) f(X))/d d at d = 0, X (+) d = X exp(d), Y (-) X =
  // log(X^-1 Y); for vector arguments and results the plain derivative. Pass a Matrix3&, a
  // pointer, a block of a larger matrix, or nothing (see OptionalJacobian).
  // ------------------------------------------------------------------------------------------

  /// Composition R Y, the same result as operator*. J_this = Ad_Y^-1 = R_Y^T, J_other = I.
  template <class Other>
  Plain compose(const SO3Base<Other>& o, OptionalJacobian<T, 3, 3> J_this = {},
                OptionalJacobian<T, 3, 3> J_other = {}) const noexcept {
    if (J_this) *J_this = o.matrix().transpose();
    if (J_other) *J_other = Matrix3::Identity();
    return *this * o;
  }

  /// Rotates a point: R p, the same result as operator*. J_this = -R hat(p) (computed as
  /// the columns r_i x (R p)), J_point = R.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 3 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector3 act(const Eigen::MatrixBase<OtherDerived>& p, OptionalJacobian<T, 3, 3> J_this = {},
              OptionalJacobian<T, 3, 3> J_point = {}) const noexcept {
    const Vector3 out = *this * p;
    if (J_this || J_point) {
      const Matrix3 r = matrix();
      // -R hat(p) e_i = -(R p) x (R e_i).
      if (J_this) {
        auto j = *J_this;
        j.col(0) = r.col(0).cross(out);
        j.col(1) = r.col(1).cross(out);
        j.col(2) = r.col(2).cross(out);
      }
      if (J_point) *J_point = r;
    }
    return out;
  }

  /// Right plus R (+) tau = R exp(tau). J_this = Ad_exp(tau)^-1 = exp(tau)^T, J_tau = J_r(tau).
  template <class OtherDerived>
  Plain plus(const Eigen::MatrixBase<OtherDerived>& tau, OptionalJacobian<T, 3, 3> J_this = {},
             OptionalJacobian<T, 3, 3> J_tau = {}) const noexcept {
    const Plain e = Plain::exp(tau, J_tau);
    if (J_this) *J_this = e.matrix().transpose();
    return *this * e;
  }

  /// Right minus this (-) X = log(X^-1 this) = tau. J_this = J_r^-1(tau),
  /// J_other = -J_l^-1(tau) = -J_r^-1(tau)^T.
  template <class Other>
  Tangent minus(const SO3Base<Other>& x, OptionalJacobian<T, 3, 3> J_this = {},
                OptionalJacobian<T, 3, 3> J_other = {}) const noexcept {
    const Plain d = x.inverse() * *this;
    if (!J_this && !J_other) return d.log();
    Matrix3 jinv;
    const Tangent tau = d.log(jinv);
    if (J_this) *J_this = jinv;
    if (J_other) *J_other = -jinv.transpose();
    return tau;
  }

  /// this^-1 Y = Z. J_this = -Ad_Z^-1 = -R_Z^T, J_other = I.
  template <class Other>
  Plain between(const SO3Base<Other>& y, OptionalJacobian<T, 3, 3> J_this = {},
                OptionalJacobian<T, 3, 3> J_other = {}) const noexcept {
    const Plain z = inverse() * y;
    if (J_this) *J_this = -z.matrix().transpose();
    if (J_other) *J_other = Matrix3::Identity();
    return z;
  }

  /// The adjoint action Ad_R tau = R tau (for SO3 the rotation of tau, so the same call as
  /// act). J_this = -R hat(tau), J_tau = R.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 3 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Tangent apply_adjoint(const Eigen::MatrixBase<OtherDerived>& tau,
                        OptionalJacobian<T, 3, 3> J_this = {},
                        OptionalJacobian<T, 3, 3> J_tau = {}) const noexcept {
    return act(tau, J_this, J_tau);
  }

  /// Left plus exp(tau) R = R exp(R^T tau). Jacobians in the right convention (w.r.t. a right
  /// perturbation R exp(d) of this, and tau + d): J_this = I (exp(tau) R exp(d) is the result
  /// perturbed by d), J_tau = Ad_Z^-1 J_l(tau) = R^T J_r(tau) with Z = exp(tau) R.
  template <class OtherDerived>
  Plain lplus(const Eigen::MatrixBase<OtherDerived>& tau, OptionalJacobian<T, 3, 3> J_this = {},
              OptionalJacobian<T, 3, 3> J_tau = {}) const noexcept {
    if (J_this) *J_this = Matrix3::Identity();
    if (!J_tau) return Plain::exp(tau) * *this;
    Matrix3 jr;
    const Plain e = Plain::exp(tau, jr);
    *J_tau = matrix().transpose() * jr;
    return e * *this;
  }

  /// Left minus log(this X^-1) = tau, so this = exp(tau) X. Jacobians in the right convention
  /// (w.r.t. right perturbations of this and of X): J_this = J_r^-1(tau) R_X,
  /// J_other = -J_r^-1(tau) R_X. Recipe via the adjoint: log(this X^-1) = Ad_X (this (-) X).
  template <class Other>
  Tangent lminus(const SO3Base<Other>& x, OptionalJacobian<T, 3, 3> J_this = {},
                 OptionalJacobian<T, 3, 3> J_other = {}) const noexcept {
    const Plain d = *this * x.inverse();
    if (!J_this && !J_other) return d.log();
    Matrix3 jinv;
    const Tangent tau = d.log(jinv);
    const Matrix3 m = jinv * x.matrix();
    if (J_this) *J_this = m;
    if (J_other) *J_other = -m;
    return tau;
  }

  /// The same rotation with scalar U.
  template <class U>
  SO3<U> cast() const noexcept {
    return SO3<U>::from_quaternion_unchecked(quaternion().template cast<U>());
  }

  /// True when the rotations differ by an angle of at most angle_tol (radians): the angle of
  /// this^-1 o, |log(this^-1 o)| = distance(this, o), in [0, pi]. A tolerance in the units of
  /// the application, unlike is_approx's quaternion chord (about half that angle).
  template <class Other>
  bool is_approx_angle(const SO3Base<Other>& o, T angle_tol) const noexcept {
    return (inverse() * o).angle() <= angle_tol;
  }

  /// The modified Rodrigues parameters p = tan(theta/4) u = v / (1 + w) of the canonical
  /// quaternion (w >= 0; at w = 0 its first non-zero component positive, detail::canonical_sign),
  /// so |p| <= 1: of the two MRP sets of a rotation (p and its shadow -p/|p|^2) the one of
  /// SciPy's as_mrp. |p| = 1 exactly at a half turn. No cancellation: 1 + |w| >= 1.
  Vector3 mrp() const noexcept {
    const auto& c = coeffs();
    const T sg = canonical_sign();
    const T k = sg / (T(1) + sg * c[3]);
    return Vector3(k * c[0], k * c[1], k * c[2]);
  }

  /// The power R^t = exp(t log R) (t real: fractional and negative powers along the one-
  /// parameter subgroup of log's axis; R^-1 is the inverse, R^0.5 the half rotation). At
  /// integer t it is the repeated product R...R (or of R^-1) to rounding, as SciPy's r**t. At
  /// exactly a half turn the axis is log's choice.
  Plain pow(T t) const noexcept { return Plain::exp(t * log()); }

  /// True when the two rotations' quaternions agree up to sign within tol (max norm of
  /// q1 - q2 or q1 + q2), i.e. the rotations differ by an angle of about 2 tol or less.
  template <class Other>
  bool is_approx(const SO3Base<Other>& o, T tol = default_approx_tolerance<T>()) const noexcept {
    const auto& a = coeffs();
    const auto& b = o.coeffs();
    const T dm = (a - b).squaredNorm();
    const T dp = (a + b).squaredNorm();
    return (dm < dp ? dm : dp) <= tol * tol;
  }

 protected:
  /// This object as its storage type Derived (the CRTP downcast).
  const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }

  /// +1 or -1: the sign that makes the stored quaternion canonical (detail::canonical_sign).
  T canonical_sign() const noexcept {
    const auto& c = coeffs();
    return detail::canonical_sign(c[0], c[1], c[2], c[3]);
  }
};

/// Operations that write to the storage (SO3<T> and Eigen::Map<SO3<T>>, not the const Map).
template <class Derived>
class SO3MutableBase : public SO3Base<Derived> {
 public:
  using typename SO3Base<Derived>::T;

  using SO3Base<Derived>::data;
  /// Mutable pointer to the 4 stored scalars (x, y, z, w); writes must keep unit norm.
  T* data() noexcept { return mut().coeffs().data(); }

  /// In-place composition *this = *this * o.
  template <class Other>
  Derived& operator*=(const SO3Base<Other>& o) noexcept {
    const SO3<T> r = *this * o;
    mut().coeffs() = r.coeffs();
    return mut();
  }

  /// Rescales the quaternion to unit norm (undoes the drift of long product chains).
  void normalize() noexcept {
    using std::sqrt;
    auto&& c = mut().coeffs();
    c /= sqrt(c.squaredNorm());
  }

 private:
  Derived& mut() noexcept { return static_cast<Derived&>(*this); }
};

/// A rotation of 3-space (an element of SO(3)), stored as a unit quaternion (x, y, z, w).
/// `R_a_b` maps coordinates in frame b to frame a and is at once the orientation of b in a.
template <class T>
class SO3 : public SO3MutableBase<SO3<T>> {
  using Base = SO3Base<SO3<T>>;

 public:
  /// The scalar type.
  using Scalar = T;
  /// A 3-vector over T.
  using Vector3 = rigid::Vector3<T>;
  /// A 3x3 matrix over T.
  using Matrix3 = rigid::Matrix3<T>;
  /// The tangent vector: the rotation vector w = angle * axis (radians).
  using Tangent = Vector3;

  /// The identity rotation.
  SO3() noexcept : q_(T(0), T(0), T(0), T(1)) {}
  /// Copies any SO3 (including a Map).
  template <class Other>
  SO3(const SO3Base<Other>& o) noexcept : q_(o.coeffs()) {}  // NOLINT: implicit by design

  /// The identity rotation.
  static SO3 identity() noexcept { return SO3(); }

  /// exp(w) = I + (sin t/t) hat(w) + ((1 - cos t)/t^2) hat(w)^2 with t = |w| (Rodrigues),
  /// built as the quaternion (cos(t/2), sin(t/2) w/t). Accurate to a few ulp for every w.
  /// J = J_r(w) = I - ((1 - cos t)/t^2) hat(w) + ((t - sin t)/t^3) hat(w)^2.
  template <class OtherDerived>
  static SO3 exp(const Eigen::MatrixBase<OtherDerived>& w,
                 OptionalJacobian<T, 3, 3> J = {}) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "exp takes a 3-vector");
    const T h2 = (w(0) * w(0) + w(1) * w(1) + w(2) * w(2)) / T(4);
    T cw;
    T s;
    detail::unit_exp_coefficients<T>(h2, cw, s, w(0) / T(2), w(1) / T(2), w(2) / T(2));
    const T k = s / T(2);
    if (J) {
      // J_r = (sin t/t) I + (1 - sin t/t) u u^T - ((1 - cos t)/t^2) hat(w), u = w/t, from the
      // half-angle pair exp already has: sin t/t = s cw, (1 - cos t)/t^2 = s^2/2. 1 - sin t/t
      // cancels for small t, but J inherits only its absolute error (a few eps), as in log.
      // For t^2 below overflow (|w| < 1e154 in double).
      const T t2 = T(4) * h2;
      const T r = t2 > std::numeric_limits<T>::min() ? T(1) / t2 : T(0);
      const T d = s * cw;
      *J = detail::so3_jacobian(T(w(0)), T(w(1)), T(w(2)), r, d, T(T(1) - d), T(-(s * s) / T(2)));
    }
    return SO3(Vector4<T>(k * w(0), k * w(1), k * w(2), cw));
  }

  /// From any non-zero quaternion with finite components, normalised (without overflow or
  /// underflow). Throws std::invalid_argument for a zero or non-finite quaternion.
  static SO3 from_quaternion(const Quaternion<T>& q) {
    if (auto r = try_from_quaternion(q)) return *r;
    RIGID_THROW(std::invalid_argument,
                detail::invalid_quaternion_message("rigid::SO3::from_quaternion", q));
  }
  /// As from_quaternion without exceptions: the rotation, or an empty optional for a zero or
  /// non-finite quaternion (where from_quaternion throws).
  static std::optional<SO3> try_from_quaternion(const Quaternion<T>& q) noexcept {
    using std::abs;
    using std::isfinite;
    const T n = q.norm();
    // Below min/eps the norm itself rounds at the subnormal spacing (found by fuzzing:
    // (-4.9e-324, 6e-321, 0, 0) came out 3e-7 off unit).
    if (isfinite(n) && n >= std::numeric_limits<T>::min() / epsilon<T>())
      return SO3(Vector4<T>(q.xyzw() / n));
    if (!(n > T(0)) || !q.xyzw().allFinite()) return std::nullopt;  // zero, or NaN / inf
    // A tiny norm, or finite components whose norm overflows (up to 2 max): divided by its
    // largest component (one rounding each), q has a norm in [1, 2].
    T big = abs(q.w());
    for (const T& c : {q.x(), q.y(), q.z()}) big = abs(c) > big ? abs(c) : big;
    const Vector4<T> h = q.xyzw() / big;
    return SO3(Vector4<T>(h / h.norm()));
  }
  /// From Eigen's quaternion; as from_quaternion(rigid::Quaternion).
  static SO3 from_quaternion(const Eigen::Quaternion<T>& q) {
    return from_quaternion(Quaternion<T>::from_eigen(q));
  }
  /// From a quaternion that is already unit (precondition, not checked): no normalisation.
  static SO3 from_quaternion_unchecked(const Quaternion<T>& q) noexcept { return SO3(q.xyzw()); }

  /// From a rotation matrix. Throws std::invalid_argument, naming the failed test (a
  /// non-finite entry, not orthonormal, or a reflection with det R = -1), unless R is within
  /// tol of a rotation: e^2 = (|r0|^2 - 1)^2 + (|r1|^2 - 1)^2 + 2 (r0.r1)^2 + |r2 - r0 x r1|^2
  /// <= tol^2 for the columns r0, r1, r2 (to first order the Frobenius norm of R^T R - I;
  /// default tol sqrt(epsilon): 1.5e-8 for double, 3.5e-4 for float). Converted by the
  /// largest-pivot (Shepperd) method, then brought to unit norm, so a slightly
  /// non-orthonormal input gives the nearby unit quaternion.
  template <class OtherDerived>
  static SO3 from_matrix(const Eigen::MatrixBase<OtherDerived>& r, T tol = default_tolerance<T>()) {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 3,
                  "from_matrix takes a 3x3 matrix");
    // A reference for a plain matrix (a copy here would stall the vector loads that
    // follow), a temporary for an expression.
    const auto& m = r.eval();
    detail::check_rotation_matrix(m, tol, "rigid::SO3::from_matrix");
    return SO3(shepperd(m));
  }
  /// As from_matrix without exceptions: the rotation, or an empty optional when R fails the
  /// test of from_matrix (non-finite, not orthonormal within tol, or a reflection).
  template <class OtherDerived>
  static std::optional<SO3> try_from_matrix(const Eigen::MatrixBase<OtherDerived>& r,
                                            T tol = default_tolerance<T>()) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 3,
                  "try_from_matrix takes a 3x3 matrix");
    const auto& m = r.eval();
    if (!detail::is_rotation_matrix(m, tol)) return std::nullopt;
    return SO3(shepperd(m));
  }

  /// From a matrix assumed to be a rotation (not checked): the largest-pivot (Shepperd)
  /// method, accurate to a few ulp near 0 and near pi alike, normalised.
  template <class OtherDerived>
  static SO3 from_matrix_unchecked(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    return SO3(shepperd(m));
  }

  /// The rotation nearest to M in the Frobenius norm: U diag(1, 1, det(U V^T)) V^T from the
  /// SVD M = U S V^T. Throws std::invalid_argument for a non-finite M or one of rank < 3
  /// (smallest singular value <= 3 eps times the largest), where the nearest rotation is
  /// not unique or not meaningful.
  template <class OtherDerived>
  static SO3 project(const Eigen::MatrixBase<OtherDerived>& mat) {
    const Matrix3 m = mat;
    if (!m.allFinite())
      RIGID_THROW(std::invalid_argument,
                  "rigid::SO3::project: the matrix has a non-finite entry (NaN or inf); expected a "
                  "finite 3x3 matrix");
    Eigen::JacobiSVD<Matrix3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    if (svd.info() != Eigen::Success)
      RIGID_THROW(
          std::invalid_argument,
          "rigid::SO3::project: the SVD of the matrix did not converge; expected a finite 3x3 "
          "matrix");
    const auto& sv = svd.singularValues();
    if (!(sv(2) > T(3) * epsilon<T>() * sv(0)))
      RIGID_THROW(
          std::invalid_argument,
          "rigid::SO3::project: the matrix is rank-deficient (smallest singular value is zero "
          "to rounding); expected a matrix of full rank");
    Matrix3 u = svd.matrixU();
    const Matrix3& v = svd.matrixV();
    if ((u * v.transpose()).determinant() < T(0)) u.col(2) = -u.col(2);
    SO3 out = from_matrix_unchecked(u * v.transpose());
    out.normalize();
    return out;
  }

  /// The rotation by `angle` radians about `axis` (right-hand rule); the axis need not be
  /// unit. Throws std::invalid_argument for a zero or non-finite axis or a non-finite angle.
  template <class OtherDerived>
  static SO3 from_axis_angle(const Eigen::MatrixBase<OtherDerived>& axis, T angle) {
    using std::cos;
    using std::isfinite;
    using std::sin;
    const T n = detail::stable_norm3(T(axis(0)), T(axis(1)), T(axis(2)));
    if (!isfinite(n) || !(n > T(0)))
      RIGID_THROW(
          std::invalid_argument,
          "rigid::SO3::from_axis_angle: the axis is zero or not finite; expected a non-zero "
          "finite axis");
    if (!isfinite(angle))
      RIGID_THROW(
          std::invalid_argument,
          "rigid::SO3::from_axis_angle: the angle is not finite; expected a finite angle in "
          "radians");
    // Unit axis first (each component over n is at most 1): sin/n would overflow for a
    // subnormal axis.
    const T k = sin(angle / T(2));
    return SO3(Vector4<T>(k * (T(axis(0)) / n), k * (T(axis(1)) / n), k * (T(axis(2)) / n),
                          cos(angle / T(2))));
  }

  /// Rot(x, t) = [[1, 0, 0], [0, c, -s], [0, s, c]].
  static SO3 rot_x(T t) noexcept { return elementary(0, t); }
  /// Rot(y, t) = [[c, 0, s], [0, 1, 0], [-s, 0, c]].
  static SO3 rot_y(T t) noexcept { return elementary(1, t); }
  /// Rot(z, t) = [[c, -s, 0], [s, c, 0], [0, 0, 1]].
  static SO3 rot_z(T t) noexcept { return elementary(2, t); }

  /// The minimal rotation (about a x b, by the angle between them) carrying the direction
  /// of a onto the direction of b. With a, b the unit vectors: the axis n is a x b with its
  /// component along a - b removed (so a.n = b.n and the rotation about n takes a exactly to
  /// b, however much a x b cancels near antiparallel), and the angle is that of
  /// (a.b - (a.n)(b.n), n.(a x b)) in the plane perpendicular to n, halved without a
  /// trigonometric call and without cancellation: R a within a few ulp of b at every angle,
  /// pi - d for tiny d included. For exactly antiparallel a, b (a x b vanishes) it is the half
  /// turn about the axis perpendicular to a nearest to the coordinate axis a is least aligned
  /// with. Throws std::invalid_argument for a zero or non-finite vector.
  template <class DerivedA, class DerivedB>
  static SO3 from_two_vectors(const Eigen::MatrixBase<DerivedA>& a,
                              const Eigen::MatrixBase<DerivedB>& b) {
    using std::abs;
    using std::isfinite;
    using std::sqrt;
    const T na = detail::stable_norm3(T(a(0)), T(a(1)), T(a(2)));
    const T nb = detail::stable_norm3(T(b(0)), T(b(1)), T(b(2)));
    if (!isfinite(na) || !isfinite(nb) || !(na > T(0)) || !(nb > T(0)))
      RIGID_THROW(
          std::invalid_argument,
          "rigid::SO3::from_two_vectors: a vector is zero or not finite; expected two non-zero "
          "finite vectors");
    const Vector3 ua = a / na;
    const Vector3 ub = b / nb;
    const Vector3 c = ua.cross(ub);
    // a - b is exact where it is small or where a, b are near antiparallel (Sterbenz), and
    // the exact axis is perpendicular to it: its component along a - b is rounding.
    const Vector3 m = ua - ub;
    const T m2 = m.squaredNorm();
    const Vector3 cp = m2 > T(0) ? Vector3(c - (c.dot(m) / m2) * m) : c;
    const T ncp = detail::stable_norm3(cp(0), cp(1), cp(2));
    if (ncp > T(0)) {
      const Vector3 n = cp / ncp;
      // (sin, cos) of the angle in the plane perpendicular to n, times rho; the half angle's
      // (cos, sin) is proportional to (rho + cos, sin) or (sin, rho - cos), whichever does not
      // cancel.
      const T sn = n.dot(c), cs = ua.dot(ub) - ua.dot(n) * ub.dot(n);
      const T rho = sqrt(sn * sn + cs * cs);
      const T hw = cs >= T(0) ? T(rho + cs) : sn, hv = cs >= T(0) ? sn : T(rho - cs);
      const T k = T(1) / sqrt(hw * hw + hv * hv);
      return SO3(Vector4<T>(k * hv * n(0), k * hv * n(1), k * hv * n(2), k * hw));
    }
    if (ua.dot(ub) > T(0)) return SO3();
    int i = 0;
    if (abs(ua(1)) < abs(ua(i))) i = 1;
    if (abs(ua(2)) < abs(ua(i))) i = 2;
    const Vector3 perp = ua.cross(Vector3::Unit(i)).normalized();
    return SO3(Vector4<T>(perp(0), perp(1), perp(2), T(0)));
  }

  /// From modified Rodrigues parameters p = tan(theta/4) u: q = (1 - |p|^2, 2 p) / (1 + |p|^2).
  /// Any finite p (|p| > 1 is the shadow set of the same rotation; |p| = 1 a half turn). Throws
  /// std::invalid_argument for a non-finite p.
  template <class OtherDerived>
  static SO3 from_mrp(const Eigen::MatrixBase<OtherDerived>& p) {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "from_mrp takes a 3-vector");
    using std::isfinite;
    const Vector3 v(T(p(0)), T(p(1)), T(p(2)));
    const T n2 = v.squaredNorm();
    if (!isfinite(n2))
      RIGID_THROW(std::invalid_argument,
                  "rigid::SO3::from_mrp: the parameters are not finite (or |p|^2 overflows); "
                  "expected a finite 3-vector p = tan(theta/4) u");
    const T k = T(1) / (T(1) + n2);
    return SO3(Vector4<T>(T(2) * k * v(0), T(2) * k * v(1), T(2) * k * v(2), (T(1) - n2) * k));
  }

  /// A rotation drawn uniformly (Haar measure) with the caller's generator, by Shoemake's
  /// method from three uniform numbers.
  template <class URBG>
  static SO3 random(URBG& gen) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double u1 = u(gen), u2 = u(gen), u3 = u(gen);
    const double two_pi = 2.0 * pi<double>();
    const double a = sqrt(1.0 - u1), b = sqrt(u1);
    Vector4<T> q(T(a * sin(two_pi * u2)), T(a * cos(two_pi * u2)), T(b * sin(two_pi * u3)),
                 T(b * cos(two_pi * u3)));
    return SO3(Vector4<T>(q / sqrt(q.squaredNorm())));
  }

  /// J_l(w) = I + ((1 - cos t)/t^2) hat(w) + ((t - sin t)/t^3) hat(w)^2, t = |w|:
  /// exp(w + d) ~ exp(J_l(w) d) exp(w). Coefficients by series where the closed form cancels.
  template <class OtherDerived>
  static Matrix3 left_jacobian(const Eigen::MatrixBase<OtherDerived>& w) noexcept {
    const T t2 = w.squaredNorm();
    const Matrix3 k = hat(w);
    return Matrix3::Identity() + detail::one_minus_cos_over_t2(t2) * k +
           detail::t_minus_sin_over_t3(t2) * (k * k);
  }
  /// J_l(w)^-1 = I - hat(w)/2 + ((1 - (t/2) cot(t/2))/t^2) hat(w)^2, finite for t < 2 pi.
  template <class OtherDerived>
  static Matrix3 left_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& w) noexcept {
    const T t2 = w.squaredNorm();
    const Matrix3 k = hat(w);
    return Matrix3::Identity() - k / T(2) + detail::inverse_jacobian_coefficient(t2) * (k * k);
  }
  /// J_r(w) = J_l(-w) = J_l(w)^T: exp(w + d) ~ exp(w) exp(J_r(w) d).
  template <class OtherDerived>
  static Matrix3 right_jacobian(const Eigen::MatrixBase<OtherDerived>& w) noexcept {
    return left_jacobian(-w);
  }
  /// J_r(w)^-1 = J_l(-w)^-1.
  template <class OtherDerived>
  static Matrix3 right_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& w) noexcept {
    return left_jacobian_inverse(-w);
  }

  /// The stored unit quaternion (x, y, z, w); a write through the mutable form must keep it
  /// unit.
  ///@{
  const Vector4<T>& coeffs() const noexcept { return q_; }
  Vector4<T>& coeffs() noexcept { return q_; }
  ///@}

 private:
  explicit SO3(const Vector4<T>& q) noexcept : q_(q) {}

  static SO3 elementary(int axis, T t) noexcept {
    using std::cos;
    using std::sin;
    Vector4<T> q(T(0), T(0), T(0), cos(t / T(2)));
    q(axis) = sin(t / T(2));
    return SO3(q);
  }

  // Unit quaternion (x, y, z, w) of a rotation matrix by detail::shepperd_row's pivot,
  // divided by its norm, so q is exactly normalised. (On scalars GCC compiles the selects
  // as branches either way; the one formula serves here too.)
  template <class OtherDerived>
  EIGEN_ALWAYS_INLINE static Vector4<T> shepperd(
      const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    using std::sqrt;
    const T e[9] = {T(m(0, 0)), T(m(1, 0)), T(m(2, 0)), T(m(0, 1)), T(m(1, 1)),
                    T(m(2, 1)), T(m(0, 2)), T(m(1, 2)), T(m(2, 2))};
    T x, y, z, w;
    detail::shepperd_row<detail::ScalarMasks<T>>(e, T(1), x, y, z, w);
    const T k = T(1) / sqrt(x * x + y * y + z * z + w * w);
    return Vector4<T>(x * k, y * k, z * k, w * k);
  }

  Vector4<T> q_;
};

/// Geodesic distance |log(a^-1 b)| in [0, pi]: the angle of the rotation b a^-1.
template <class DerivedA, class DerivedB>
typename DerivedA::Scalar distance(const SO3Base<DerivedA>& a,
                                   const SO3Base<DerivedB>& b) noexcept {
  return (a.inverse() * b).angle();
}

/// Geodesic interpolation a exp(t log(a^-1 b)): a at t = 0, b at t = 1, along the shorter
/// arc, at constant angular rate. At exactly a half turn apart the arc is log's choice.
/// Right Jacobians, with tau = b (-) a: J_b = t J_r(t tau) J_r^-1(tau),
/// J_a = exp(t tau)^T - t J_r(t tau) J_l^-1(tau). The result is the same with or without them.
template <class DerivedA, class DerivedB>
SO3<typename DerivedA::Scalar> interpolate(
    const SO3Base<DerivedA>& a, const SO3Base<DerivedB>& b, typename DerivedA::Scalar t,
    OptionalJacobian<typename DerivedA::Scalar, 3, 3> J_a = {},
    OptionalJacobian<typename DerivedA::Scalar, 3, 3> J_b = {}) noexcept {
  using S = typename DerivedA::Scalar;
  if (!J_a && !J_b) return a * SO3<S>::exp(t * (a.inverse() * b).log());
  Matrix3<S> jinv, jr;
  const Vector3<S> tau = (a.inverse() * b).log(jinv);
  const SO3<S> e = SO3<S>::exp(t * tau, jr);
  const Matrix3<S> tjr = t * jr;
  if (J_a) *J_a = e.matrix().transpose() - tjr * jinv.transpose();
  if (J_b) *J_b = tjr * jinv;
  return a * e;
}

/// @}

}  // namespace rigid

namespace Eigen {

/// @addtogroup lie_groups
/// @{

/// An SO3 view over 4 scalars (x, y, z, w) in memory that must hold a unit quaternion; writes
/// through the Map edit that memory. `Map(T* data)` views the scalars at data (the memory must
/// outlive the Map); a copy of the Map is another view of the same memory; assigning any SO3
/// (owned, or a Map, const or not) copies the rotation into the mapped memory and never rebinds the
/// view; `coeffs()` is the unit quaternion (x, y, z, w), a writable `Coeffs` =
/// `Eigen::Map<Eigen::Matrix<T, 4, 1>, Options>` (a write through it must keep the quaternion
/// unit). Options (`Eigen::Aligned16`, ...) states the alignment of data, as for any Eigen::Map.
/// See [Groups](docs/groups.md), views over raw memory.
template <class T, int Options>
class Map<rigid::SO3<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<rigid::SO3<T>, Options>, rigid::SO3MutableBase> {
 public:
  /// `Map(T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
  /// Copies an SO3 (owned or a Map) into the mapped memory.
  using Map::MappedCoeffs::operator=;
};

/// A read-only SO3 view over the unit quaternion (x, y, z, w): `Map(const T* data)` views the
/// scalars at data (the memory must outlive the Map), `coeffs()` is a read-only `Coeffs` =
/// `Eigen::Map<const Eigen::Matrix<T, 4, 1>, Options>`.
template <class T, int Options>
class Map<const rigid::SO3<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<const rigid::SO3<T>, Options>, rigid::SO3Base> {
 public:
  /// `Map(const T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
};

/// @}

}  // namespace Eigen

namespace rigid::detail {
/// The text form "SO3(w: .., x: .., y: .., z: ..)" (see detail/io.hpp).
template <class T>
struct text_form<SO3<T>> {
  using Scalar = T;
  static constexpr const char* name = "SO3";
  static constexpr std::array<const char*, 4> labels{"w", "x", "y", "z"};
  template <class X>
  static std::array<T, 4> values(const X& r) {
    return group_text_fields<4, true>(r);
  }
  static std::optional<SO3<T>> make(const std::array<T, 4>& v, std::string& why) {
    if (auto q = text_unit_quaternion(v[1], v[2], v[3], v[0], "SO3", why))
      return group_from_text_fields<SO3<T>>(*q, v);
    return std::nullopt;
  }
};

/// The text form "AxisAngle(x: .., y: .., z: .., angle: ..)": finite, the axis unit to within
/// default_tolerance (kept as written).
template <class T>
struct text_form<AxisAngle<T>> {
  using Scalar = T;
  static constexpr const char* name = "AxisAngle";
  static constexpr std::array<const char*, 4> labels{"x", "y", "z", "angle"};
  static std::array<T, 4> values(const AxisAngle<T>& a) {
    return {a.axis[0], a.axis[1], a.axis[2], a.angle};
  }
  static std::optional<AxisAngle<T>> make(const std::array<T, 4>& v, std::string& why) {
    using std::abs;
    using std::sqrt;
    if (!all_finite(v)) {
      why = "rigid::AxisAngle: a non-finite value; expected a finite axis and angle";
      return std::nullopt;
    }
    const Vector3<T> axis(v[0], v[1], v[2]);
    if (!(abs(axis.norm() - T(1)) <= default_tolerance<T>())) {
      std::ostringstream os;
      os << "rigid::AxisAngle: the axis has norm " << axis.norm()
         << "; expected a unit axis (to within " << default_tolerance<T>() << ")";
      why = os.str();
      return std::nullopt;
    }
    return AxisAngle<T>{axis, v[3]};
  }
};
}  // namespace rigid::detail
