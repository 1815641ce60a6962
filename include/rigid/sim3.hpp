/// @file
/// rigid::Sim3 — similarities of 3-space p -> s R p + t, stored as a unit quaternion, a
/// translation and the scale.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "rigid/common.hpp"
#include "rigid/detail/errors.hpp"
#include "rigid/detail/formulas/sim3.hpp"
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
class Sim3;

/// Similarities in double and float.
///@{
using Sim3d = Sim3<double>;
using Sim3f = Sim3<float>;
///@}

namespace detail {
template <class T>
struct traits<Sim3<T>> {
  using Scalar = T;
};
}  // namespace detail

/// Storage-agnostic similarity operations shared by Sim3<T>, Eigen::Map<Sim3<T>> and
/// Eigen::Map<const Sim3<T>>. Derived provides `coeffs()`: 9 scalars, the unit quaternion
/// (x, y, z, w) of the rotation R, the translation t (x, y, z), the scale s > 0 and its
/// logarithm sigma = log s.
/// S = (R, t, s) maps a point p to s R p + t; homogeneous form [[s R, t], [0, 1]]. Tangent
/// xi = (v, w, sigma) (linear part first, then the rotation vector, then sigma = log s), with
/// hat(xi) = [[hat(w) + sigma I, v], [0, 0]].
template <class Derived>
class Sim3Base : public detail::LieGroupOps<Derived, Sim3<typename detail::traits<Derived>::Scalar>,
                                            typename detail::traits<Derived>::Scalar, 7> {
 public:
  /// The scalar type (float, double, an autodiff scalar).
  using Scalar = typename detail::traits<Derived>::Scalar;
  /// Short for Scalar.
  using T = Scalar;
  /// A 3-vector over T (points, translations, rotation vectors).
  using Vector3 = rigid::Vector3<T>;
  /// A 4-vector over T (homogeneous points).
  using Vector4 = rigid::Vector4<T>;
  /// A 3x3 matrix over T (rotation matrices, s R).
  using Matrix3 = rigid::Matrix3<T>;
  /// A 4x4 matrix over T: the homogeneous form [[s R, t], [0, 1]].
  using Matrix4 = rigid::Matrix4<T>;
  /// The tangent (v, w, sigma): linear part, rotation vector, log-scale.
  using Tangent = Eigen::Matrix<T, 7, 1>;
  /// A 7x7 matrix over T: adjoints and Jacobians on the tangent (v, w, sigma).
  using Matrix7 = Eigen::Matrix<T, 7, 7>;
  /// The owning type Sim3<T> that every operation returns (also for a Map).
  using Plain = Sim3<T>;
  /// Degrees of freedom: the tangent dimension (v, w, sigma).
  static constexpr int DoF = 7;
  /// Number of stored scalars: quaternion (x, y, z, w), translation (x, y, z), s, sigma.
  static constexpr int num_parameters = 9;

  /// The 9 stored scalars: quaternion (x, y, z, w), translation (x, y, z), s, log s.
  decltype(auto) coeffs() const noexcept { return derived().coeffs(); }
  /// Pointer to the 9 stored scalars in memory order (qx, qy, qz, qw, tx, ty, tz, s, sigma).
  const T* data() const noexcept { return coeffs().data(); }
  /// Prints "Sim3(qw: .., qx: .., qy: .., qz: .., tx: .., ty: .., tz: .., s: .., sigma: ..)",
  /// the stored quaternion of R, t, and both the scale s and its logarithm sigma (each is
  /// stored, and exp(sigma) need not give the bits of s), with the stream's precision; at
  /// std::numeric_limits<T>::max_digits10 digits rigid::from_string reads back the same bits
  /// (rigid/io.hpp).
  friend std::ostream& operator<<(std::ostream& os, const Sim3Base& g) {
    return detail::write_text(os, g.derived());
  }

  /// The rotation R: a read-only view into the storage.
  Eigen::Map<const SO3<T>> rotation() const noexcept { return Eigen::Map<const SO3<T>>(data()); }
  /// The translation t: a read-only view into the storage.
  Eigen::Map<const Vector3> translation() const noexcept {
    return Eigen::Map<const Vector3>(data() + 4);
  }
  /// The scale s > 0.
  T scale() const noexcept { return data()[7]; }
  /// The log-scale sigma = log s, stored: accurate to its last digit however close s is to 1.
  T log_scale() const noexcept { return data()[8]; }
  /// The rotation's unit quaternion (w may be negative).
  Quaternion<T> quaternion() const noexcept { return rotation().quaternion(); }

  /// The homogeneous matrix [[s R, t], [0, 0, 0, 1]].
  Matrix4 matrix() const noexcept {
    Matrix4 m;
    m.template topLeftCorner<3, 3>() = scale() * rotation().matrix();
    m.template topRightCorner<3, 1>() = translation();
    m.row(3) << T(0), T(0), T(0), T(1);
    return m;
  }

  /// Logarithm: xi = (v, w, sigma) with exp(xi) = S and |w| in [0, pi]: w = log(R) (SO3::log,
  /// with its axis sign at exactly pi), sigma = log(s) and v = (x I + y W + z W^2) t, the
  /// inverse of exp's translation map (detail::sim3_log_coefficients: no division by |w| or
  /// sigma, accurate as both go to 0). J = J_r(xi)^-1 (d log(S exp(tau))/d tau at 0).
  Tangent log(OptionalJacobian<T, 7, 7> J = {}) const noexcept {
    const Vector3 w = rotation().log();
    const T sigma = log_scale();
    T a, b, c, x, y, z;
    detail::sim3_exp_coefficients(sigma, w.squaredNorm(), a, b, c);
    detail::sim3_log_coefficients(a, b, c, w.squaredNorm(), x, y, z);
    Tangent xi;
    xi.template head<3>() = detail::scaled_rotation_form_apply(w, Vector3(translation()), x, y, z);
    xi.template segment<3>(3) = w;
    xi(6) = sigma;
    if (J) *J = Plain::right_jacobian_inverse(xi);
    return xi;
  }

  /// The inverse S^-1 = (R^T, -R^T t / s, 1/s) (log-scale -sigma). J = -Ad_S.
  Plain inverse(OptionalJacobian<T, 7, 7> J = {}) const noexcept {
    const T* d = data();
    const T si = T(1) / d[7];
    T t0, t1, t2;
    detail::pose_apply<T>(-d[0], -d[1], -d[2], d[3], -si * d[4], -si * d[5], -si * d[6], T(0), T(0),
                          T(0), t0, t1, t2);
    if (J) *J = -adjoint();
    return Plain(-d[0], -d[1], -d[2], d[3], t0, t1, t2, si, -d[8]);
  }

  /// Composition S_ac = S_ab * S_bc = (R_ab R_bc, s_ab R_ab t_bc + t_ab, s_ab s_bc) (apply S_bc
  /// first), the log-scales added; the rotation is SO3's product (unit norm kept by its Newton
  /// step).
  template <class Other>
  Plain operator*(const Sim3Base<Other>& o) const noexcept {
    const T* a = data();
    const T* b = o.data();
    T x, y, z, w;
    detail::quat_product<T>(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], x, y, z, w);
    T t0, t1, t2;
    detail::pose_apply<T>(a[0], a[1], a[2], a[3], a[7] * b[4], a[7] * b[5], a[7] * b[6], a[4], a[5],
                          a[6], t0, t1, t2);
    return Plain(x, y, z, w, t0, t1, t2, a[7] * b[7], a[8] + b[8]);
  }

  /// Transforms a point: s R p + t.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 3 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector3 operator*(const Eigen::MatrixBase<OtherDerived>& p) const noexcept {
    const T* d = data();
    Vector3 r;
    detail::pose_apply<T>(d[0], d[1], d[2], d[3], d[7] * p(0), d[7] * p(1), d[7] * p(2), d[4], d[5],
                          d[6], r(0), r(1), r(2));
    return r;
  }

  /// Transforms homogeneous coordinates (x, h): (s R x + h t, h). A point is (p, 1), a free
  /// vector (u, 0).
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 4 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector4 operator*(const Eigen::MatrixBase<OtherDerived>& x) const noexcept {
    const T* d = data();
    const T h = x(3);
    Vector3 r;
    detail::pose_apply<T>(d[0], d[1], d[2], d[3], d[7] * x(0), d[7] * x(1), d[7] * x(2), h * d[4],
                          h * d[5], h * d[6], r(0), r(1), r(2));
    return Vector4(r(0), r(1), r(2), h);
  }

  /// Transforms a point, s R p + t (the same value as `*this * p`). J_this (3x7, tau =
  /// (v, w, sigma)) = [s R, -s R hat(p), s R p], since S exp(tau) p = s R (p + v + w x p +
  /// sigma p) + t to first order; J_point = s R.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 3 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector3 act(const Eigen::MatrixBase<OtherDerived>& p, OptionalJacobian<T, 3, 7> J_this = {},
              OptionalJacobian<T, 3, 3> J_point = {}) const noexcept {
    const Vector3 r = *this * p;
    if (J_this || J_point) {
      const Matrix3 m = scale() * rotation().matrix();
      const Vector3 q = p;
      if (J_this) {
        auto j = *J_this;
        j.template leftCols<3>() = m;
        j.template block<3, 3>(0, 3) = m * hat(Vector3(-q));
        j.col(6) = m * q;
      }
      if (J_point) *J_point = m;
    }
    return r;
  }

  /// Transforms a free vector (a difference of points): s R u. The translation does not act.
  template <class OtherDerived>
  Vector3 transform_vector(const Eigen::MatrixBase<OtherDerived>& u) const noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "transform_vector takes a 3-vector");
    return scale() * (rotation() * u);
  }

  /// Adjoint matrix for the tangent order (v, w, sigma):
  /// Ad_S = [[s R, hat(t) R, -t], [0, R, 0], [0, 0, 1]], so that S exp(xi) S^-1 = exp(Ad_S xi).
  Matrix7 adjoint() const noexcept {
    const Matrix3 r = rotation().matrix();
    const Vector3 t = translation();
    Matrix7 m = Matrix7::Zero();
    m.template block<3, 3>(0, 0) = scale() * r;
    m.template block<3, 3>(0, 3) = hat(t) * r;
    m.template block<3, 1>(0, 6) = -t;
    m.template block<3, 3>(3, 3) = r;
    m(6, 6) = T(1);
    return m;
  }

  /// The same similarity with scalar U.
  template <class U>
  Sim3<U> cast() const noexcept {
    return Sim3<U>(Eigen::Matrix<U, 9, 1>(coeffs().template cast<U>()));
  }

  /// True when the rotations agree as SO3::is_approx(tol) does, the translations within
  /// tol max(1, |t_a|, |t_b|) and the scales within tol max(s_a, s_b).
  template <class Other>
  bool is_approx(const Sim3Base<Other>& o, T tol = default_approx_tolerance<T>()) const noexcept {
    using std::abs;
    if (!rotation().is_approx(o.rotation(), tol)) return false;
    const Vector3 ta = translation();
    const Vector3 tb = o.translation();
    T scale2 = T(1);
    if (ta.squaredNorm() > scale2) scale2 = ta.squaredNorm();
    if (tb.squaredNorm() > scale2) scale2 = tb.squaredNorm();
    const T smax = scale() > o.scale() ? scale() : o.scale();
    return (ta - tb).squaredNorm() <= tol * tol * scale2 && abs(scale() - o.scale()) <= tol * smax;
  }

 protected:
  /// This object as its storage type Derived (the CRTP downcast).
  const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }
};

/// Operations that write to the storage (Sim3<T> and Eigen::Map<Sim3<T>>, not the const Map).
template <class Derived>
class Sim3MutableBase : public Sim3Base<Derived> {
 public:
  using typename Sim3Base<Derived>::T;
  using typename Sim3Base<Derived>::Vector3;
  using Sim3Base<Derived>::data;
  using Sim3Base<Derived>::rotation;
  using Sim3Base<Derived>::translation;

  /// Mutable pointer to the 9 stored scalars; writes must keep the quaternion unit and
  /// s = exp(sigma).
  T* data() noexcept { return mut().coeffs().data(); }
  /// The rotation as a writable view into the storage.
  Eigen::Map<SO3<T>> rotation() noexcept { return Eigen::Map<SO3<T>>(data()); }
  /// The translation as a writable view into the storage.
  Eigen::Map<Vector3> translation() noexcept { return Eigen::Map<Vector3>(data() + 4); }

  /// In-place composition *this = *this * o (o may alias *this).
  template <class Other>
  Derived& operator*=(const Sim3Base<Other>& o) noexcept {
    const Sim3<T> r = *this * o;
    mut().coeffs() = r.coeffs();
    return mut();
  }

 private:
  Derived& mut() noexcept { return static_cast<Derived&>(*this); }
};

/// A similarity of 3-space (an element of Sim(3)): S = (R, t, s), p -> s R p + t, s > 0,
/// homogeneous [[s R, t], [0, 1]]. Stored as 9 scalars: the unit quaternion (x, y, z, w) of R,
/// t, s, and sigma = log s (`data()`). A unit quaternion keeps SO3's accuracy and API for the
/// rotation (Sophus's non-unit quaternion of squared norm s mixes the scale into it). s is
/// stored as it acts, so that a point or a product costs no exp; sigma is stored beside it
/// because s = 1 + sigma rounds a small sigma away (a scale 1e-12 from 1 keeps only 4 digits
/// of sigma in s, 1e-17 none), and log must return the sigma that exp was given. Products
/// multiply the scales and add the log-scales; each is then within a few ulp of the other's
/// exp or log. Tangent xi = (v, w, sigma).
template <class T>
class Sim3 : public Sim3MutableBase<Sim3<T>> {
 public:
  /// The scalar type.
  using Scalar = T;
  /// A 3-vector over T (points, translations).
  using Vector3 = rigid::Vector3<T>;
  /// A 3x3 matrix over T.
  using Matrix3 = rigid::Matrix3<T>;
  /// A 4x4 matrix over T: the homogeneous form [[s R, t], [0, 1]].
  using Matrix4 = rigid::Matrix4<T>;
  /// The tangent (v, w, sigma).
  using Tangent = Eigen::Matrix<T, 7, 1>;
  /// A 7x7 matrix over T: adjoints and Jacobians.
  using Matrix7 = Eigen::Matrix<T, 7, 7>;
  /// The storage: 9 scalars (qx, qy, qz, qw, tx, ty, tz, s, sigma).
  using Coeffs = Eigen::Matrix<T, 9, 1>;

  /// The identity similarity.
  Sim3() noexcept : data_{T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1), T(0)} {}
  /// Copies any Sim3 (including a Map).
  template <class Other>
  Sim3(const Sim3Base<Other>& o) noexcept {  // NOLINT: implicit by design
    set(o.coeffs());
  }
  /// The similarity (R, t, s): p -> s R p + t, sigma = log s. Precondition: s > 0
  /// (from_matrix validates).
  template <class OtherRotation, class OtherDerived>
  Sim3(const SO3Base<OtherRotation>& r, const Eigen::MatrixBase<OtherDerived>& t, T s) noexcept {
    using std::log;
    set_parts(r, t, s, log(s));
  }
  /// The similarity (R, t, exp(sigma)) from the log-scale sigma, which is kept exactly.
  template <class OtherRotation, class OtherDerived>
  static Sim3 from_log_scale(const SO3Base<OtherRotation>& r,
                             const Eigen::MatrixBase<OtherDerived>& t, T sigma) noexcept {
    using std::exp;
    Sim3 x;
    x.set_parts(r, t, exp(sigma), sigma);
    return x;
  }
  /// The rigid motion (R, t) as the similarity (R, t, 1): the embedding SE3 -> Sim3, a group
  /// homomorphism (exp((v, w)) maps to exp((v, w, 0))).
  template <class Other>
  explicit Sim3(const SE3Base<Other>& pose) noexcept {
    set_parts(pose.rotation(), pose.translation(), T(1), T(0));
  }

  /// The identity similarity.
  static Sim3 identity() noexcept { return Sim3(); }

  /// hat(xi) = [[hat(w) + sigma I, v], [0, 0]] (4x4) for xi = (v, w, sigma). A member, not a
  /// free function: a free vee of a 4x4 matrix is se(3)'s.
  template <class OtherDerived>
  static Matrix4 hat(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 7 && OtherDerived::ColsAtCompileTime == 1,
                  "hat takes a 7-vector");
    Matrix4 m;
    m << xi(6), -xi(5), xi(4), xi(0),  //
        xi(5), xi(6), -xi(3), xi(1),   //
        -xi(4), xi(3), xi(6), xi(2),   //
        T(0), T(0), T(0), T(0);
    return m;
  }
  /// vee(M) = (v, w, sigma) for M = [[A, v], [., .]]: v the top of the last column, w =
  /// vee(A) (the skew-symmetric part), sigma the mean of A's diagonal (written as
  /// a00 + ((a11 - a00) + (a22 - a00))/3, exact on hat's output). The bottom row is ignored.
  template <class OtherDerived>
  static Tangent vee(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 4 && OtherDerived::ColsAtCompileTime == 4,
                  "vee takes a 4x4 matrix");
    Tangent xi;
    xi.template head<3>() = m.template topRightCorner<3, 1>();
    xi.template segment<3>(3) = rigid::vee(Matrix3(m.template topLeftCorner<3, 3>()));
    xi(6) = m(0, 0) + ((m(1, 1) - m(0, 0)) + (m(2, 2) - m(0, 0))) / T(3);
    return xi;
  }
  /// The small adjoint ad(xi) = [[hat(w) + sigma I, hat(v), -v], [0, hat(w), 0], [0, 0, 0]]
  /// (7x7): ad(xi) eta = vee([hat(xi), hat(eta)]) and exp(ad(xi)) = Ad_exp(xi).
  template <class OtherDerived>
  static Matrix7 ad(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 7 && OtherDerived::ColsAtCompileTime == 1,
                  "ad takes a 7-vector");
    const Vector3 v = xi.template head<3>();
    const Matrix3 hw = rigid::hat(Vector3(xi.template segment<3>(3)));
    Matrix7 m = Matrix7::Zero();
    m.template block<3, 3>(0, 0) = hw + xi(6) * Matrix3::Identity();
    m.template block<3, 3>(0, 3) = rigid::hat(v);
    m.template block<3, 1>(0, 6) = -v;
    m.template block<3, 3>(3, 3) = hw;
    return m;
  }

  /// exp(xi) for xi = (v, w, sigma), the matrix exponential of hat(xi):
  /// (exp(w), (A W + B W^2 + C I) v, e^sigma) with Eade's coefficients (see
  /// detail::sim3_exp_coefficients: series in sigma and |w|^2 where the closed forms cancel,
  /// so that scale and angle going to 0 separately or together cost no digit).
  /// J = J_r(xi) = phi(-ad(xi)), phi(x) = (e^x - 1)/x.
  template <class OtherDerived>
  static Sim3 exp(const Eigen::MatrixBase<OtherDerived>& xi,
                  OptionalJacobian<T, 7, 7> J = {}) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 7 && OtherDerived::ColsAtCompileTime == 1,
                  "exp takes a 7-vector");
    const Tangent x = xi;
    const Vector3 v = x.template head<3>();
    const Vector3 w = x.template segment<3>(3);
    const T sigma = x(6);
    T a, b, c;
    detail::sim3_exp_coefficients(sigma, w.squaredNorm(), a, b, c);
    if (J) *J = right_jacobian(x);
    return from_log_scale(SO3<T>::exp(w), detail::scaled_rotation_form_apply(w, v, c, a, b), sigma);
  }

  /// From a 4x4 homogeneous matrix [[s R, t], [0, 0, 0, 1]]. Throws std::invalid_argument,
  /// naming the failed test, unless every entry is finite, the bottom row is (0, 0, 0, 1)
  /// within tol, the upper-left block M has det M > 0 (a positive scale, no reflection), and
  /// M / s with s = |M|_F / sqrt(3) passes SO3::from_matrix(R, tol). Default tol: sqrt(eps).
  template <class OtherDerived>
  static Sim3 from_matrix(const Eigen::MatrixBase<OtherDerived>& m,
                          T tol = default_tolerance<T>()) {
    static_assert(OtherDerived::RowsAtCompileTime == 4 && OtherDerived::ColsAtCompileTime == 4,
                  "from_matrix takes a 4x4 matrix");
    const Matrix4 a = m;
    if (!is_valid_similarity(a, tol)) throw_invalid_similarity(a, tol);
    return from_matrix_unchecked(a);
  }
  /// As from_matrix without exceptions: the similarity, or an empty optional when the matrix
  /// fails a test of from_matrix.
  template <class OtherDerived>
  static std::optional<Sim3> try_from_matrix(const Eigen::MatrixBase<OtherDerived>& m,
                                             T tol = default_tolerance<T>()) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 4 && OtherDerived::ColsAtCompileTime == 4,
                  "try_from_matrix takes a 4x4 matrix");
    const Matrix4 a = m;
    if (!is_valid_similarity(a, tol)) return std::nullopt;
    return from_matrix_unchecked(a);
  }
  /// From a homogeneous matrix assumed valid (not checked): s = |M|_F / sqrt(3), R from M / s.
  template <class OtherDerived>
  static Sim3 from_matrix_unchecked(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    const Matrix3 b = m.template topLeftCorner<3, 3>();
    const T s = block_scale(b);
    return Sim3(SO3<T>::from_matrix_unchecked(Matrix3(b / s)),
                Vector3(m.template topRightCorner<3, 1>()), s);
  }

  /// A random similarity: a uniformly distributed rotation (SO3::random), a translation with
  /// components uniform in [-translation_scale, translation_scale], and log s uniform in
  /// [-log_scale_range, log_scale_range].
  template <class URBG>
  static Sim3 random(URBG& gen, T translation_scale = T(1), T log_scale_range = T(1)) {
    const SE3<T> pose = SE3<T>::random(gen, translation_scale);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double l = u(gen);
    return from_log_scale(pose.rotation(), pose.translation(), T(l) * log_scale_range);
  }

  /// Left Jacobian of exp, exp(xi + d) ~ exp(J_l(xi) d) exp(xi): J_l = phi(ad(xi)),
  /// phi(x) = (e^x - 1)/x = sum x^k/(k+1)!, evaluated by scaling and squaring
  /// (detail::matrix_phi) to a few dozen ulp; its block structure [[P, X, Y], [0, J_l(w), 0],
  /// [0, 0, 1]] has SO3's left Jacobian in the rotation block.
  template <class OtherDerived>
  static Matrix7 left_jacobian(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return detail::matrix_phi<T, 7>(ad(xi));
  }
  /// J_l(xi)^-1, the inverse of left_jacobian (finite for |w| < 2 pi).
  template <class OtherDerived>
  static Matrix7 left_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return left_jacobian(xi).inverse();
  }
  /// Right Jacobian J_r(xi) = J_l(-xi): exp(xi + d) ~ exp(xi) exp(J_r(xi) d).
  template <class OtherDerived>
  static Matrix7 right_jacobian(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return left_jacobian(Tangent(-xi));
  }
  /// J_r(xi)^-1 = J_l(-xi)^-1: log(exp(xi) exp(d)) ~ xi + J_r(xi)^-1 d.
  template <class OtherDerived>
  static Matrix7 right_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return left_jacobian_inverse(Tangent(-xi));
  }

  /// The 9 stored scalars (qx, qy, qz, qw, tx, ty, tz, s, sigma) as a view.
  Eigen::Map<const Coeffs> coeffs() const noexcept { return Eigen::Map<const Coeffs>(data_); }
  /// The 9 stored scalars as a writable view.
  Eigen::Map<Coeffs> coeffs() noexcept { return Eigen::Map<Coeffs>(data_); }

 private:
  template <class>
  friend class Sim3Base;

  explicit Sim3(const Coeffs& c) noexcept { set(c); }
  Sim3(T qx, T qy, T qz, T qw, T tx, T ty, T tz, T s, T sigma) noexcept
      : data_{qx, qy, qz, qw, tx, ty, tz, s, sigma} {}

  template <class OtherDerived>
  void set(const Eigen::MatrixBase<OtherDerived>& c) noexcept {
    for (int i = 0; i < 9; ++i) data_[i] = c[i];
  }

  template <class OtherRotation, class OtherDerived>
  void set_parts(const SO3Base<OtherRotation>& r, const Eigen::MatrixBase<OtherDerived>& t, T s,
                 T sigma) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "the translation is a 3-vector");
    const auto& q = r.coeffs();
    for (int i = 0; i < 4; ++i) data_[i] = q[i];
    for (int i = 0; i < 3; ++i) data_[4 + i] = t(i);
    data_[7] = s;
    data_[8] = sigma;
  }

  /// s = |M|_F / sqrt(3) for M = s R.
  static T block_scale(const Matrix3& b) noexcept {
    using std::sqrt;
    return sqrt(b.squaredNorm() / T(3));
  }

  /// The tests of from_matrix: every entry finite, the bottom row within tol of (0, 0, 0, 1),
  /// det M > 0 and M / s a rotation within tol.
  static bool is_valid_similarity(const Matrix4& a, T tol) noexcept {
    if (!((a.array() * T(0)).sum() == T(0))) return false;
    if (!(detail::homogeneous_bottom_row_error(a) <= tol)) return false;
    const Matrix3 b = a.template topLeftCorner<3, 3>();
    if (!(b.determinant() > T(0))) return false;
    return detail::is_rotation_matrix(Matrix3(b / block_scale(b)), tol);
  }

  /// The error of from_matrix for a matrix that fails is_valid_similarity: names the test.
  [[noreturn]] EIGEN_DONT_INLINE static void throw_invalid_similarity(const Matrix4& a, T tol) {
    if (!a.allFinite())
      RIGID_THROW(std::invalid_argument,
                  "rigid::Sim3::from_matrix: the matrix has a non-finite entry (NaN or inf); "
                  "expected a finite 4x4 similarity [[s R, t], [0, 1]]");
    if (!(detail::homogeneous_bottom_row_error(a) <= tol)) {
      std::ostringstream os;
      os << "rigid::Sim3::from_matrix: the bottom row is (" << a(3, 0) << ", " << a(3, 1) << ", "
         << a(3, 2) << ", " << a(3, 3) << "); expected (0, 0, 0, 1) within " << tol;
      RIGID_THROW(std::invalid_argument, os.str());
    }
    const Matrix3 b = a.template topLeftCorner<3, 3>();
    if (!(b.determinant() > T(0))) {
      std::ostringstream os;
      os << "rigid::Sim3::from_matrix: the upper-left 3x3 block has determinant " << b.determinant()
         << " (a zero or negative scale, or a reflection); expected s R with s > 0 and R a "
            "rotation";
      RIGID_THROW(std::invalid_argument, os.str());
    }
    detail::throw_invalid_rotation_matrix<T>(
        Matrix3(b / block_scale(b)), tol,
        "rigid::Sim3::from_matrix: the upper-left block is not a scaled rotation (shown divided "
        "by its scale |M|/sqrt(3))");
  }

  T data_[9];
};

/// Geodesic interpolation a exp(t log(a^-1 b)): a at t = 0, b at t = 1, the scale moving
/// geometrically. Right Jacobians as for SE3 (detail::interpolate_geodesic).
template <class DerivedA, class DerivedB>
Sim3<typename DerivedA::Scalar> interpolate(
    const Sim3Base<DerivedA>& a, const Sim3Base<DerivedB>& b, typename DerivedA::Scalar t,
    OptionalJacobian<typename DerivedA::Scalar, 7, 7> J_a = {},
    OptionalJacobian<typename DerivedA::Scalar, 7, 7> J_b = {}) noexcept {
  using S = typename DerivedA::Scalar;
  return detail::interpolate_geodesic<Sim3<S>>(a, b, t, J_a, J_b);
}

/// The tangent norm |log(a^-1 b)| = sqrt(|v|^2 + |w|^2 + sigma^2): a left-invariant distance
/// that mixes units (length, radians, log-scale); weight the tangent for a physical metric.
template <class DerivedA, class DerivedB>
typename DerivedA::Scalar distance(const Sim3Base<DerivedA>& a,
                                   const Sim3Base<DerivedB>& b) noexcept {
  return (a.inverse() * b).log().norm();
}

/// @}

}  // namespace rigid

namespace Eigen {

/// @addtogroup lie_groups
/// @{

/// A Sim3 view over 9 scalars (qx, qy, qz, qw, tx, ty, tz, s, sigma) in memory (unit quaternion, s
/// = exp(sigma) > 0); writes through the Map edit that memory. `Map(T* data)` views the scalars at
/// data (the memory must outlive the Map); a copy of the Map is another view of the same memory;
/// assigning any Sim3 (owned, or a Map, const or not) copies the similarity into the mapped memory
/// and never rebinds the view; `coeffs()` is the 9 scalars (qx, qy, qz, qw, tx, ty, tz, s, sigma),
/// a writable `Coeffs` = `Eigen::Map<Eigen::Matrix<T, 9, 1>, Options>` (a write through it must
/// keep the quaternion unit and sigma = log s). Options (`Eigen::Aligned16`, ...) states the
/// alignment of data, as for any Eigen::Map. See [Groups](docs/groups.md), views over raw memory.
template <class T, int Options>
class Map<rigid::Sim3<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<rigid::Sim3<T>, Options>, rigid::Sim3MutableBase> {
 public:
  /// `Map(T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
  /// Copies a Sim3 (owned or a Map) into the mapped memory.
  using Map::MappedCoeffs::operator=;
};

/// A read-only Sim3 view over the 9 scalars (qx, qy, qz, qw, tx, ty, tz, s, sigma): `Map(const T*
/// data)` views the scalars at data (the memory must outlive the Map), `coeffs()` is a read-only
/// `Coeffs` = `Eigen::Map<const Eigen::Matrix<T, 9, 1>, Options>`.
template <class T, int Options>
class Map<const rigid::Sim3<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<const rigid::Sim3<T>, Options>, rigid::Sim3Base> {
 public:
  /// `Map(const T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
};

/// @}

}  // namespace Eigen

namespace rigid::detail {
/// The text form "Sim3(qw: .., qx: .., qy: .., qz: .., tx: .., ty: .., tz: .., s: .., sigma: ..)"
/// (see detail/io.hpp). Both stored scale fields are printed, so that the text reads back bit
/// for bit: s and sigma = log s are each the result of their own arithmetic (products multiply
/// s and add sigma), and exp(sigma) may differ from s in the last bits. On reading, the
/// quaternion is validated as SO3's, t must be finite, s finite and > 0, sigma finite, and
/// |log s - sigma| <= default_tolerance (a relative error of s); both are then kept as written.
template <class T>
struct text_form<Sim3<T>> {
  using Scalar = T;
  static constexpr const char* name = "Sim3";
  static constexpr std::array<const char*, 9> labels{"qw", "qx", "qy", "qz",   "tx",
                                                     "ty", "tz", "s",  "sigma"};
  template <class X>
  static std::array<T, 9> values(const X& g) {
    return group_text_fields<9, true>(g);
  }
  static std::optional<Sim3<T>> make(const std::array<T, 9>& v, std::string& why) {
    using std::abs;
    using std::isfinite;
    using std::log;
    const auto q = text_unit_quaternion(v[1], v[2], v[3], v[0], "Sim3", why);
    if (!q || !text_finite_vector(std::array<T, 3>{v[4], v[5], v[6]}, "Sim3", "translation", why))
      return std::nullopt;
    const T s = v[7], sigma = v[8];
    if (!isfinite(s) || !(s > T(0)) || !isfinite(sigma) ||
        !(abs(log(s) - sigma) <= default_tolerance<T>())) {
      std::ostringstream os;
      os << "rigid::Sim3: ";
      if (!isfinite(s) || !(s > T(0)))
        os << "the scale s is " << s << "; expected a finite s > 0";
      else if (!isfinite(sigma))
        os << "the log-scale sigma is " << sigma << "; expected a finite sigma";
      else
        os << "log s - sigma is " << (log(s) - sigma) << "; expected sigma = log s to within "
           << default_tolerance<T>();
      why = os.str();
      return std::nullopt;
    }
    return group_from_text_fields<Sim3<T>>(*q, v);
  }
};
}  // namespace rigid::detail
