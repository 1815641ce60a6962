/// @file
/// rigid::SE23 — extended poses SE_2(3) (attitude, velocity, position), stored as a unit
/// quaternion, then the velocity, then the position.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "rigid/common.hpp"
#include "rigid/detail/errors.hpp"
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/io.hpp"
#include "rigid/detail/lie_group_ops.hpp"
#include "rigid/detail/map.hpp"
#include "rigid/detail/math.hpp"
#include "rigid/quaternion.hpp"
#include "rigid/se3.hpp"
#include "rigid/so3.hpp"

namespace rigid {

/// @addtogroup lie_groups
/// @{

template <class T>
class SE23;

/// Extended poses in double and float.
///@{
using SE23d = SE23<double>;
using SE23f = SE23<float>;
///@}

namespace detail {
template <class T>
struct traits<SE23<T>> {
  using Scalar = T;
};
}  // namespace detail

/// Storage-agnostic extended-pose operations shared by SE23<T>, Eigen::Map<SE23<T>> and
/// Eigen::Map<const SE23<T>>. Derived provides `coeffs()`: 10 scalars, the unit quaternion
/// (x, y, z, w) of the attitude R, the velocity v, then the position p (both in the world
/// frame a of `X_a_b`). Homogeneous form [[R, v, p], [0, 1, 0], [0, 0, 1]] (5x5). Tangent
/// xi = (rho_v, rho_p, w): the two linear parts first, in storage order, then the rotation
/// vector; hat(xi) = [[hat(w), rho_v, rho_p], [0, 0, 0], [0, 0, 0]]. manif's SE_2_3 orders
/// its tangent (rho_p, w, rho_v) and GTSAM's NavState (w, rho_p, rho_v).
template <class Derived>
class SE23Base : public detail::LieGroupOps<Derived, SE23<typename detail::traits<Derived>::Scalar>,
                                            typename detail::traits<Derived>::Scalar, 9> {
 public:
  /// The scalar type (float, double, an autodiff scalar).
  using Scalar = typename detail::traits<Derived>::Scalar;
  /// Short for Scalar.
  using T = Scalar;
  /// A 3-vector over T (velocity, position, rotation vectors).
  using Vector3 = rigid::Vector3<T>;
  /// A 3x3 matrix over T (the attitude matrix R).
  using Matrix3 = rigid::Matrix3<T>;
  /// A 5x5 matrix over T: the homogeneous form [[R, v, p], [0, 1, 0], [0, 0, 1]].
  using Matrix5 = Eigen::Matrix<T, 5, 5>;
  /// The tangent (rho_v, rho_p, w): the two linear parts in storage order, then the rotation
  /// vector.
  using Tangent = Eigen::Matrix<T, 9, 1>;
  /// A 9x9 matrix over T: adjoints and Jacobians on the tangent (rho_v, rho_p, w).
  using Matrix9 = Eigen::Matrix<T, 9, 9>;
  /// The owning type SE23<T> that every operation returns (also for a Map).
  using Plain = SE23<T>;
  /// Degrees of freedom: the tangent dimension (rho_v, rho_p, w).
  static constexpr int DoF = 9;
  /// Number of stored scalars: quaternion (x, y, z, w), velocity v, position p.
  static constexpr int num_parameters = 10;

  /// The 10 stored scalars: quaternion (x, y, z, w), velocity (x, y, z), position (x, y, z).
  decltype(auto) coeffs() const noexcept { return derived().coeffs(); }
  /// Pointer to the 10 stored scalars in memory order (qx, qy, qz, qw, vx, vy, vz, px, py, pz).
  const T* data() const noexcept { return coeffs().data(); }
  /// Prints "SE23(qw: .., qx: .., qy: .., qz: .., vx: .., vy: .., vz: .., px: .., py: .., pz: ..)",
  /// the stored quaternion of R, the velocity v and the position p, with the stream's precision; at
  /// std::numeric_limits<T>::max_digits10 digits rigid::from_string reads back the same bits
  /// (rigid/io.hpp).
  friend std::ostream& operator<<(std::ostream& os, const SE23Base& g) {
    return detail::write_text(os, g.derived());
  }

  /// The attitude R: a read-only view into the storage.
  Eigen::Map<const SO3<T>> rotation() const noexcept { return Eigen::Map<const SO3<T>>(data()); }
  /// The velocity v: a read-only view into the storage.
  Eigen::Map<const Vector3> velocity() const noexcept {
    return Eigen::Map<const Vector3>(data() + 4);
  }
  /// The position p: a read-only view into the storage.
  Eigen::Map<const Vector3> position() const noexcept {
    return Eigen::Map<const Vector3>(data() + 7);
  }
  /// The attitude's unit quaternion (w may be negative).
  Quaternion<T> quaternion() const noexcept { return rotation().quaternion(); }
  /// The pose (R, p) without the velocity: SE23 -> SE3 forgets v (a group homomorphism).
  SE3<T> pose() const noexcept { return SE3<T>(rotation(), position()); }

  /// The homogeneous matrix [[R, v, p], [0, 1, 0], [0, 0, 1]].
  Matrix5 matrix() const noexcept {
    Matrix5 m = Matrix5::Identity();
    m.template topLeftCorner<3, 3>() = rotation().matrix();
    m.template block<3, 1>(0, 3) = velocity();
    m.template block<3, 1>(0, 4) = position();
    return m;
  }

  /// Logarithm: xi = (rho_v, rho_p, w) with exp(xi) = X and |w| in [0, pi]: w = log(R) (as
  /// SO3::log, including the axis sign at exactly pi), rho_v = J_l(w)^-1 v and
  /// rho_p = J_l(w)^-1 p with SE3::log's coefficient of J_l(w)^-1, read off the quaternion
  /// (accurate up to pi). J = J_r(xi)^-1 (two SE3 blocks sharing w).
  Tangent log(OptionalJacobian<T, 9, 9> J = {}) const noexcept {
    const T* d = data();
    const T x = d[0], y = d[1], z = d[2], qw = d[3];
    const T n2 = x * x + y * y + z * z;
    const T sg = detail::canonical_sign(x, y, z, qw);
    const T aw = sg * qw;  // |qw|, with its derivative at the half turn (see SO3::log)
    const T c = detail::unit_log_coefficient(n2, aw);
    const T k = T(2) * sg * c;
    const Vector3 w(k * x, k * y, k * z);
    const T cinv = detail::inverse_jacobian_coefficient_from_cot<T>(w.squaredNorm(), c * aw);
    Tangent xi;
    for (int o = 0; o < 6; o += 3)
      detail::so3_jacobian_form_apply<T>(w(0), w(1), w(2), d[4 + o], d[5 + o], d[6 + o], T(-0.5),
                                         cinv, xi(o), xi(o + 1), xi(o + 2));
    xi.template tail<3>() = w;
    if (J) *J = Plain::right_jacobian_inverse(xi);
    return xi;
  }

  /// The inverse X^-1 = (R^T, -R^T v, -R^T p). J = -Ad_X.
  Plain inverse(OptionalJacobian<T, 9, 9> J = {}) const noexcept {
    const SO3<T> ri = rotation().inverse();
    if (J) *J = -adjoint();
    return Plain(ri, Vector3(-(ri * velocity())), Vector3(-(ri * position())));
  }

  /// Composition X_ac = X_ab * X_bc = (R_ab R_bc, R_ab v_bc + v_ab, R_ab p_bc + p_ab) (apply
  /// X_bc first); the attitude is SO3's product.
  template <class Other>
  Plain operator*(const SE23Base<Other>& o) const noexcept {
    const T* a = data();
    const T* b = o.data();
    T c[10];
    detail::quat_product<T>(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], c[0], c[1], c[2], c[3]);
    for (int i = 4; i < 10; i += 3)
      detail::pose_apply<T>(a[0], a[1], a[2], a[3], b[i], b[i + 1], b[i + 2], a[i], a[i + 1],
                            a[i + 2], c[i], c[i + 1], c[i + 2]);
    return Plain(c);
  }

  /// Transforms a point by the pose part: R x + p (the 5x5 matrix on (x, 0, 1)).
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 3 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector3 operator*(const Eigen::MatrixBase<OtherDerived>& x) const noexcept {
    const T* d = data();
    Vector3 r;
    detail::pose_apply<T>(d[0], d[1], d[2], d[3], T(x(0)), T(x(1)), T(x(2)), d[7], d[8], d[9], r(0),
                          r(1), r(2));
    return r;
  }

  /// Transforms a point, R x + p (the same value as `*this * x`). J_this (3x9, tau =
  /// (rho_v, rho_p, w)) = [0, R, -R hat(x)], since X exp(tau) x = R (x + w x x + rho_p) + p to
  /// first order; J_point = R.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 3 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector3 act(const Eigen::MatrixBase<OtherDerived>& x, OptionalJacobian<T, 3, 9> J_this = {},
              OptionalJacobian<T, 3, 3> J_point = {}) const noexcept {
    const Vector3 r = *this * x;
    if (J_this || J_point) {
      const Matrix3 m = rotation().matrix();
      if (J_this) {
        auto j = *J_this;
        j.template leftCols<3>().setZero();
        j.template block<3, 3>(0, 3) = m;
        j.template rightCols<3>() = m * hat(Vector3(-x));
      }
      if (J_point) *J_point = m;
    }
    return r;
  }

  /// Rotates a free vector (a direction, a velocity, a specific force): R u.
  template <class OtherDerived>
  Vector3 transform_vector(const Eigen::MatrixBase<OtherDerived>& u) const noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "transform_vector takes a 3-vector");
    return rotation() * u;
  }

  /// Adjoint matrix for the tangent order (rho_v, rho_p, w):
  /// Ad_X = [[R, 0, hat(v) R], [0, R, hat(p) R], [0, 0, R]].
  Matrix9 adjoint() const noexcept {
    const Matrix3 r = rotation().matrix();
    Matrix9 m = Matrix9::Zero();
    m.template block<3, 3>(0, 0) = r;
    m.template block<3, 3>(3, 3) = r;
    m.template block<3, 3>(6, 6) = r;
    m.template block<3, 3>(0, 6) = hat(Vector3(velocity())) * r;
    m.template block<3, 3>(3, 6) = hat(Vector3(position())) * r;
    return m;
  }

  /// The same extended pose with scalar U.
  template <class U>
  SE23<U> cast() const noexcept {
    return SE23<U>(Eigen::Matrix<U, 10, 1>(coeffs().template cast<U>()));
  }

  /// True when the attitudes agree as SO3::is_approx(tol) does and the velocity and the
  /// position each within tol max(1, |a|, |b|).
  template <class Other>
  bool is_approx(const SE23Base<Other>& o, T tol = default_approx_tolerance<T>()) const noexcept {
    if (!rotation().is_approx(o.rotation(), tol)) return false;
    const auto close = [tol](const Vector3& a, const Vector3& b) {
      T s = T(1);
      if (a.squaredNorm() > s) s = a.squaredNorm();
      if (b.squaredNorm() > s) s = b.squaredNorm();
      return (a - b).squaredNorm() <= tol * tol * s;
    };
    return close(velocity(), o.velocity()) && close(position(), o.position());
  }

 protected:
  /// This object as its storage type Derived (the CRTP downcast).
  const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }
};

/// Operations that write to the storage (SE23<T> and Eigen::Map<SE23<T>>, not the const Map).
template <class Derived>
class SE23MutableBase : public SE23Base<Derived> {
 public:
  using typename SE23Base<Derived>::T;
  using typename SE23Base<Derived>::Vector3;
  using SE23Base<Derived>::data;
  using SE23Base<Derived>::rotation;
  using SE23Base<Derived>::velocity;
  using SE23Base<Derived>::position;

  /// Mutable pointer to the 10 stored scalars; writes must keep the quaternion unit.
  T* data() noexcept { return mut().coeffs().data(); }
  /// The attitude as a writable view into the storage.
  Eigen::Map<SO3<T>> rotation() noexcept { return Eigen::Map<SO3<T>>(data()); }
  /// The velocity as a writable view into the storage.
  Eigen::Map<Vector3> velocity() noexcept { return Eigen::Map<Vector3>(data() + 4); }
  /// The position as a writable view into the storage.
  Eigen::Map<Vector3> position() noexcept { return Eigen::Map<Vector3>(data() + 7); }

  /// In-place composition *this = *this * o (o may alias *this).
  template <class Other>
  Derived& operator*=(const SE23Base<Other>& o) noexcept {
    const SE23<T> r = *this * o;
    mut().coeffs() = r.coeffs();
    return mut();
  }

 private:
  Derived& mut() noexcept { return static_cast<Derived&>(*this); }
};

/// An extended pose (an element of SE_2(3)): X = (R, v, p), attitude, velocity and position
/// of a body frame b in a frame a, homogeneous [[R, v, p], [0, 1, 0], [0, 0, 1]]. Stored as 10
/// scalars: the unit quaternion (x, y, z, w) of R, v, then p (`data()`). The state of an
/// inertial navigation filter; tangent xi = (rho_v, rho_p, w).
template <class T>
class SE23 : public SE23MutableBase<SE23<T>> {
 public:
  /// The scalar type.
  using Scalar = T;
  /// A 3-vector over T (velocity, position).
  using Vector3 = rigid::Vector3<T>;
  /// A 3x3 matrix over T (the attitude matrix).
  using Matrix3 = rigid::Matrix3<T>;
  /// A 5x5 matrix over T: the homogeneous form [[R, v, p], [0, 1, 0], [0, 0, 1]].
  using Matrix5 = Eigen::Matrix<T, 5, 5>;
  /// The tangent (rho_v, rho_p, w).
  using Tangent = Eigen::Matrix<T, 9, 1>;
  /// A 9x9 matrix over T: adjoints and Jacobians.
  using Matrix9 = Eigen::Matrix<T, 9, 9>;
  /// The storage: 10 scalars (qx, qy, qz, qw, vx, vy, vz, px, py, pz).
  using Coeffs = Eigen::Matrix<T, 10, 1>;

  /// The identity (R = I, v = 0, p = 0).
  SE23() noexcept : data_{T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(0), T(0), T(0)} {}
  /// Copies any SE23 (including a Map).
  template <class Other>
  SE23(const SE23Base<Other>& o) noexcept {  // NOLINT: implicit by design
    set(o.coeffs());
  }
  /// The extended pose (R, v, p).
  template <class OtherRotation, class DerivedV, class DerivedP>
  SE23(const SO3Base<OtherRotation>& r, const Eigen::MatrixBase<DerivedV>& v,
       const Eigen::MatrixBase<DerivedP>& p) noexcept {
    static_assert(DerivedV::RowsAtCompileTime == 3 && DerivedP::RowsAtCompileTime == 3,
                  "velocity and position are 3-vectors");
    const auto& q = r.coeffs();
    for (int i = 0; i < 4; ++i) data_[i] = q[i];
    for (int i = 0; i < 3; ++i) {
      data_[4 + i] = v(i);
      data_[7 + i] = p(i);
    }
  }
  /// The pose (R, t) with velocity v: (R, v, t). With v = 0 the embedding SE3 -> SE23, a
  /// group homomorphism (exp((v, w)) maps to exp((0, v, w))).
  // Doxygen misreads a delegating constructor whose line starts `noexcept :`.
  // clang-format off
  template <class Other, class DerivedV>
  SE23(const SE3Base<Other>& pose, const Eigen::MatrixBase<DerivedV>& v) noexcept
      : SE23(pose.rotation(), v, pose.translation()) {}
  // clang-format on

  /// The identity extended pose.
  static SE23 identity() noexcept { return SE23(); }

  /// hat(xi) = [[hat(w), rho_v, rho_p], [0, 0, 0], [0, 0, 0]] (5x5) for xi = (rho_v, rho_p, w).
  template <class OtherDerived>
  static Matrix5 hat(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 9 && OtherDerived::ColsAtCompileTime == 1,
                  "hat takes a 9-vector");
    Matrix5 m = Matrix5::Zero();
    m.template topLeftCorner<3, 3>() = rigid::hat(Vector3(xi.template tail<3>()));
    m.template block<3, 1>(0, 3) = xi.template head<3>();
    m.template block<3, 1>(0, 4) = xi.template segment<3>(3);
    return m;
  }
  /// vee(M) = (rho_v, rho_p, w): columns 3 and 4 of the top rows, and w = vee of the
  /// skew-symmetric part of the upper-left block; the bottom rows are ignored.
  template <class OtherDerived>
  static Tangent vee(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 5 && OtherDerived::ColsAtCompileTime == 5,
                  "vee takes a 5x5 matrix");
    Tangent xi;
    xi.template head<3>() = m.template block<3, 1>(0, 3);
    xi.template segment<3>(3) = m.template block<3, 1>(0, 4);
    xi.template tail<3>() = rigid::vee(Matrix3(m.template topLeftCorner<3, 3>()));
    return xi;
  }
  /// The small adjoint ad(xi) = [[hat(w), 0, hat(rho_v)], [0, hat(w), hat(rho_p)],
  /// [0, 0, hat(w)]] (9x9): ad(xi) eta = vee([hat(xi), hat(eta)]).
  template <class OtherDerived>
  static Matrix9 ad(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 9 && OtherDerived::ColsAtCompileTime == 1,
                  "ad takes a 9-vector");
    const Matrix3 hw = rigid::hat(Vector3(xi.template tail<3>()));
    Matrix9 m = Matrix9::Zero();
    m.template block<3, 3>(0, 0) = hw;
    m.template block<3, 3>(3, 3) = hw;
    m.template block<3, 3>(6, 6) = hw;
    m.template block<3, 3>(0, 6) = rigid::hat(Vector3(xi.template head<3>()));
    m.template block<3, 3>(3, 6) = rigid::hat(Vector3(xi.template segment<3>(3)));
    return m;
  }

  /// exp(xi) = (exp(w), J_l(w) rho_v, J_l(w) rho_p) for xi = (rho_v, rho_p, w), the matrix
  /// exponential of hat(xi) (Sola et al. 2018's extended pose), with SE3's coefficients of
  /// J_l(w) = I + a hat(w) + b hat(w)^2 (one sine and cosine, series where they cancel).
  /// J = J_r(xi) (two SE3 blocks sharing w, see right_jacobian).
  template <class OtherDerived>
  static SE23 exp(const Eigen::MatrixBase<OtherDerived>& xi,
                  OptionalJacobian<T, 9, 9> J = {}) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 9 && OtherDerived::ColsAtCompileTime == 1,
                  "exp takes a 9-vector");
    const Tangent x = xi;
    const Vector3 w = x.template tail<3>();
    T cos_half, sinc_half, a, b;
    detail::se3_exp_coefficients(w.squaredNorm(), cos_half, sinc_half, a, b);
    const T k = sinc_half / T(2);
    Coeffs c;
    c(0) = k * w(0);
    c(1) = k * w(1);
    c(2) = k * w(2);
    c(3) = cos_half;
    for (int o = 0; o < 6; o += 3)
      detail::so3_jacobian_form_apply<T>(w(0), w(1), w(2), x(o), x(o + 1), x(o + 2), a, b, c(4 + o),
                                         c(5 + o), c(6 + o));
    if (J) *J = right_jacobian(x);
    return SE23(c);
  }

  /// From a 5x5 homogeneous matrix [[R, v, p], [0, 1, 0], [0, 0, 1]]. Throws
  /// std::invalid_argument, naming the failed test, unless every entry is finite, the bottom
  /// two rows are (0, 0, 0, 1, 0) and (0, 0, 0, 0, 1) within tol, and the rotation block
  /// passes SO3::from_matrix(R, tol). Default tol: sqrt(epsilon).
  template <class OtherDerived>
  static SE23 from_matrix(const Eigen::MatrixBase<OtherDerived>& m,
                          T tol = default_tolerance<T>()) {
    static_assert(OtherDerived::RowsAtCompileTime == 5 && OtherDerived::ColsAtCompileTime == 5,
                  "from_matrix takes a 5x5 matrix");
    const Matrix5 a = m;
    if (!is_valid_extended_pose(a, tol)) throw_invalid_extended_pose(a, tol);
    return from_matrix_unchecked(a);
  }
  /// As from_matrix without exceptions: the extended pose, or an empty optional when the
  /// matrix fails a test of from_matrix.
  template <class OtherDerived>
  static std::optional<SE23> try_from_matrix(const Eigen::MatrixBase<OtherDerived>& m,
                                             T tol = default_tolerance<T>()) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 5 && OtherDerived::ColsAtCompileTime == 5,
                  "try_from_matrix takes a 5x5 matrix");
    const Matrix5 a = m;
    if (!is_valid_extended_pose(a, tol)) return std::nullopt;
    return from_matrix_unchecked(a);
  }
  /// From a 5x5 matrix assumed valid (not checked; the bottom rows are ignored).
  template <class OtherDerived>
  static SE23 from_matrix_unchecked(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    return SE23(SO3<T>::from_matrix_unchecked(Matrix3(m.template topLeftCorner<3, 3>())),
                Vector3(m.template block<3, 1>(0, 3)), Vector3(m.template block<3, 1>(0, 4)));
  }

  /// A random extended pose: SE3::random(gen, scale) for (R, p) and a velocity with
  /// components uniform in [-scale, scale].
  template <class URBG>
  static SE23 random(URBG& gen, T scale = T(1)) {
    const SE3<T> pose = SE3<T>::random(gen, scale);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double x = u(gen), y = u(gen), z = u(gen);
    return SE23(pose, Vector3(T(x) * scale, T(y) * scale, T(z) * scale));
  }

  /// Left Jacobian of exp, exp(xi + d) ~ exp(J_l(xi) d) exp(xi):
  /// J_l = [[J_l(w), 0, Q(rho_v, w)], [0, J_l(w), Q(rho_p, w)], [0, 0, J_l(w)]], SO3's left
  /// Jacobian on the diagonal and SE3's Q block (SE3::left_jacobian) for each linear part,
  /// since ad(xi) is two copies of se(3)'s ad sharing hat(w).
  template <class OtherDerived>
  static Matrix9 left_jacobian(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return from_se3_blocks(xi, [](const Vector6<T>& x) { return SE3<T>::left_jacobian(x); });
  }
  /// J_l(xi)^-1, the same block form with SE3::left_jacobian_inverse (finite for |w| < 2 pi).
  template <class OtherDerived>
  static Matrix9 left_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return from_se3_blocks(xi,
                           [](const Vector6<T>& x) { return SE3<T>::left_jacobian_inverse(x); });
  }
  /// Right Jacobian J_r(xi) = J_l(-xi): exp(xi + d) ~ exp(xi) exp(J_r(xi) d).
  template <class OtherDerived>
  static Matrix9 right_jacobian(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return left_jacobian(Tangent(-xi));
  }
  /// J_r(xi)^-1 = J_l(-xi)^-1: log(exp(xi) exp(d)) ~ xi + J_r(xi)^-1 d.
  template <class OtherDerived>
  static Matrix9 right_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return left_jacobian_inverse(Tangent(-xi));
  }

  /// The 10 stored scalars (qx, qy, qz, qw, vx, vy, vz, px, py, pz) as a view.
  Eigen::Map<const Coeffs> coeffs() const noexcept { return Eigen::Map<const Coeffs>(data_); }
  /// The 10 stored scalars as a writable view.
  Eigen::Map<Coeffs> coeffs() noexcept { return Eigen::Map<Coeffs>(data_); }

 private:
  template <class>
  friend class SE23Base;

  explicit SE23(const Coeffs& c) noexcept { set(c); }
  explicit SE23(const T (&c)[10]) noexcept {
    for (int i = 0; i < 10; ++i) data_[i] = c[i];
  }

  template <class OtherDerived>
  void set(const Eigen::MatrixBase<OtherDerived>& c) noexcept {
    for (int i = 0; i < 10; ++i) data_[i] = c[i];
  }

  /// The 9x9 matrix [[G, 0, B_v], [0, G, B_p], [0, 0, G]] from the SE3 matrices
  /// f((rho_v, w)) = [[G, B_v], [0, G]] and f((rho_p, w)) = [[G, B_p], [0, G]].
  template <class OtherDerived, class F>
  static Matrix9 from_se3_blocks(const Eigen::MatrixBase<OtherDerived>& xi, F&& f) noexcept {
    const Vector3 w = xi.template tail<3>();
    const Matrix6<T> jv = f(detail::stack(Vector3(xi.template head<3>()), w));
    const Matrix6<T> jp = f(detail::stack(Vector3(xi.template segment<3>(3)), w));
    Matrix9 m = Matrix9::Zero();
    m.template block<3, 3>(0, 0) = jv.template topLeftCorner<3, 3>();
    m.template block<3, 3>(3, 3) = jv.template topLeftCorner<3, 3>();
    m.template block<3, 3>(6, 6) = jv.template topLeftCorner<3, 3>();
    m.template block<3, 3>(0, 6) = jv.template topRightCorner<3, 3>();
    m.template block<3, 3>(3, 6) = jp.template topRightCorner<3, 3>();
    return m;
  }

  /// The tests of from_matrix: every entry finite, the bottom rows within tol of
  /// [0, I_2], the rotation block a rotation within tol.
  static bool is_valid_extended_pose(const Matrix5& a, T tol) noexcept {
    return (a.array() * T(0)).sum() == T(0) && bottom_rows_error(a) <= tol &&
           detail::is_rotation_matrix(a.template topLeftCorner<3, 3>(), tol);
  }

  /// The error of from_matrix for a matrix that fails is_valid_extended_pose.
  [[noreturn]] EIGEN_DONT_INLINE static void throw_invalid_extended_pose(const Matrix5& a, T tol) {
    if (!a.allFinite())
      RIGID_THROW(std::invalid_argument,
                  "rigid::SE23::from_matrix: the matrix has a non-finite entry (NaN or inf); "
                  "expected a finite 5x5 extended pose [[R, v, p], [0, 1, 0], [0, 0, 1]]");
    if (!(bottom_rows_error(a) <= tol)) {
      std::ostringstream os;
      os << "rigid::SE23::from_matrix: the bottom rows are (" << a.row(3) << ") and (" << a.row(4)
         << "); expected (0 0 0 1 0) and (0 0 0 0 1) within " << tol;
      RIGID_THROW(std::invalid_argument, os.str());
    }
    detail::throw_invalid_rotation_matrix<T>(
        Matrix3(a.template topLeftCorner<3, 3>()), tol,
        "rigid::SE23::from_matrix: the rotation block is not a rotation");
  }

  /// The largest deviation of rows 3 and 4 from (0, 0, 0, 1, 0) and (0, 0, 0, 0, 1).
  static T bottom_rows_error(const Matrix5& a) noexcept {
    using std::abs;
    T err = T(0);
    for (int i = 3; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        const T e = abs(a(i, j) - (i == j ? T(1) : T(0)));
        if (e > err) err = e;
      }
    return err;
  }

  T data_[10];
};

/// Geodesic interpolation a exp(t log(a^-1 b)): a at t = 0, b at t = 1. Right Jacobians as
/// for SE3 (detail::interpolate_geodesic).
template <class DerivedA, class DerivedB>
SE23<typename DerivedA::Scalar> interpolate(
    const SE23Base<DerivedA>& a, const SE23Base<DerivedB>& b, typename DerivedA::Scalar t,
    OptionalJacobian<typename DerivedA::Scalar, 9, 9> J_a = {},
    OptionalJacobian<typename DerivedA::Scalar, 9, 9> J_b = {}) noexcept {
  using S = typename DerivedA::Scalar;
  return detail::interpolate_geodesic<SE23<S>>(a, b, t, J_a, J_b);
}

/// The tangent norm |log(a^-1 b)| = sqrt(|rho_v|^2 + |rho_p|^2 + |w|^2): a left-invariant
/// distance that mixes units (m/s, m, rad); weight the tangent for a physical metric.
template <class DerivedA, class DerivedB>
typename DerivedA::Scalar distance(const SE23Base<DerivedA>& a,
                                   const SE23Base<DerivedB>& b) noexcept {
  return (a.inverse() * b).log().norm();
}

/// @}

}  // namespace rigid

namespace Eigen {

/// @addtogroup lie_groups
/// @{

/// An SE23 view over 10 scalars (qx, qy, qz, qw, vx, vy, vz, px, py, pz) in memory (unit
/// quaternion); writes through the Map edit that memory. `Map(T* data)` views the scalars at data
/// (the memory must outlive the Map); a copy of the Map is another view of the same memory;
/// assigning any SE23 (owned, or a Map, const or not) copies the extended pose into the mapped
/// memory and never rebinds the view; `coeffs()` is the 10 scalars (qx, qy, qz, qw, vx, vy, vz, px,
/// py, pz), a writable `Coeffs` = `Eigen::Map<Eigen::Matrix<T, 10, 1>, Options>` (a write through
/// it must keep the quaternion unit). Options (`Eigen::Aligned16`, ...) states the alignment of
/// data, as for any Eigen::Map. See [Groups](docs/groups.md), views over raw memory.
template <class T, int Options>
class Map<rigid::SE23<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<rigid::SE23<T>, Options>, rigid::SE23MutableBase> {
 public:
  /// `Map(T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
  /// Copies an SE23 (owned or a Map) into the mapped memory.
  using Map::MappedCoeffs::operator=;
};

/// A read-only SE23 view over the 10 scalars (qx, qy, qz, qw, vx, vy, vz, px, py, pz): `Map(const
/// T* data)` views the scalars at data (the memory must outlive the Map), `coeffs()` is a read-only
/// `Coeffs` = `Eigen::Map<const Eigen::Matrix<T, 10, 1>, Options>`.
template <class T, int Options>
class Map<const rigid::SE23<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<const rigid::SE23<T>, Options>, rigid::SE23Base> {
 public:
  /// `Map(const T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
};

/// @}

}  // namespace Eigen

namespace rigid::detail {
/// The text form
/// "SE23(qw: .., qx: .., qy: .., qz: .., vx: .., vy: .., vz: .., px: .., py: .., pz: ..)"
/// (see detail/io.hpp): the quaternion validated as SO3's, velocity and position finite.
template <class T>
struct text_form<SE23<T>> {
  using Scalar = T;
  static constexpr const char* name = "SE23";
  static constexpr std::array<const char*, 10> labels{"qw", "qx", "qy", "qz", "vx",
                                                      "vy", "vz", "px", "py", "pz"};
  template <class X>
  static std::array<T, 10> values(const X& g) {
    return group_text_fields<10, true>(g);
  }
  static std::optional<SE23<T>> make(const std::array<T, 10>& v, std::string& why) {
    const auto q = text_unit_quaternion(v[1], v[2], v[3], v[0], "SE23", why);
    if (!q || !text_finite_vector(std::array<T, 3>{v[4], v[5], v[6]}, "SE23", "velocity", why) ||
        !text_finite_vector(std::array<T, 3>{v[7], v[8], v[9]}, "SE23", "position", why))
      return std::nullopt;
    return group_from_text_fields<SE23<T>>(*q, v);
  }
};
}  // namespace rigid::detail
