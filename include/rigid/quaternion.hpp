/// @file
/// rigid::Quaternion — the Hamilton quaternion algebra, for quaternions of any norm.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <ostream>
#include <stdexcept>

#include "rigid/common.hpp"
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/io.hpp"
#include "rigid/detail/math.hpp"

namespace rigid {

/// @addtogroup quaternion
/// @{

template <class T>
class Quaternion;

/// Quaternion over double and over float.
///@{
using Quaterniond = Quaternion<double>;
using Quaternionf = Quaternion<float>;
///@}

/// A quaternion q = w + x i + y j + z k under Hamilton's rule i^2 = j^2 = k^2 = ijk = -1.
/// Any norm is allowed; only `rotate` assumes a unit quaternion. Stored as (x, y, z, w), the
/// memory order of Eigen::Quaternion; the API never takes four bare scalars without naming
/// the order (`from_wxyz`, `from_xyzw`).
template <class T>
class Quaternion {
 public:
  /// The scalar type.
  using Scalar = T;
  /// A 3-vector over T (the vector part, points to rotate).
  using Vector3 = rigid::Vector3<T>;
  /// A 4-vector over T (the coefficients).
  using Vector4 = rigid::Vector4<T>;

  /// The identity 1 + 0i + 0j + 0k.
  Quaternion() noexcept : coeffs_(T(0), T(0), T(0), T(1)) {}

  /// The identity 1.
  static Quaternion identity() noexcept { return Quaternion(); }
  /// w + x i + y j + z k, scalar part first.
  static Quaternion from_wxyz(T w, T x, T y, T z) noexcept { return Quaternion(x, y, z, w); }
  /// w + x i + y j + z k, scalar part last (Eigen's and ROS's memory order).
  static Quaternion from_xyzw(T x, T y, T z, T w) noexcept { return Quaternion(x, y, z, w); }
  /// The pure quaternion (0, v).
  static Quaternion pure(const Vector3& v) noexcept {
    return Quaternion(v.x(), v.y(), v.z(), T(0));
  }
  /// The real quaternion (s, 0).
  static Quaternion real(T s) noexcept { return Quaternion(T(0), T(0), T(0), s); }
  /// From Eigen's quaternion (same Hamilton convention, same coefficients).
  static Quaternion from_eigen(const Eigen::Quaternion<T>& q) noexcept {
    return Quaternion(q.x(), q.y(), q.z(), q.w());
  }
  /// To Eigen's quaternion (same coefficients; Eigen assumes unit norm where it rotates).
  Eigen::Quaternion<T> to_eigen() const noexcept {
    return Eigen::Quaternion<T>(w(), x(), y(), z());
  }

  /// The coefficients by name: w is the scalar (real) part, (x, y, z) the vector part. The
  /// mutable forms write the coefficient.
  ///@{
  T w() const noexcept { return coeffs_[3]; }
  T x() const noexcept { return coeffs_[0]; }
  T y() const noexcept { return coeffs_[1]; }
  T z() const noexcept { return coeffs_[2]; }
  T& w() noexcept { return coeffs_[3]; }
  T& x() noexcept { return coeffs_[0]; }
  T& y() noexcept { return coeffs_[1]; }
  T& z() noexcept { return coeffs_[2]; }
  ///@}
  /// The vector (imaginary) part (x, y, z).
  Vector3 vec() const noexcept { return coeffs_.template head<3>(); }
  /// The coefficients as (w, x, y, z).
  Vector4 wxyz() const noexcept { return Vector4(w(), x(), y(), z()); }
  /// The coefficients as (x, y, z, w), the storage order.
  const Vector4& xyzw() const noexcept { return coeffs_; }
  /// Pointer to the 4 coefficients in memory order (x, y, z, w).
  ///@{
  const T* data() const noexcept { return coeffs_.data(); }
  T* data() noexcept { return coeffs_.data(); }
  ///@}

  /// The sum p + q, coefficient-wise.
  Quaternion operator+(const Quaternion& o) const noexcept {
    return Quaternion(coeffs_ + o.coeffs_);
  }
  /// The difference p - q, coefficient-wise.
  Quaternion operator-(const Quaternion& o) const noexcept {
    return Quaternion(coeffs_ - o.coeffs_);
  }
  /// The negation -q (for a unit quaternion, the same rotation).
  Quaternion operator-() const noexcept { return Quaternion(Vector4(-coeffs_)); }
  /// The product q s with the real scalar s, coefficient-wise.
  Quaternion operator*(T s) const noexcept { return Quaternion(Vector4(coeffs_ * s)); }
  /// The quotient q / s by the real scalar s, coefficient-wise.
  Quaternion operator/(T s) const noexcept { return Quaternion(Vector4(coeffs_ / s)); }
  /// The product s q with the real scalar s (real scalars commute with every quaternion).
  friend Quaternion operator*(T s, const Quaternion& q) noexcept { return q * s; }

  /// Hamilton product (p0, p)(q0, q) = (p0 q0 - p.q, p0 q + q0 p + p x q). Not commutative.
  Quaternion operator*(const Quaternion& q) const noexcept {
    return Quaternion(w() * q.x() + x() * q.w() + y() * q.z() - z() * q.y(),
                      w() * q.y() - x() * q.z() + y() * q.w() + z() * q.x(),
                      w() * q.z() + x() * q.y() - y() * q.x() + z() * q.w(),
                      w() * q.w() - x() * q.x() - y() * q.y() - z() * q.z());
  }
  /// p = p q (the Hamilton product, q on the right).
  Quaternion& operator*=(const Quaternion& q) noexcept { return *this = *this * q; }
  /// p = p + q.
  Quaternion& operator+=(const Quaternion& q) noexcept {
    coeffs_ += q.coeffs_;
    return *this;
  }
  /// p = p - q.
  Quaternion& operator-=(const Quaternion& q) noexcept {
    coeffs_ -= q.coeffs_;
    return *this;
  }

  /// Conjugate q* = (w, -v); for unit q it is the inverse rotation.
  Quaternion conjugate() const noexcept { return Quaternion(-x(), -y(), -z(), w()); }
  /// Squared norm w^2 + x^2 + y^2 + z^2 (may over- or underflow for extreme components).
  T squared_norm() const noexcept { return coeffs_.squaredNorm(); }
  /// Norm |q|, computed without overflow or underflow.
  T norm() const noexcept { return detail::stable_norm4(w(), x(), y(), z()); }
  /// Euclidean inner product of the coefficient 4-vectors.
  T dot(const Quaternion& o) const noexcept { return coeffs_.dot(o.coeffs_); }

  /// Multiplicative inverse q* / |q|^2. Throws std::domain_error for a zero or non-finite q.
  Quaternion inverse() const {
    const T n = checked_norm("inverse");
    // Divide twice by |q| so that |q|^2 cannot overflow or underflow.
    return Quaternion(Vector4(conjugate().coeffs_ / n / n));
  }

  /// q / |q|. Throws std::domain_error for a zero or non-finite q. Scaled internally, so
  /// components near 1e300 or 1e-300 normalise correctly.
  Quaternion normalized() const {
    const T n = checked_norm("normalized");
    return Quaternion(Vector4(coeffs_ / n));
  }

  /// Exponential of a general quaternion: exp(w + v) = e^w (cos|v|, sin|v| v/|v|).
  Quaternion exp() const {
    using std::exp;
    T cw, s;
    detail::unit_exp_coefficients(vec().squaredNorm(), cw, s, x(), y(), z());
    const T ew = exp(w());
    return Quaternion(Vector4(ew * s * x(), ew * s * y(), ew * s * z(), ew * cw));
  }

  /// Principal logarithm: log q = (ln|q|, atan2(|v|, w) v/|v|), with |imaginary part| in
  /// [0, pi]. For a negative real q the imaginary part is (pi, 0, 0), a choice (every unit
  /// vector times pi is a logarithm there). Throws std::domain_error for zero or non-finite q.
  Quaternion log() const {
    using std::atan2;
    using std::log;
    const T n = checked_norm("log");
    const T vn = detail::stable_norm3(x(), y(), z());
    if (!(vn > T(0))) return Quaternion(w() < T(0) ? pi<T>() : T(0), T(0), T(0), log(n));
    // atan2(|v|, w)/|v| is accurate for every |v| > 0 that stable_norm3 can represent.
    const T c = atan2(vn, w()) / vn;
    return Quaternion(c * x(), c * y(), c * z(), log(n));
  }

  /// The one representative of +-q (q and -q are the same rotation): w > 0, and at w = 0 the
  /// first non-zero of x, y, z positive (detail::canonical_sign, the rule of log() and
  /// axis_angle(), and of SciPy's as_quat(canonical=True)).
  Quaternion canonical() const noexcept {
    return detail::canonical_sign(x(), y(), z(), w()) < T(0) ? -*this : *this;
  }

  /// Rotates v by the unit quaternion q: v' = q v q* (active rotation). Precondition: |q| = 1
  /// (a non-unit q scales by |q|^2). Uses v + 2w (u x v) + 2 u x (u x v), 15 multiplications.
  /// Optional Jacobians (see OptionalJacobian; the result is the same with or without them):
  /// - J_tangent (3x3) w.r.t. the SO3 tangent d of a right perturbation q (x) exp(d),
  ///   exp(d) = (cos(|d|/2), sin(|d|/2) d/|d|): -R hat(v); assumes |q| = 1.
  /// - J_v (3x3): R = I + 2w hat(u) + 2 hat(u)^2, the formula's matrix (the rotation for |q| = 1).
  /// - J_coeffs (3x4, columns in the stored order x, y, z, w): the derivative of the formula
  ///   as written, [-2w hat(v) + 2((u.v) I + u v^T - 2 v u^T) | 2 u x v], for any q. At a unit q
  ///   it is the derivative of the rotation along the unit sphere (dq.q = 0), what a Ceres-style
  ///   4-parameter problem with a unit-quaternion manifold needs (its plus stays on the sphere);
  ///   along q itself (a change of norm) the formula moves by 2 (R v - v), not by 0.
  template <class Derived>
  Vector3 rotate(const Eigen::MatrixBase<Derived>& v, OptionalJacobian<T, 3, 3> J_tangent = {},
                 OptionalJacobian<T, 3, 3> J_v = {},
                 OptionalJacobian<T, 3, 4> J_coeffs = {}) const noexcept {
    const Vector3 u = vec();
    const Vector3 t = T(2) * u.cross(v);
    const Vector3 out = v + w() * t + u.cross(t);
    if (J_tangent || J_v) {
      const T x2 = T(2) * x(), y2 = T(2) * y(), z2 = T(2) * z();
      const T d = T(1) - (x2 * x() + y2 * y() + z2 * z());
      const T wx = w() * x2, wy = w() * y2, wz = w() * z2;
      Eigen::Matrix<T, 3, 3> r;
      r << d + x2 * x(), x2 * y() - wz, x2 * z() + wy,  //
          x2 * y() + wz, d + y2 * y(), y2 * z() - wx,   //
          x2 * z() - wy, y2 * z() + wx, d + z2 * z();
      if (J_tangent) {
        // -R hat(v) e_i = -(R v) x (R e_i).
        auto j = *J_tangent;
        j.col(0) = r.col(0).cross(out);
        j.col(1) = r.col(1).cross(out);
        j.col(2) = r.col(2).cross(out);
      }
      if (J_v) *J_v = r;
    }
    if (J_coeffs) {
      const Vector3 vv = v;
      const T uv = u.dot(vv);
      auto j = *J_coeffs;
      // -2w hat(v) + 2 (u.v) I + 2 u v^T - 4 v u^T.
      j.template leftCols<3>() = T(2) * (u * vv.transpose()) - T(4) * (vv * u.transpose());
      j(0, 0) += T(2) * uv, j(1, 1) += T(2) * uv, j(2, 2) += T(2) * uv;
      const T w2 = T(2) * w();
      j(0, 1) += w2 * vv(2), j(0, 2) -= w2 * vv(1);
      j(1, 0) -= w2 * vv(2), j(1, 2) += w2 * vv(0);
      j(2, 0) += w2 * vv(1), j(2, 1) -= w2 * vv(0);
      j.col(3) = t;
    }
    return out;
  }

  /// True when |a - b| <= tol max(|a|, |b|) on the coefficients (no sign folding: use
  /// SO3::is_approx to compare rotations).
  bool is_approx(const Quaternion& o, T tol = default_approx_tolerance<T>()) const noexcept {
    return coeffs_.isApprox(o.coeffs_, tol);
  }

  /// Casts the coefficients to scalar U.
  template <class U>
  Quaternion<U> cast() const noexcept {
    return Quaternion<U>::from_xyzw(U(x()), U(y()), U(z()), U(w()));
  }

  /// Spherical linear interpolation from a (t = 0) to b (t = 1) along the shorter arc
  /// (b is replaced by -b when a.b < 0), for unit quaternions. Computed as a (a* b)^t with an
  /// accurate half-angle, so it stays exact as a -> b where the sin(theta) form divides 0/0.
  friend Quaternion slerp(const Quaternion& a, const Quaternion& b, T t) noexcept {
    using std::atan2;
    using std::cos;
    using std::sin;
    using std::sqrt;
    Quaternion d = a.conjugate() * b;
    if (d.w() < T(0)) d = -d;
    const T n2 = d.vec().squaredNorm();
    // d = (cos h, sin h u); d^t = (cos th, sin th u). sin(th)/sin(h) -> t as h -> 0.
    T s;
    T cw;
    if (n2 < epsilon<T>()) {
      s = t * (T(1) + (T(1) - t * t) * n2 / T(6));
      cw = T(1) - t * t * n2 / T(2);
    } else {
      const T n = sqrt(n2);
      const T h = atan2(n, d.w());
      s = sin(t * h) / n;
      cw = cos(t * h);
    }
    return a * Quaternion(s * d.x(), s * d.y(), s * d.z(), cw);
  }

  /// Prints "Quaternion(w: .., x: .., y: .., z: ..)" with the stream's precision; at
  /// std::numeric_limits<T>::max_digits10 digits rigid::from_string reads back the same bits
  /// (rigid/io.hpp).
  friend std::ostream& operator<<(std::ostream& os, const Quaternion& q) {
    return detail::write_text(os, q);
  }

 private:
  Quaternion(T x, T y, T z, T w) noexcept : coeffs_(x, y, z, w) {}
  explicit Quaternion(const Vector4& c) noexcept : coeffs_(c) {}

  T checked_norm(const char* what) const {
    using std::isfinite;
    const T n = norm();
    if (!(n > T(0)) || !isfinite(n))
      RIGID_THROW(std::domain_error, std::string("rigid::Quaternion::") + what +
                                         ": the quaternion must be non-zero and finite");
    return n;
  }

  Vector4 coeffs_;  // (x, y, z, w)
};

/// @}

}  // namespace rigid

namespace rigid::detail {
/// The text form "Quaternion(w: .., x: .., y: .., z: ..)" (see detail/io.hpp): any values, as
/// Quaternion::from_wxyz takes.
template <class T>
struct text_form<Quaternion<T>> {
  using Scalar = T;
  static constexpr const char* name = "Quaternion";
  static constexpr std::array<const char*, 4> labels{"w", "x", "y", "z"};
  static std::array<T, 4> values(const Quaternion<T>& q) { return {q.w(), q.x(), q.y(), q.z()}; }
  static std::optional<Quaternion<T>> make(const std::array<T, 4>& v, std::string&) {
    return Quaternion<T>::from_wxyz(v[0], v[1], v[2], v[3]);
  }
};
}  // namespace rigid::detail
