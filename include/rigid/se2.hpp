/// @file
/// rigid::SE2 — rigid motions of the plane, stored as a unit complex number then a translation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "rigid/common.hpp"
#include "rigid/detail/formulas/planar.hpp"
#include "rigid/detail/io.hpp"
#include "rigid/detail/lie_group_ops.hpp"
#include "rigid/detail/map.hpp"
#include "rigid/detail/math.hpp"
#include "rigid/se3.hpp"
#include "rigid/so2.hpp"

namespace rigid {

/// @addtogroup lie_groups
/// @{

template <class T>
class SE2;

/// SE2 over double and over float.
///@{
using SE2d = SE2<double>;
using SE2f = SE2<float>;
///@}

namespace detail {
template <class T>
struct traits<SE2<T>> {
  using Scalar = T;
};

/// The right Jacobian of SE2's exp at xi = (v, w) (Sola, Deray & Atchuthan 2018, eq. 163):
/// [[a, b, v1 d - v2 c2], [-b, a, v1 c2 + v2 d], [0, 0, 1]] with a = sin w/w,
/// b = (1 - cos w)/w, c2 = (1 - cos w)/w^2 and d = (w - sin w)/w^2, each without cancellation
/// (c2 and d through the series of detail/math.hpp).
template <class T>
Matrix3<T> se2_right_jacobian(T v1, T v2, T w, T a, T b) noexcept {
  const T t2 = w * w;
  const T c2 = one_minus_cos_over_t2(t2);
  const T d = w * t_minus_sin_over_t3(t2);
  Matrix3<T> j;
  j << a, b, v1 * d - v2 * c2,  //
      -b, a, v1 * c2 + v2 * d,  //
      T(0), T(0), T(1);
  return j;
}

/// The inverse of se2_right_jacobian: [[alpha, -w/2, w k v1 + v2/2], [w/2, alpha,
/// -v1/2 + w k v2], [0, 0, 1]] with alpha = (w/2) cot(w/2) (the 2x2 block V^-1's) and
/// k = (1 - (w/2) cot(w/2))/w^2 (inverse_jacobian_coefficient, finite for |w| < 2 pi): the
/// block [[a, b], [-b, a]] is the complex number a - ib, whose inverse is alpha + i w/2, and
/// its product with the last column simplifies to this form.
template <class T>
Matrix3<T> se2_right_jacobian_inverse(T v1, T v2, T w, T alpha) noexcept {
  const T wk = w * inverse_jacobian_coefficient(T(w * w));
  const T h = w / T(2);
  Matrix3<T> j;
  j << alpha, -h, wk * v1 + v2 / T(2),  //
      h, alpha, wk * v2 - v1 / T(2),    //
      T(0), T(0), T(1);
  return j;
}
}  // namespace detail

/// Storage-agnostic planar rigid-motion operations shared by SE2<T>, Eigen::Map<SE2<T>> and
/// Eigen::Map<const SE2<T>>. Derived provides `coeffs()`: 4 scalars, the unit complex number
/// (c, s) = (cos t, sin t) of the rotation, then the translation (x, y). T = (R, t) maps a
/// point p to R p + t and a free vector v to R v; `T_a_b` maps frame-b coordinates to frame a.
/// Tangent xi = (vx, vy, w), linear first; hat(xi) = [[0, -w, vx], [w, 0, vy], [0, 0, 0]].
template <class Derived>
class SE2Base {
 public:
  /// The scalar type (float, double, an autodiff scalar).
  using Scalar = typename detail::traits<Derived>::Scalar;
  /// Short for Scalar.
  using T = Scalar;
  /// A 2-vector over T (points, free vectors and translations of the plane).
  using Vector2 = rigid::Vector2<T>;
  /// A 3-vector over T (tangents (vx, vy, w), homogeneous points).
  using Vector3 = rigid::Vector3<T>;
  /// A 2x2 matrix over T (the rotation matrix).
  using Matrix2 = rigid::Matrix2<T>;
  /// A 3x3 matrix over T: the homogeneous form [[R, t], [0, 1]], adjoints and Jacobians.
  using Matrix3 = rigid::Matrix3<T>;
  /// Eigen's planar isometry, the same motion x -> R x + t.
  using Isometry = Eigen::Transform<T, 2, Eigen::Isometry>;
  /// The tangent (vx, vy, w): linear velocity first, then the angular rate.
  using Tangent = Vector3;
  /// The owning type SE2<T> that every operation returns (also for a Map).
  using Plain = SE2<T>;
  /// Degrees of freedom: the tangent dimension (vx, vy, w).
  static constexpr int DoF = 3;
  /// Number of stored scalars: (cos t, sin t), then the translation (x, y).
  static constexpr int num_parameters = 4;

  /// The 4 stored scalars: (cos t, sin t), then the translation (x, y).
  decltype(auto) coeffs() const noexcept { return derived().coeffs(); }
  /// Pointer to the 4 stored scalars in memory order (cos t, sin t, x, y).
  const T* data() const noexcept { return coeffs().data(); }
  /// Prints "SE2(c: .., s: .., tx: .., ty: ..)", the stored (cos t, sin t) of R, then t, with the
  /// stream's precision; at std::numeric_limits<T>::max_digits10 digits rigid::from_string reads
  /// back the same bits (rigid/io.hpp).
  friend std::ostream& operator<<(std::ostream& os, const SE2Base& g) {
    return detail::write_text(os, g.derived());
  }

  /// The rotation: a read-only view into this pose's storage; copy it into an SO2<T> to keep
  /// it beyond the pose's lifetime.
  Eigen::Map<const SO2<T>> so2() const noexcept { return Eigen::Map<const SO2<T>>(data()); }
  /// The rotation, as so2().
  Eigen::Map<const SO2<T>> rotation() const noexcept { return so2(); }
  /// The translation t (the origin of the moved frame): a read-only view into the storage.
  Eigen::Map<const Vector2> translation() const noexcept {
    return Eigen::Map<const Vector2>(data() + 2);
  }
  /// The heading angle t in (-pi, pi] (SO2::angle of the rotation).
  T angle() const noexcept { return so2().angle(); }
  /// The planar pose (x, y, theta): translation, then the heading in (-pi, pi] (the order of
  /// GTSAM's Pose2 and of rigid-convert's pose2).
  Vector3 x_y_theta() const noexcept { return Vector3(T(data()[2]), T(data()[3]), angle()); }

  /// The homogeneous matrix [[R, t], [0, 0, 1]].
  Matrix3 matrix() const noexcept {
    const T* d = data();
    Matrix3 m;
    m << d[0], -d[1], d[2], d[1], d[0], d[3], T(0), T(0), T(1);
    return m;
  }
  /// The same motion as an Eigen::Isometry2 (linear part R, translation t).
  Isometry to_isometry() const noexcept {
    Isometry iso = Isometry::Identity();
    iso.linear() = so2().matrix();
    iso.translation() = translation();
    return iso;
  }

  /// Logarithm xi = (v, w) with w = atan2(s, c) in (-pi, pi] and v = V(w)^-1 t,
  /// V^-1 = [[alpha, w/2], [-w/2, alpha]], alpha = (w/2) cot(w/2) (detail::se2_log_coefficient:
  /// a few ulp from w = 0 to the half turn, where alpha = 0 and log stays defined).
  /// J = J_r^-1(xi) (Sola et al. 2018), finite at the half turn.
  Tangent log(OptionalJacobian<T, 3, 3> J = {}) const noexcept {
    using std::atan2;
    const T* d = data();
    const T c = d[0], s = d[1], x = d[2], y = d[3];
    const T w = detail::so2_angle(c, s, [](const T& a, const T& b) { return T(atan2(a, b)); });
    const T alpha = detail::se2_log_coefficient(w, c, s);
    const T h = w / T(2);
    const Tangent xi(alpha * x + h * y, alpha * y - h * x, w);
    if (J) *J = detail::se2_right_jacobian_inverse(xi(0), xi(1), w, alpha);
    return xi;
  }

  /// The inverse (R^T, -R^T t). J = -Ad_T.
  Plain inverse(OptionalJacobian<T, 3, 3> J = {}) const noexcept {
    const T* d = data();
    const T c = d[0], s = d[1];
    if (J) *J = -adjoint();
    // -R^T t = (-(c x + s y), s x - c y).
    return Plain(c, -s, -(c * d[2] + s * d[3]), s * d[2] - c * d[3]);
  }

  /// Composition T_ac = T_ab * T_bc (apply T_bc first): the rotations as SO2's product (with
  /// its norm step), the translation R_ab t_bc + t_ab.
  template <class Other>
  Plain operator*(const SE2Base<Other>& o) const noexcept {
    const T* a = data();
    const T* b = o.data();
    T c, s, x, y;
    detail::so2_product(a[0], a[1], T(b[0]), T(b[1]), c, s);
    detail::so2_apply(a[0], a[1], T(b[2]), T(b[3]), a[2], a[3], x, y);
    return Plain(c, s, x, y);
  }

  /// Transforms a point: R p + t.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 2 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector2 operator*(const Eigen::MatrixBase<OtherDerived>& p) const noexcept {
    const T* d = data();
    Vector2 out;
    detail::so2_apply(d[0], d[1], T(p(0)), T(p(1)), d[2], d[3], out(0), out(1));
    return out;
  }

  /// Transforms a free vector (a direction, a velocity): R v; the translation does not act.
  template <class OtherDerived>
  Vector2 transform_vector(const Eigen::MatrixBase<OtherDerived>& v) const noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 2 && OtherDerived::ColsAtCompileTime == 1,
                  "transform_vector takes a 2-vector");
    return so2() * v;
  }

  /// Adjoint matrix for the twist order (v, w): Ad_T = [[R, (t_y, -t_x)^T], [0, 1]], so that
  /// T exp(xi) T^-1 = exp(Ad_T xi) (Sola et al. 2018, eq. 159).
  Matrix3 adjoint() const noexcept {
    const T* d = data();
    Matrix3 m;
    m << d[0], -d[1], d[3], d[1], d[0], -d[2], T(0), T(0), T(1);
    return m;
  }

  // ------------------------------------------------------------------------------------------
  // Operations with optional Jacobians. Convention (Sola, Deray & Atchuthan 2018): right
  // Jacobians J = d(f(X (+) d) (-) f(X))/dd at d = 0, X (+) d = X exp(d), Y (-) X =
  // log(X^-1 Y); for vector arguments and results the plain derivative.
  // ------------------------------------------------------------------------------------------

  /// Composition T Y, the same result as operator*. J_this = Ad_Y^-1, J_other = I.
  template <class Other>
  Plain compose(const SE2Base<Other>& o, OptionalJacobian<T, 3, 3> J_this = {},
                OptionalJacobian<T, 3, 3> J_other = {}) const noexcept {
    if (J_this) *J_this = o.inverse().adjoint();
    if (J_other) *J_other = Matrix3::Identity();
    return *this * o;
  }

  /// Transforms a point: R p + t, the same result as operator*. J_this (2x3) =
  /// [R, R hat(1) p] (Sola et al. 2018, eq. 166), J_point = R.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 2 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector2 act(const Eigen::MatrixBase<OtherDerived>& p, OptionalJacobian<T, 2, 3> J_this = {},
              OptionalJacobian<T, 2, 2> J_point = {}) const noexcept {
    const Vector2 out = *this * p;
    if (J_this || J_point) {
      const T* d = data();
      const T c = d[0], s = d[1];
      if (J_this) {
        // R hat(1) p = R (-p_y, p_x) = (-(s p_x + c p_y), c p_x - s p_y).
        auto j = *J_this;
        j << c, -s, -(s * T(p(0)) + c * T(p(1))), s, c, c * T(p(0)) - s * T(p(1));
      }
      if (J_point) {
        auto j = *J_point;
        j << c, -s, s, c;
      }
    }
    return out;
  }

  /// Right plus T (+) xi = T exp(xi). J_this = Ad_exp(xi)^-1, J_tau = J_r(xi).
  template <class OtherDerived>
  Plain plus(const Eigen::MatrixBase<OtherDerived>& tau, OptionalJacobian<T, 3, 3> J_this = {},
             OptionalJacobian<T, 3, 3> J_tau = {}) const noexcept {
    const Plain e = Plain::exp(tau, J_tau);
    if (J_this) *J_this = e.inverse().adjoint();
    return *this * e;
  }

  /// Right minus this (-) X = log(X^-1 this) = xi. J_this = J_r^-1(xi),
  /// J_other = -J_l^-1(xi) = -J_r^-1(-xi).
  template <class Other>
  Tangent minus(const SE2Base<Other>& x, OptionalJacobian<T, 3, 3> J_this = {},
                OptionalJacobian<T, 3, 3> J_other = {}) const noexcept {
    const Plain d = x.inverse() * *this;
    if (!J_this && !J_other) return d.log();
    Matrix3 jinv;
    const Tangent tau = d.log(jinv);
    if (J_this) *J_this = jinv;
    // J_l^-1 = J_r^-1 Ad_D^-1.
    if (J_other) *J_other = -(jinv * d.inverse().adjoint());
    return tau;
  }

  /// this^-1 Y = Z. J_this = -Ad_Z^-1, J_other = I.
  template <class Other>
  Plain between(const SE2Base<Other>& y, OptionalJacobian<T, 3, 3> J_this = {},
                OptionalJacobian<T, 3, 3> J_other = {}) const noexcept {
    const Plain z = inverse() * y;
    if (J_this) *J_this = -z.inverse().adjoint();
    if (J_other) *J_other = Matrix3::Identity();
    return z;
  }

  /// The adjoint action Ad_T xi = (R v + w (t_y, -t_x), w). J_this = -Ad_T ad(xi),
  /// J_tau = Ad_T.
  template <class OtherDerived>
  Tangent apply_adjoint(const Eigen::MatrixBase<OtherDerived>& xi,
                        OptionalJacobian<T, 3, 3> J_this = {},
                        OptionalJacobian<T, 3, 3> J_tau = {}) const noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "apply_adjoint takes a 3-vector");
    const Vector3 x = xi;
    const Matrix3 ad = adjoint();
    if (J_this) *J_this = -(ad * Plain::ad(x));
    if (J_tau) *J_tau = ad;
    return ad * x;
  }

  /// Left plus exp(xi) T. Jacobians in the right convention: J_this = I, J_tau =
  /// Ad_T^-1 J_r(xi).
  template <class OtherDerived>
  Plain lplus(const Eigen::MatrixBase<OtherDerived>& tau, OptionalJacobian<T, 3, 3> J_this = {},
              OptionalJacobian<T, 3, 3> J_tau = {}) const noexcept {
    if (J_this) *J_this = Matrix3::Identity();
    if (!J_tau) return Plain::exp(tau) * *this;
    Matrix3 jr;
    const Plain e = Plain::exp(tau, jr);
    *J_tau = inverse().adjoint() * jr;
    return e * *this;
  }

  /// Left minus log(this X^-1) = xi, so this = exp(xi) X. Jacobians in the right convention:
  /// J_this = J_r^-1(xi) Ad_X, J_other = -J_r^-1(xi) Ad_X.
  template <class Other>
  Tangent lminus(const SE2Base<Other>& x, OptionalJacobian<T, 3, 3> J_this = {},
                 OptionalJacobian<T, 3, 3> J_other = {}) const noexcept {
    const Plain d = *this * x.inverse();
    if (!J_this && !J_other) return d.log();
    Matrix3 jinv;
    const Tangent tau = d.log(jinv);
    const Matrix3 m = jinv * x.adjoint();
    if (J_this) *J_this = m;
    if (J_other) *J_other = -m;
    return tau;
  }

  /// The motion in 3-space with the same rotation about z and translation (x, y, 0): the
  /// embedding SE(2) -> SE(3) of the plane z = 0.
  SE3<T> to_se3() const noexcept {
    const T* d = data();
    return SE3<T>(so2().to_so3(), Vector3(d[2], d[3], T(0)));
  }

  /// The same motion with scalar U.
  template <class U>
  SE2<U> cast() const noexcept {
    const T* d = data();
    return SE2<U>(SO2<U>::from_unit_complex_unchecked(U(d[0]), U(d[1])),
                  rigid::Vector2<U>(U(d[2]), U(d[3])));
  }

  /// True when the stored scalars agree within tol: the rotations as SO2::is_approx, the
  /// translations within tol (max norm) relative to max(1, |t|).
  template <class Other>
  bool is_approx(const SE2Base<Other>& o, T tol = default_approx_tolerance<T>()) const noexcept {
    using std::abs;
    if (!so2().is_approx(o.so2(), tol)) return false;
    const Vector2 a = translation(), b = o.translation();
    const T scale = T(1) + a.cwiseAbs().maxCoeff();
    return (a - b).cwiseAbs().maxCoeff() <= tol * scale;
  }

 protected:
  /// This object as its storage type Derived (the CRTP downcast).
  const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }
};

/// Operations that write to the storage (SE2<T> and Eigen::Map<SE2<T>>, not the const Map).
template <class Derived>
class SE2MutableBase : public SE2Base<Derived> {
 public:
  using typename SE2Base<Derived>::T;
  using typename SE2Base<Derived>::Vector2;

  using SE2Base<Derived>::data;
  /// Mutable pointer to the 4 stored scalars (cos t, sin t, x, y).
  T* data() noexcept { return mut().coeffs().data(); }
  using SE2Base<Derived>::so2;
  /// The rotation as a writable view into the storage (keep it unit).
  Eigen::Map<SO2<T>> so2() noexcept { return Eigen::Map<SO2<T>>(data()); }
  using SE2Base<Derived>::translation;
  /// The translation as a writable view into the storage.
  Eigen::Map<Vector2> translation() noexcept { return Eigen::Map<Vector2>(data() + 2); }

  /// In-place composition *this = *this * o.
  template <class Other>
  Derived& operator*=(const SE2Base<Other>& o) noexcept {
    const SE2<T> r = *this * o;
    mut().coeffs() = r.coeffs();
    return mut();
  }

  /// Rescales the rotation's complex number to unit norm.
  void normalize() noexcept { so2().normalize(); }

 private:
  Derived& mut() noexcept { return static_cast<Derived&>(*this); }
};

/// A rigid motion of the plane (an element of SE(2)): the unit complex number (cos t, sin t)
/// of its rotation, then its translation (x, y). `T_a_b` maps frame-b coordinates to frame a
/// and is the pose of frame b in frame a.
template <class T>
class SE2 : public SE2MutableBase<SE2<T>> {
 public:
  /// The scalar type.
  using Scalar = T;
  /// A 2-vector over T (points, translations).
  using Vector2 = rigid::Vector2<T>;
  /// A 3-vector over T (tangents).
  using Vector3 = rigid::Vector3<T>;
  /// A 2x2 matrix over T (the rotation matrix).
  using Matrix2 = rigid::Matrix2<T>;
  /// A 3x3 matrix over T: the homogeneous form, adjoints and Jacobians.
  using Matrix3 = rigid::Matrix3<T>;
  /// The tangent (vx, vy, w): linear velocity first, then the angular rate.
  using Tangent = Vector3;
  /// The stored scalars (cos t, sin t, x, y).
  using Coeffs = Vector4<T>;

  /// The identity motion.
  SE2() noexcept : c_(T(1), T(0), T(0), T(0)) {}
  /// Copies any SE2 (including a Map).
  template <class Other>
  SE2(const SE2Base<Other>& o) noexcept : c_(o.coeffs()) {}  // NOLINT: implicit by design
  /// From a rotation and a translation: p -> R p + t.
  template <class OtherRotation, class OtherDerived>
  SE2(const SO2Base<OtherRotation>& r, const Eigen::MatrixBase<OtherDerived>& t) noexcept
      : c_(T(r.coeffs()[0]), T(r.coeffs()[1]), T(t(0)), T(t(1))) {
    static_assert(OtherDerived::RowsAtCompileTime == 2 && OtherDerived::ColsAtCompileTime == 1,
                  "SE2 takes a 2-vector translation");
  }
  /// From a heading angle (radians) and a translation: (SO2::exp(angle), t).
  template <class OtherDerived>
  SE2(const T& angle, const Eigen::MatrixBase<OtherDerived>& t) noexcept
      : SE2(SO2<T>::exp(angle), t) {}

  /// The identity motion.
  static SE2 identity() noexcept { return SE2(); }

  /// exp(xi) = (exp(w), V(w) v) for xi = (v, w), the matrix exponential of hat(xi), with
  /// V(w) = [[a, -b], [b, a]], a = sin w/w, b = (1 - cos w)/w (detail::se2_exp_coefficients:
  /// a few ulp at every w, 1e-300 and the half turn included). J = J_r(xi) (Sola et al. 2018,
  /// eq. 163).
  template <class OtherDerived>
  static SE2 exp(const Eigen::MatrixBase<OtherDerived>& xi,
                 OptionalJacobian<T, 3, 3> J = {}) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "exp takes a 3-vector (vx, vy, w)");
    using std::cos;
    using std::sin;
    const T v1 = xi(0), v2 = xi(1), w = xi(2);
    const T c = cos(w), s = sin(w);
    T a, b;
    detail::se2_exp_coefficients(w, c, s, a, b);
    if (J) *J = detail::se2_right_jacobian(v1, v2, w, a, b);
    return SE2(c, s, a * v1 - b * v2, b * v1 + a * v2);
  }

  /// From the planar pose (x, y, theta): translation (x, y), heading theta (radians).
  static SE2 from_xy_theta(const T& x, const T& y, const T& theta) noexcept {
    return SE2(SO2<T>::exp(theta), Vector2(x, y));
  }
  /// The pure translation (I, t).
  template <class OtherDerived>
  static SE2 from_translation(const Eigen::MatrixBase<OtherDerived>& t) noexcept {
    return SE2(SO2<T>(), t);
  }
  /// The pure rotation (R, 0).
  template <class OtherRotation>
  static SE2 from_rotation(const SO2Base<OtherRotation>& r) noexcept {
    return SE2(r, Vector2::Zero());
  }

  /// From a 3x3 homogeneous matrix [[R, t], [0, 0, 1]]. Throws std::invalid_argument, naming
  /// the failed test: a dynamic-size matrix that is not 3x3, a non-finite entry, a bottom row
  /// not (0, 0, 1) within tol, or a rotation block that fails SO2::from_matrix(R, tol)
  /// (orthonormal within tol, det R > 0). Default tol sqrt(epsilon).
  template <class OtherDerived>
  static SE2 from_matrix(const Eigen::MatrixBase<OtherDerived>& m, T tol = default_tolerance<T>()) {
    static_assert(detail::can_be_size<OtherDerived, 3, 3>, "from_matrix takes a 3x3 matrix");
    if (m.rows() != 3 || m.cols() != 3)
      RIGID_THROW(std::invalid_argument,
                  detail::wrong_size_message("rigid::SE2::from_matrix", m.rows(), m.cols(), 3, 3));
    const Matrix3 a = m;
    if (!is_valid_transform(a, tol)) throw_invalid_transform(a, tol);
    return from_matrix_unchecked(a);
  }
  /// As from_matrix without exceptions: empty when the matrix fails a test of from_matrix.
  template <class OtherDerived>
  static std::optional<SE2> try_from_matrix(const Eigen::MatrixBase<OtherDerived>& m,
                                            T tol = default_tolerance<T>()) noexcept {
    static_assert(detail::can_be_size<OtherDerived, 3, 3>, "try_from_matrix takes a 3x3 matrix");
    if (m.rows() != 3 || m.cols() != 3) return std::nullopt;
    const Matrix3 a = m;
    if (!is_valid_transform(a, tol)) return std::nullopt;
    return from_matrix_unchecked(a);
  }
  /// From a homogeneous matrix assumed valid (not checked; the bottom row is ignored).
  template <class OtherDerived>
  static SE2 from_matrix_unchecked(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    return SE2(SO2<T>::from_matrix_unchecked(m.template topLeftCorner<2, 2>()),
               Vector2(T(m(0, 2)), T(m(1, 2))));
  }
  /// From an Eigen::Transform (Isometry2 or Affine2). Throws std::invalid_argument unless the
  /// translation is finite and the linear part passes SO2::from_matrix(R, tol).
  template <int Mode, int Options>
  static SE2 from_isometry(const Eigen::Transform<T, 2, Mode, Options>& iso,
                           T tol = default_tolerance<T>()) {
    Matrix3 m = Matrix3::Identity();
    m.template topLeftCorner<2, 2>() = iso.linear();
    m.template topRightCorner<2, 1>() = iso.translation();
    return from_matrix(m, tol);
  }

  /// A random motion: a uniformly distributed rotation (SO2::random) and a translation with
  /// independent components uniform in [-translation_scale, translation_scale].
  template <class URBG>
  static SE2 random(URBG& gen, T translation_scale = T(1)) {
    const SO2<T> r = SO2<T>::random(gen);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double x = u(gen), y = u(gen);
    return SE2(r, Vector2(T(x) * translation_scale, T(y) * translation_scale));
  }

  /// hat(xi) = [[0, -w, vx], [w, 0, vy], [0, 0, 0]] for xi = (vx, vy, w).
  template <class OtherDerived>
  static Matrix3 hat(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "hat takes a 3-vector (vx, vy, w)");
    Matrix3 m;
    m << T(0), -xi(2), xi(0), xi(2), T(0), xi(1), T(0), T(0), T(0);
    return m;
  }
  /// vee(M) = (M02, M12, (M10 - M01)/2): the inverse of hat on se(2) (the skew part of the
  /// rotation block; the bottom row is ignored).
  template <class OtherDerived>
  static Tangent vee(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 3,
                  "vee takes a 3x3 matrix");
    return Tangent(m(0, 2), m(1, 2), (m(1, 0) - m(0, 1)) / T(2));
  }
  /// The small adjoint ad(xi) = [[0, -w, vy], [w, 0, -vx], [0, 0, 0]], so that
  /// ad(xi) eta = vee(hat(xi) hat(eta) - hat(eta) hat(xi)).
  template <class OtherDerived>
  static Matrix3 ad(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "ad takes a 3-vector (vx, vy, w)");
    Matrix3 m;
    m << T(0), -xi(2), xi(1), xi(2), T(0), -xi(0), T(0), T(0), T(0);
    return m;
  }

  /// J_r(xi) = [[a, b, v1 d - v2 c2], [-b, a, v1 c2 + v2 d], [0, 0, 1]] (Sola et al. 2018,
  /// eq. 163; a = sin w/w, b = (1 - cos w)/w, c2 = (1 - cos w)/w^2, d = (w - sin w)/w^2):
  /// exp(xi + d) ~ exp(xi) exp(J_r d).
  template <class OtherDerived>
  static Matrix3 right_jacobian(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    using std::cos;
    using std::sin;
    const T w = xi(2);
    T a, b;
    detail::se2_exp_coefficients(w, T(cos(w)), T(sin(w)), a, b);
    return detail::se2_right_jacobian(T(xi(0)), T(xi(1)), w, a, b);
  }
  /// J_l(xi) = J_r(-xi) (Sola et al. 2018, eq. 164): exp(xi + d) ~ exp(J_l d) exp(xi).
  template <class OtherDerived>
  static Matrix3 left_jacobian(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return right_jacobian(Tangent(-xi));
  }
  /// J_r(xi)^-1 = [[alpha, -w/2, w k v1 + v2/2], [w/2, alpha, w k v2 - v1/2], [0, 0, 1]] with
  /// alpha = (w/2) cot(w/2), k = (1 - alpha)/w^2; finite for |w| < 2 pi.
  template <class OtherDerived>
  static Matrix3 right_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    using std::cos;
    using std::sin;
    const T w = xi(2);
    return detail::se2_right_jacobian_inverse(T(xi(0)), T(xi(1)), w,
                                              detail::se2_log_coefficient(w, T(cos(w)), T(sin(w))));
  }
  /// J_l(xi)^-1 = J_r(-xi)^-1.
  template <class OtherDerived>
  static Matrix3 left_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return right_jacobian_inverse(Tangent(-xi));
  }

  /// The 4 stored scalars (cos t, sin t, x, y).
  const Coeffs& coeffs() const noexcept { return c_; }
  /// The 4 stored scalars, writable (keep the rotation unit).
  Coeffs& coeffs() noexcept { return c_; }

 private:
  template <class>
  friend class SE2Base;

  SE2(const T& c, const T& s, const T& x, const T& y) noexcept : c_(c, s, x, y) {}

  /// The tests of from_matrix: every entry finite (the sum of 0 x is 0 exactly when no entry
  /// is NaN or inf), the bottom row within tol of (0, 0, 1), the rotation block a rotation
  /// within tol.
  static bool is_valid_transform(const Matrix3& a, T tol) noexcept {
    return (a.array() * T(0)).sum() == T(0) && detail::homogeneous_bottom_row_error(a) <= tol &&
           detail::is_rotation2(a(0, 0), a(1, 0), a(0, 1), a(1, 1), tol);
  }

  /// The error of from_matrix for an `a` that fails is_valid_transform: names the first
  /// failed test.
  [[noreturn]] EIGEN_DONT_INLINE static void throw_invalid_transform(const Matrix3& a, T tol) {
    if (!a.allFinite())
      RIGID_THROW(std::invalid_argument,
                  "rigid::SE2::from_matrix: the matrix has a non-finite entry (NaN or inf); "
                  "expected a finite 3x3 homogeneous transform");
    if (!(detail::homogeneous_bottom_row_error(a) <= tol)) {
      std::ostringstream os;
      os << "rigid::SE2::from_matrix: the bottom row is (" << a(2, 0) << ", " << a(2, 1) << ", "
         << a(2, 2) << "); expected (0, 0, 1) within " << tol;
      RIGID_THROW(std::invalid_argument, os.str());
    }
    RIGID_THROW(std::invalid_argument,
                detail::invalid_rotation2_message(
                    a(0, 0), a(1, 0), a(0, 1), a(1, 1), tol,
                    "rigid::SE2::from_matrix: the rotation block is not a rotation"));
  }

  Coeffs c_;
};

/// The distance |log(a^-1 b)| (Euclidean norm of the twist (v, w), mixing the units of the
/// translation and radians: scale the translation first where they should weigh differently).
template <class DerivedA, class DerivedB>
typename DerivedA::Scalar distance(const SE2Base<DerivedA>& a,
                                   const SE2Base<DerivedB>& b) noexcept {
  return (a.inverse() * b).log().norm();
}

/// Geodesic interpolation a exp(t log(a^-1 b)): a at t = 0, b at t = 1, at constant body twist.
/// With D = a^-1 b, d = log(D), E = exp(t d): J_b = t J_r(t d) J_r^-1(d) and
/// J_a = Ad_E^-1 - t J_r(t d) J_l^-1(d), J_l^-1(d) = J_r^-1(d) Ad_D^-1 = J_r^-1(d) - ad(d)
/// (detail::interpolate_geodesic).
template <class DerivedA, class DerivedB>
SE2<typename DerivedA::Scalar> interpolate(
    const SE2Base<DerivedA>& a, const SE2Base<DerivedB>& b, typename DerivedA::Scalar t,
    OptionalJacobian<typename DerivedA::Scalar, 3, 3> J_a = {},
    OptionalJacobian<typename DerivedA::Scalar, 3, 3> J_b = {}) noexcept {
  using S = typename DerivedA::Scalar;
  return detail::interpolate_geodesic<SE2<S>>(a, b, t, J_a, J_b);
}

/// @}

}  // namespace rigid

namespace Eigen {

/// @addtogroup lie_groups
/// @{

/// An SE2 view over 4 scalars (cos t, sin t, x, y) in memory whose complex number must be unit;
/// writes through the Map edit that memory. `Map(T* data)` views the scalars at data (the memory
/// must outlive the Map); a copy of the Map is another view of the same memory; assigning any SE2
/// (owned, or a Map, const or not) copies the motion into the mapped memory and never rebinds the
/// view; `coeffs()` is the 4 scalars (cos t, sin t, x, y), a writable `Coeffs` =
/// `Eigen::Map<Eigen::Matrix<T, 4, 1>, Options>` (a write through it must keep the complex number
/// unit). Options (`Eigen::Aligned16`, ...) states the alignment of data, as for any Eigen::Map.
/// See [Groups](docs/groups.md), views over raw memory.
template <class T, int Options>
class Map<rigid::SE2<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<rigid::SE2<T>, Options>, rigid::SE2MutableBase> {
 public:
  /// `Map(T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
  /// Copies an SE2 (owned or a Map) into the mapped memory.
  using Map::MappedCoeffs::operator=;
};

/// A read-only SE2 view over the 4 scalars (cos t, sin t, x, y): `Map(const T* data)` views the
/// scalars at data (the memory must outlive the Map), `coeffs()` is a read-only `Coeffs` =
/// `Eigen::Map<const Eigen::Matrix<T, 4, 1>, Options>`.
template <class T, int Options>
class Map<const rigid::SE2<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<const rigid::SE2<T>, Options>, rigid::SE2Base> {
 public:
  /// `Map(const T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
};

/// @}

}  // namespace Eigen

namespace rigid::detail {
/// The text form "SE2(c: .., s: .., tx: .., ty: ..)" (see detail/io.hpp): the complex number
/// validated as SO2's, the translation finite.
template <class T>
struct text_form<SE2<T>> {
  using Scalar = T;
  static constexpr const char* name = "SE2";
  static constexpr std::array<const char*, 4> labels{"c", "s", "tx", "ty"};
  template <class X>
  static std::array<T, 4> values(const X& g) {
    return group_text_fields<4, false>(g);
  }
  static std::optional<SE2<T>> make(const std::array<T, 4>& v, std::string& why) {
    const auto z = text_unit_complex(v[0], v[1], "SE2", why);
    if (!z || !text_finite_vector(std::array<T, 2>{v[2], v[3]}, "SE2", "translation", why))
      return std::nullopt;
    return group_from_text_fields<SE2<T>>(*z, v);
  }
};
}  // namespace rigid::detail
