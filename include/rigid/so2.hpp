/// @file
/// rigid::SO2 — rotations of the plane, stored as a unit complex number (cos t, sin t).
#pragma once

#include <Eigen/Core>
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
#include "rigid/detail/map.hpp"
#include "rigid/detail/math.hpp"
#include "rigid/so3.hpp"

namespace rigid {

/// @addtogroup lie_groups
/// @{

template <class T>
class SO2;

/// SO2 over double and over float.
///@{
using SO2d = SO2<double>;
using SO2f = SO2<float>;
///@}

/// Column 2-vector over the scalar T.
template <class T>
using Vector2 = Eigen::Matrix<T, 2, 1>;
/// 2x2 matrix over the scalar T.
template <class T>
using Matrix2 = Eigen::Matrix<T, 2, 2>;

namespace detail {
template <class T>
struct traits<SO2<T>> {
  using Scalar = T;
};

/// The error of a 2x2 matrix as a rotation: e^2 = (|r0|^2 - 1)^2 + (|r1|^2 - 1)^2 + 2 (r0.r1)^2
/// for its columns r0, r1, the squared Frobenius norm of R^T R - I.
template <class T>
T rotation2_error2(T m00, T m10, T m01, T m11) noexcept {
  const T a = m00 * m00 + m10 * m10 - T(1);
  const T b = m01 * m01 + m11 * m11 - T(1);
  const T d = m00 * m01 + m10 * m11;
  return a * a + b * b + T(2) * d * d;
}

/// True when the 2x2 matrix is finite, orthonormal within tol (rotation2_error2 <= tol^2) and
/// not a reflection (det > 0): the test of SO2::from_matrix.
template <class T>
bool is_rotation2(T m00, T m10, T m01, T m11, T tol) noexcept {
  // A NaN or inf entry makes the error NaN or inf, so the comparison fails.
  return rotation2_error2(m00, m10, m01, m11) <= tol * tol && m00 * m11 - m01 * m10 > T(0);
}

/// The message of a 2x2 matrix that fails is_rotation2, for `who`: which test failed and what
/// was expected.
template <class T>
std::string invalid_rotation2_message(T m00, T m10, T m01, T m11, T tol, const std::string& who) {
  using std::isfinite;
  using std::sqrt;
  std::ostringstream os;
  os << who << ": ";
  const T e2 = rotation2_error2(m00, m10, m01, m11);
  if (!(isfinite(m00) && isfinite(m10) && isfinite(m01) && isfinite(m11)))
    os << "the matrix has a non-finite entry (NaN or inf); expected a finite rotation matrix";
  else if (!(e2 <= tol * tol))
    os << "the matrix is not orthonormal: |R^T R - I| = " << sqrt(e2)
       << " (Frobenius) exceeds the tolerance " << tol << "; expected a rotation matrix";
  else
    os << "det R = " << (m00 * m11 - m01 * m10)
       << " (a reflection); expected a rotation with det R = +1";
  return os.str();
}

/// The message of a matrix of the wrong size for `who`, which expects rows x cols.
inline std::string wrong_size_message(const std::string& who, Eigen::Index rows, Eigen::Index cols,
                                      int expected_rows, int expected_cols) {
  std::ostringstream os;
  os << who << ": the matrix is " << rows << "x" << cols << "; expected a " << expected_rows << "x"
     << expected_cols << " matrix";
  return os.str();
}

/// Compile-time check that a matrix argument can be Rows x Cols (a dynamic size is checked at
/// run time by the factory).
template <class Derived, int Rows, int Cols>
inline constexpr bool can_be_size = (Derived::RowsAtCompileTime == Eigen::Dynamic ||
                                     Derived::RowsAtCompileTime == Rows) &&
                                    (Derived::ColsAtCompileTime == Eigen::Dynamic ||
                                     Derived::ColsAtCompileTime == Cols);
}  // namespace detail

/// Storage-agnostic planar-rotation operations shared by SO2<T>, Eigen::Map<SO2<T>> and
/// Eigen::Map<const SO2<T>>. Derived provides `coeffs()`: the unit complex number (c, s) =
/// (cos t, sin t). The tangent is the angle t itself (a scalar, radians, counter-clockwise);
/// exp(t) = [[c, -s], [s, c]]. The group is abelian: every adjoint is 1, and the Jacobians
/// (Sola, Deray & Atchuthan 2018, right convention, 1x1 matrices) are +-1 or 0.
template <class Derived>
class SO2Base {
 public:
  /// The scalar type (float, double, an autodiff scalar).
  using Scalar = typename detail::traits<Derived>::Scalar;
  /// Short for Scalar.
  using T = Scalar;
  /// A 2-vector over T (points and free vectors of the plane).
  using Vector2 = rigid::Vector2<T>;
  /// A 2x2 matrix over T (the rotation matrix [[c, -s], [s, c]]).
  using Matrix2 = rigid::Matrix2<T>;
  /// The tangent: the rotation angle, a plain scalar.
  using Tangent = T;
  /// A 1x1 Jacobian (the derivative with respect to the angle).
  using Jacobian = Eigen::Matrix<T, 1, 1>;
  /// The owning type SO2<T> that every operation returns (also for a Map).
  using Plain = SO2<T>;
  /// Degrees of freedom: the tangent dimension (the angle).
  static constexpr int DoF = 1;
  /// Number of stored scalars: the unit complex number (cos t, sin t).
  static constexpr int num_parameters = 2;

  /// The unit complex number (cos t, sin t) as stored.
  decltype(auto) coeffs() const noexcept { return derived().coeffs(); }
  /// Pointer to the 2 stored scalars in memory order (cos t, sin t).
  const T* data() const noexcept { return coeffs().data(); }
  /// Prints "SO2(c: .., s: ..)", the stored unit complex number (cos t, sin t), with the stream's
  /// precision; at std::numeric_limits<T>::max_digits10 digits rigid::from_string reads back the
  /// same bits (rigid/io.hpp).
  friend std::ostream& operator<<(std::ostream& os, const SO2Base& g) {
    return detail::write_text(os, g.derived());
  }
  /// cos t, the real part of the stored unit complex number.
  T cos_angle() const noexcept { return coeffs()[0]; }
  /// sin t, the imaginary part of the stored unit complex number.
  T sin_angle() const noexcept { return coeffs()[1]; }

  /// The rotation matrix [[c, -s], [s, c]] (active, counter-clockwise by t). J (4x1) =
  /// d vec(R exp(d))/dd at d = 0 = vec(R hat(1)) = (-s, c, -c, -s), vec column-major.
  Matrix2 matrix(OptionalJacobian<T, 4, 1> J = {}) const noexcept {
    const T c = coeffs()[0], s = coeffs()[1];
    Matrix2 r;
    r << c, -s, s, c;
    if (J) {
      auto j = *J;
      j << -s, c, -c, -s;
    }
    return r;
  }

  /// Logarithm: the angle t = atan2(s, c) in (-pi, pi], so exp(log R) = R; the half turn is +pi
  /// whichever the sign of the stored zero. J = J_r^-1 = 1.
  Tangent log(OptionalJacobian<T, 1, 1> J = {}) const noexcept {
    if (J) (*J)(0, 0) = T(1);
    return angle();
  }

  /// The rotation angle in (-pi, pi]: log().
  T angle() const noexcept {
    using std::atan2;
    return detail::so2_angle(T(coeffs()[0]), T(coeffs()[1]),
                             [](const T& y, const T& x) { return T(atan2(y, x)); });
  }

  /// The inverse rotation R^-1 = R^T, the complex conjugate. J = -Ad_R = -1.
  Plain inverse(OptionalJacobian<T, 1, 1> J = {}) const noexcept {
    if (J) (*J)(0, 0) = T(-1);
    return Plain::from_unit_complex_unchecked(coeffs()[0], -coeffs()[1]);
  }

  /// Composition R_ac = R_ab * R_bc: the complex product, followed by one Newton step towards
  /// unit norm (a multiply by (3 - |z|^2)/2, no square root), so long chains stay unit.
  template <class Other>
  Plain operator*(const SO2Base<Other>& o) const noexcept {
    T c, s;
    detail::so2_product(T(coeffs()[0]), T(coeffs()[1]), T(o.coeffs()[0]), T(o.coeffs()[1]), c, s);
    return Plain::from_unit_complex_unchecked(c, s);
  }

  /// Rotates a point (or vector) of the plane: R p.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 2 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector2 operator*(const Eigen::MatrixBase<OtherDerived>& p) const noexcept {
    Vector2 out;
    detail::so2_apply(T(coeffs()[0]), T(coeffs()[1]), T(p(0)), T(p(1)), T(0), T(0), out(0), out(1));
    return out;
  }

  /// Adjoint matrix Ad_R = 1 (the group is abelian).
  Jacobian adjoint() const noexcept { return Jacobian::Identity(); }

  // ------------------------------------------------------------------------------------------
  // Operations with optional Jacobians (Sola et al. 2018, right convention: J = d(f(X (+) d)
  // (-) f(X))/dd at d = 0, X (+) d = X exp(d)); each a 1x1 matrix, or 2x1 for points.
  // ------------------------------------------------------------------------------------------

  /// Composition R Y, the same result as operator*. J_this = Ad_Y^-1 = 1, J_other = 1.
  template <class Other>
  Plain compose(const SO2Base<Other>& o, OptionalJacobian<T, 1, 1> J_this = {},
                OptionalJacobian<T, 1, 1> J_other = {}) const noexcept {
    if (J_this) (*J_this)(0, 0) = T(1);
    if (J_other) (*J_other)(0, 0) = T(1);
    return *this * o;
  }

  /// Rotates a point: R p. J_this (2x1) = R hat(1) p = (-(R p)_y, (R p)_x), J_point = R.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 2 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector2 act(const Eigen::MatrixBase<OtherDerived>& p, OptionalJacobian<T, 2, 1> J_this = {},
              OptionalJacobian<T, 2, 2> J_point = {}) const noexcept {
    const Vector2 out = *this * p;
    if (J_this) {
      auto j = *J_this;
      j(0, 0) = -out(1);
      j(1, 0) = out(0);
    }
    if (J_point) *J_point = matrix();
    return out;
  }

  /// Right plus R (+) t = R exp(t). J_this = Ad_exp(t)^-1 = 1, J_tau = J_r(t) = 1.
  Plain plus(const Tangent& tau, OptionalJacobian<T, 1, 1> J_this = {},
             OptionalJacobian<T, 1, 1> J_tau = {}) const noexcept {
    if (J_this) (*J_this)(0, 0) = T(1);
    if (J_tau) (*J_tau)(0, 0) = T(1);
    return *this * Plain::exp(tau);
  }

  /// Right minus this (-) X = log(X^-1 this), in (-pi, pi]. J_this = 1, J_other = -1.
  template <class Other>
  Tangent minus(const SO2Base<Other>& x, OptionalJacobian<T, 1, 1> J_this = {},
                OptionalJacobian<T, 1, 1> J_other = {}) const noexcept {
    if (J_this) (*J_this)(0, 0) = T(1);
    if (J_other) (*J_other)(0, 0) = T(-1);
    return (x.inverse() * *this).log();
  }

  /// this^-1 Y. J_this = -Ad_Z^-1 = -1, J_other = 1.
  template <class Other>
  Plain between(const SO2Base<Other>& y, OptionalJacobian<T, 1, 1> J_this = {},
                OptionalJacobian<T, 1, 1> J_other = {}) const noexcept {
    if (J_this) (*J_this)(0, 0) = T(-1);
    if (J_other) (*J_other)(0, 0) = T(1);
    return inverse() * y;
  }

  /// The adjoint action Ad_R t = t (the identity: SO2 is abelian). J_this = 0, J_tau = 1.
  Tangent apply_adjoint(const Tangent& tau, OptionalJacobian<T, 1, 1> J_this = {},
                        OptionalJacobian<T, 1, 1> J_tau = {}) const noexcept {
    if (J_this) (*J_this)(0, 0) = T(0);
    if (J_tau) (*J_tau)(0, 0) = T(1);
    return tau;
  }

  /// Left plus exp(t) R (= R exp(t): the group is abelian). J_this = 1, J_tau = 1.
  Plain lplus(const Tangent& tau, OptionalJacobian<T, 1, 1> J_this = {},
              OptionalJacobian<T, 1, 1> J_tau = {}) const noexcept {
    if (J_this) (*J_this)(0, 0) = T(1);
    if (J_tau) (*J_tau)(0, 0) = T(1);
    return Plain::exp(tau) * *this;
  }

  /// Left minus log(this X^-1). J_this = 1, J_other = -1.
  template <class Other>
  Tangent lminus(const SO2Base<Other>& x, OptionalJacobian<T, 1, 1> J_this = {},
                 OptionalJacobian<T, 1, 1> J_other = {}) const noexcept {
    if (J_this) (*J_this)(0, 0) = T(1);
    if (J_other) (*J_other)(0, 0) = T(-1);
    return (*this * x.inverse()).log();
  }

  /// The rotation about the z axis of 3-space by the same angle: SO3::rot_z(t), its
  /// quaternion from (c, s) without a trigonometric call (w >= 0).
  SO3<T> to_so3() const noexcept {
    T z, w;
    detail::so2_half_angle(T(coeffs()[0]), T(coeffs()[1]), z, w);
    return SO3<T>::from_quaternion_unchecked(Quaternion<T>::from_xyzw(T(0), T(0), z, w));
  }

  /// The same rotation with scalar U.
  template <class U>
  SO2<U> cast() const noexcept {
    return SO2<U>::from_unit_complex_unchecked(U(coeffs()[0]), U(coeffs()[1]));
  }

  /// True when the unit complex numbers agree within tol (max norm), i.e. the rotations
  /// differ by an angle of about tol or less.
  template <class Other>
  bool is_approx(const SO2Base<Other>& o, T tol = default_approx_tolerance<T>()) const noexcept {
    using std::abs;
    const T dc = abs(T(coeffs()[0] - o.coeffs()[0]));
    const T ds = abs(T(coeffs()[1] - o.coeffs()[1]));
    return (dc > ds ? dc : ds) <= tol;
  }

 protected:
  /// This object as its storage type Derived (the CRTP downcast).
  const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }
};

/// Operations that write to the storage (SO2<T> and Eigen::Map<SO2<T>>, not the const Map).
template <class Derived>
class SO2MutableBase : public SO2Base<Derived> {
 public:
  using typename SO2Base<Derived>::T;

  using SO2Base<Derived>::data;
  /// Mutable pointer to the 2 stored scalars (cos t, sin t); writes must keep unit norm.
  T* data() noexcept { return mut().coeffs().data(); }

  /// In-place composition *this = *this * o.
  template <class Other>
  Derived& operator*=(const SO2Base<Other>& o) noexcept {
    const SO2<T> r = *this * o;
    mut().coeffs() = r.coeffs();
    return mut();
  }

  /// Rescales the complex number to unit norm.
  void normalize() noexcept {
    using std::sqrt;
    auto&& c = mut().coeffs();
    c /= sqrt(c.squaredNorm());
  }

 private:
  Derived& mut() noexcept { return static_cast<Derived&>(*this); }
};

/// A rotation of the plane (an element of SO(2)), stored as the unit complex number
/// (cos t, sin t). `R_a_b` maps coordinates in frame b to frame a.
template <class T>
class SO2 : public SO2MutableBase<SO2<T>> {
 public:
  /// The scalar type.
  using Scalar = T;
  /// A 2-vector over T.
  using Vector2 = rigid::Vector2<T>;
  /// A 2x2 matrix over T (the rotation matrix).
  using Matrix2 = rigid::Matrix2<T>;
  /// The tangent: the rotation angle t in radians, counter-clockwise.
  using Tangent = T;

  /// The identity rotation.
  SO2() noexcept : z_(T(1), T(0)) {}
  /// Copies any SO2 (including a Map).
  template <class Other>
  SO2(const SO2Base<Other>& o) noexcept : z_(o.coeffs()) {}  // NOLINT: implicit by design

  /// The identity rotation.
  static SO2 identity() noexcept { return SO2(); }

  /// exp(t) = [[cos t, -sin t], [sin t, cos t]], stored as (cos t, sin t) from libm (each
  /// within an ulp, for every t). J = J_r(t) = 1.
  static SO2 exp(const Tangent& t, OptionalJacobian<T, 1, 1> J = {}) noexcept {
    using std::cos;
    using std::sin;
    if (J) (*J)(0, 0) = T(1);
    return SO2(T(cos(t)), T(sin(t)));
  }
  /// The rotation by `angle` radians (counter-clockwise): exp(angle).
  static SO2 from_angle(const T& angle) noexcept { return exp(angle); }

  /// From a complex number (c, s) with finite components, not both zero, normalised.
  /// Throws std::invalid_argument otherwise.
  static SO2 from_complex(const T& c, const T& s) {
    if (auto r = try_from_complex(c, s)) return *r;
    std::ostringstream os;
    os << "rigid::SO2::from_complex: got (" << c << ", " << s
       << "); expected a non-zero finite complex number (cos t, sin t) up to scale";
    RIGID_THROW(std::invalid_argument, os.str());
  }
  /// As from_complex without exceptions: empty for a zero or non-finite (c, s).
  static std::optional<SO2> try_from_complex(const T& c, const T& s) noexcept {
    using std::abs;
    using std::isfinite;
    using std::sqrt;
    if (!isfinite(c) || !isfinite(s) || (c == T(0) && s == T(0))) return std::nullopt;
    // Divided by the larger component first: no overflow or underflow in the norm.
    const T big = abs(c) > abs(s) ? T(abs(c)) : T(abs(s));
    const T hc = c / big, hs = s / big;
    const T n = sqrt(hc * hc + hs * hs);
    return SO2(T(hc / n), T(hs / n));
  }
  /// From a unit complex number (cos t, sin t) (precondition, not checked).
  static SO2 from_unit_complex_unchecked(const T& c, const T& s) noexcept { return SO2(c, s); }

  /// From a 2x2 rotation matrix. Throws std::invalid_argument, naming the failed test (a
  /// dynamic-size matrix that is not 2x2, a non-finite entry, not orthonormal, or a reflection
  /// with det R <= 0), unless R is within tol of a rotation: |R^T R - I| <= tol (Frobenius;
  /// default sqrt(epsilon): 1.5e-8 for double, 3.5e-4 for float). The angle is that of the
  /// nearest rotation, atan2(r10 - r01, r00 + r11), stored as the normalised
  /// (r00 + r11, r10 - r01).
  template <class OtherDerived>
  static SO2 from_matrix(const Eigen::MatrixBase<OtherDerived>& m, T tol = default_tolerance<T>()) {
    static_assert(detail::can_be_size<OtherDerived, 2, 2>, "from_matrix takes a 2x2 matrix");
    if (m.rows() != 2 || m.cols() != 2)
      RIGID_THROW(std::invalid_argument,
                  detail::wrong_size_message("rigid::SO2::from_matrix", m.rows(), m.cols(), 2, 2));
    const T m00 = m(0, 0), m10 = m(1, 0), m01 = m(0, 1), m11 = m(1, 1);
    if (!detail::is_rotation2(m00, m10, m01, m11, tol))
      RIGID_THROW(std::invalid_argument, detail::invalid_rotation2_message(
                                             m00, m10, m01, m11, tol, "rigid::SO2::from_matrix"));
    return from_matrix_unchecked(m);
  }
  /// As from_matrix without exceptions: empty when the matrix fails a test of from_matrix.
  template <class OtherDerived>
  static std::optional<SO2> try_from_matrix(const Eigen::MatrixBase<OtherDerived>& m,
                                            T tol = default_tolerance<T>()) noexcept {
    static_assert(detail::can_be_size<OtherDerived, 2, 2>, "try_from_matrix takes a 2x2 matrix");
    if (m.rows() != 2 || m.cols() != 2) return std::nullopt;
    if (!detail::is_rotation2(T(m(0, 0)), T(m(1, 0)), T(m(0, 1)), T(m(1, 1)), tol))
      return std::nullopt;
    return from_matrix_unchecked(m);
  }
  /// From a 2x2 matrix assumed to be a rotation (not checked): the normalised
  /// (r00 + r11, r10 - r01), the rotation nearest to it.
  template <class OtherDerived>
  static SO2 from_matrix_unchecked(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    using std::sqrt;
    const T c = T(m(0, 0)) + T(m(1, 1)), s = T(m(1, 0)) - T(m(0, 1));
    const T n = sqrt(c * c + s * s);
    return SO2(T(c / n), T(s / n));
  }

  /// A rotation drawn uniformly (Haar measure: the angle uniform in [-pi, pi)) with the
  /// caller's generator. The angle is drawn in double; cos and sin are taken in T, so the
  /// complex number is unit to T's precision (also for long double).
  template <class URBG>
  static SO2 random(URBG& gen) {
    std::uniform_real_distribution<double> u(-pi<double>(), pi<double>());
    return exp(T(u(gen)));
  }

  /// hat(t) = [[0, -t], [t, 0]]: the element of so(2) of the angle t.
  static Matrix2 hat(const Tangent& t) noexcept {
    Matrix2 m;
    m << T(0), -t, t, T(0);
    return m;
  }
  /// vee(M) = (M10 - M01)/2: the angle of the skew-symmetric part of M, the inverse of hat.
  template <class OtherDerived>
  static Tangent vee(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 2 && OtherDerived::ColsAtCompileTime == 2,
                  "vee takes a 2x2 matrix");
    return (m(1, 0) - m(0, 1)) / T(2);
  }

  /// J_l(t) = J_r(t) = 1 and their inverses: SO2 is abelian, exp(t + d) = exp(t) exp(d).
  static Eigen::Matrix<T, 1, 1> left_jacobian(const Tangent&) noexcept {
    return Eigen::Matrix<T, 1, 1>::Identity();
  }
  /// J_l(t)^-1 = 1.
  static Eigen::Matrix<T, 1, 1> left_jacobian_inverse(const Tangent&) noexcept {
    return Eigen::Matrix<T, 1, 1>::Identity();
  }
  /// J_r(t) = 1.
  static Eigen::Matrix<T, 1, 1> right_jacobian(const Tangent&) noexcept {
    return Eigen::Matrix<T, 1, 1>::Identity();
  }
  /// J_r(t)^-1 = 1.
  static Eigen::Matrix<T, 1, 1> right_jacobian_inverse(const Tangent&) noexcept {
    return Eigen::Matrix<T, 1, 1>::Identity();
  }

  /// The stored unit complex number (cos t, sin t).
  const Vector2& coeffs() const noexcept { return z_; }
  /// The stored unit complex number (cos t, sin t), writable (keep it unit).
  Vector2& coeffs() noexcept { return z_; }

 private:
  SO2(const T& c, const T& s) noexcept : z_(c, s) {}

  Vector2 z_;
};

/// Geodesic distance |log(a^-1 b)| in [0, pi]: the absolute angle between the rotations.
template <class DerivedA, class DerivedB>
typename DerivedA::Scalar distance(const SO2Base<DerivedA>& a,
                                   const SO2Base<DerivedB>& b) noexcept {
  using std::abs;
  using S = typename DerivedA::Scalar;
  return S(abs((a.inverse() * b).angle()));
}

/// Geodesic interpolation a exp(t log(a^-1 b)): a at t = 0, b at t = 1, along the shorter arc
/// (at exactly a half turn apart, counter-clockwise). J_a = 1 - t, J_b = t.
template <class DerivedA, class DerivedB>
SO2<typename DerivedA::Scalar> interpolate(
    const SO2Base<DerivedA>& a, const SO2Base<DerivedB>& b, typename DerivedA::Scalar t,
    OptionalJacobian<typename DerivedA::Scalar, 1, 1> J_a = {},
    OptionalJacobian<typename DerivedA::Scalar, 1, 1> J_b = {}) noexcept {
  using S = typename DerivedA::Scalar;
  if (J_a) (*J_a)(0, 0) = S(1) - t;
  if (J_b) (*J_b)(0, 0) = t;
  return a * SO2<S>::exp(t * (a.inverse() * b).log());
}

/// @}

}  // namespace rigid

namespace Eigen {

/// @addtogroup lie_groups
/// @{

/// An SO2 view over 2 scalars (cos t, sin t) in memory that must hold a unit complex number; writes
/// through the Map edit that memory. `Map(T* data)` views the scalars at data (the memory must
/// outlive the Map); a copy of the Map is another view of the same memory; assigning any SO2
/// (owned, or a Map, const or not) copies the rotation into the mapped memory and never rebinds the
/// view; `coeffs()` is the unit complex number (cos t, sin t), a writable `Coeffs` =
/// `Eigen::Map<Eigen::Matrix<T, 2, 1>, Options>` (a write through it must keep it unit). Options
/// (`Eigen::Aligned16`, ...) states the alignment of data, as for any Eigen::Map. See
/// [Groups](docs/groups.md), views over raw memory.
template <class T, int Options>
class Map<rigid::SO2<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<rigid::SO2<T>, Options>, rigid::SO2MutableBase> {
 public:
  /// `Map(T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
  /// Copies an SO2 (owned or a Map) into the mapped memory.
  using Map::MappedCoeffs::operator=;
};

/// A read-only SO2 view over the unit complex number (cos t, sin t): `Map(const T* data)` views the
/// scalars at data (the memory must outlive the Map), `coeffs()` is a read-only `Coeffs` =
/// `Eigen::Map<const Eigen::Matrix<T, 2, 1>, Options>`.
template <class T, int Options>
class Map<const rigid::SO2<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<const rigid::SO2<T>, Options>, rigid::SO2Base> {
 public:
  /// `Map(const T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
};

/// @}

}  // namespace Eigen

namespace rigid::detail {
/// The text form "SO2(c: .., s: ..)" (see detail/io.hpp): the stored (cos t, sin t), printed
/// rather than the angle so that the text reads back bit for bit; validated as the unit
/// quaternion of SO3 (text_unit_complex).
template <class T>
struct text_form<SO2<T>> {
  using Scalar = T;
  static constexpr const char* name = "SO2";
  static constexpr std::array<const char*, 2> labels{"c", "s"};
  template <class X>
  static std::array<T, 2> values(const X& r) {
    return group_text_fields<2, false>(r);
  }
  static std::optional<SO2<T>> make(const std::array<T, 2>& v, std::string& why) {
    if (auto z = text_unit_complex(v[0], v[1], "SO2", why))
      return group_from_text_fields<SO2<T>>(*z, v);
    return std::nullopt;
  }
};
}  // namespace rigid::detail
