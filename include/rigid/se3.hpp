/// @file
/// rigid::SE3 — rigid motions of 3-space, stored as a unit quaternion and a translation.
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
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/formulas/rotation_matrix.hpp"
#include "rigid/detail/formulas/se3.hpp"
#include "rigid/detail/formulas/se3_jacobian.hpp"
#include "rigid/detail/io.hpp"
#include "rigid/detail/map.hpp"
#include "rigid/detail/math.hpp"
#include "rigid/quaternion.hpp"
#include "rigid/so3.hpp"

namespace rigid {

/// @addtogroup lie_groups
/// @{

template <class T>
class SE3;

/// SE3 over double and over float.
///@{
using SE3d = SE3<double>;
using SE3f = SE3<float>;
///@}

/// hat(xi) for a twist xi = (v, w) (linear part first): the 4x4 matrix [[hat(w), v], [0, 0]].
template <
    class Derived,
    std::enable_if_t<Derived::RowsAtCompileTime == 6 && Derived::ColsAtCompileTime == 1, int> = 0>
Matrix4<typename Derived::Scalar> hat(const Eigen::MatrixBase<Derived>& xi) noexcept {
  using T = typename Derived::Scalar;
  Matrix4<T> m;
  m << T(0), -xi(5), xi(4), xi(0),  //
      xi(5), T(0), -xi(3), xi(1),   //
      -xi(4), xi(3), T(0), xi(2),   //
      T(0), T(0), T(0), T(0);
  return m;
}

/// vee(M) = (v, w) for M = [[W, v], [., .]]: v is the top of the last column and w = vee(W),
/// the axial vector of the skew-symmetric part of W. The inverse of hat on se(3); the bottom
/// row is ignored.
template <
    class Derived,
    std::enable_if_t<Derived::RowsAtCompileTime == 4 && Derived::ColsAtCompileTime == 4, int> = 0>
Vector6<typename Derived::Scalar> vee(const Eigen::MatrixBase<Derived>& m) noexcept {
  return detail::stack(m.template topRightCorner<3, 1>(), vee(m.template topLeftCorner<3, 3>()));
}

/// The small adjoint of a twist xi = (v, w): ad(xi) = [[hat(w), hat(v)], [0, hat(w)]] (6x6), so
/// that ad(xi) eta = [xi, eta] and exp(ad(xi)) = Ad_exp(xi).
template <
    class Derived,
    std::enable_if_t<Derived::RowsAtCompileTime == 6 && Derived::ColsAtCompileTime == 1, int> = 0>
Matrix6<typename Derived::Scalar> ad(const Eigen::MatrixBase<Derived>& xi) noexcept {
  using T = typename Derived::Scalar;
  const Matrix3<T> hw = hat(xi.template tail<3>());
  Matrix6<T> m;
  m << hw, hat(xi.template head<3>()), Matrix3<T>::Zero(), hw;
  return m;
}

/// Lie bracket of se(3): [xi, eta] = vee(hat(xi) hat(eta) - hat(eta) hat(xi))
/// = (w1 x v2 - w2 x v1, w1 x w2) for xi = (v1, w1), eta = (v2, w2).
template <
    class DerivedA, class DerivedB,
    std::enable_if_t<DerivedA::RowsAtCompileTime == 6 && DerivedA::ColsAtCompileTime == 1, int> = 0>
Vector6<typename DerivedA::Scalar> lie_bracket(const Eigen::MatrixBase<DerivedA>& xi,
                                               const Eigen::MatrixBase<DerivedB>& eta) noexcept {
  using T = typename DerivedA::Scalar;
  const Vector3<T> v1 = xi.template head<3>(), w1 = xi.template tail<3>();
  const Vector3<T> v2 = eta.template head<3>(), w2 = eta.template tail<3>();
  return detail::stack(w1.cross(v2) - w2.cross(v1), w1.cross(w2));
}

namespace detail {
template <class T>
struct traits<SE3<T>> {
  using Scalar = T;
};

}  // namespace detail

/// Storage-agnostic rigid-motion operations shared by SE3<T>, Eigen::Map<SE3<T>> and
/// Eigen::Map<const SE3<T>>. Derived provides `coeffs()`: 7 scalars, the unit quaternion
/// (x, y, z, w) of the rotation, then the translation (x, y, z). T = (R, t) maps a point p to
/// R p + t and a free vector v to R v; `T_a_b` maps frame-b coordinates to frame a.
template <class Derived>
class SE3Base {
 public:
  /// The scalar type (float, double, an autodiff scalar).
  using Scalar = typename detail::traits<Derived>::Scalar;
  /// Short for Scalar.
  using T = Scalar;
  /// A 3-vector over T (points, translations).
  using Vector3 = rigid::Vector3<T>;
  /// A 4-vector over T (homogeneous points (p, 1) and vectors (v, 0)).
  using Vector4 = rigid::Vector4<T>;
  /// A 6-vector over T (twists (v, w)).
  using Vector6 = rigid::Vector6<T>;
  /// A 3x3 matrix over T.
  using Matrix3 = rigid::Matrix3<T>;
  /// A 4x4 matrix over T (the homogeneous matrix [[R, t], [0, 1]]).
  using Matrix4 = rigid::Matrix4<T>;
  /// A 6x6 matrix over T (adjoints, Jacobians).
  using Matrix6 = rigid::Matrix6<T>;
  /// The 3x4 matrix [R, t].
  using Matrix3x4 = Eigen::Matrix<T, 3, 4>;
  /// Eigen's isometry type, for conversions to and from Eigen::Isometry3.
  using Isometry = Eigen::Transform<T, 3, Eigen::Isometry>;
  /// The tangent vector: the twist xi = (v, w), linear part first.
  using Tangent = Vector6;
  /// The owning type SE3<T> that every operation returns (also for a Map).
  using Plain = SE3<T>;
  /// Degrees of freedom: the tangent dimension.
  static constexpr int DoF = 6;
  /// Number of stored scalars: the unit quaternion (x, y, z, w), then the translation.
  static constexpr int num_parameters = 7;

  /// The 7 stored scalars: quaternion (x, y, z, w), then translation (x, y, z).
  decltype(auto) coeffs() const noexcept { return derived().coeffs(); }

  /// Prints "SE3(qw: .., qx: .., qy: .., qz: .., tx: .., ty: .., tz: ..)", the stored unit
  /// quaternion of R and the translation t, with the stream's precision; at
  /// std::numeric_limits<T>::max_digits10 digits rigid::from_string reads back the same bits
  /// (rigid/io.hpp).
  friend std::ostream& operator<<(std::ostream& os, const SE3Base& g) {
    return detail::write_text(os, g.derived());
  }
  /// Pointer to the 7 stored scalars in memory order (qx, qy, qz, qw, tx, ty, tz).
  const T* data() const noexcept { return coeffs().data(); }

  /// The rotation R: a read-only view into this pose's storage (like Eigen's block()); copy
  /// it into an SO3<T> to keep it beyond the pose's lifetime.
  Eigen::Map<const SO3<T>> rotation() const noexcept { return Eigen::Map<const SO3<T>>(data()); }
  /// The translation t (the origin of the moved frame): a read-only view into the storage.
  Eigen::Map<const Vector3> translation() const noexcept {
    return Eigen::Map<const Vector3>(data() + 4);
  }
  /// The rotation's unit quaternion (w may be negative; q and -q are the same rotation).
  Quaternion<T> quaternion() const noexcept {
    const T* d = data();
    return Quaternion<T>::from_xyzw(d[0], d[1], d[2], d[3]);
  }

  /// The homogeneous matrix [[R, t], [0, 0, 0, 1]].
  Matrix4 matrix() const noexcept {
    Matrix4 m;
    m.template topLeftCorner<3, 3>() = rotation().matrix();
    m.template topRightCorner<3, 1>() = translation();
    m.row(3) << T(0), T(0), T(0), T(1);
    return m;
  }
  /// The top three rows [R, t] of the homogeneous matrix. J (12x6): the derivative of
  /// vec([R, t]) (column-major: the columns of R, then t) under X -> X exp(tau), tau = (v, w):
  /// d(R e_j)/dw = -R hat(e_j), dt/dv = R, the other blocks zero.
  Matrix3x4 matrix3x4(OptionalJacobian<T, 12, 6> J = {}) const noexcept {
    Matrix3x4 m;
    m.template leftCols<3>() = rotation().matrix();
    m.col(3) = translation();
    if (J) {
      auto j = *J;
      j.setZero();
      // Column j of R hat(dw) is R (dw x e_j): d/dw_k = R (e_k x e_j) = +-(another column).
      j.template block<3, 1>(0, 4) = -m.col(2);
      j.template block<3, 1>(0, 5) = m.col(1);
      j.template block<3, 1>(3, 3) = m.col(2);
      j.template block<3, 1>(3, 5) = -m.col(0);
      j.template block<3, 1>(6, 3) = -m.col(1);
      j.template block<3, 1>(6, 4) = m.col(0);
      j.template block<3, 3>(9, 0) = m.template leftCols<3>();
    }
    return m;
  }
  /// The same motion as an Eigen::Isometry3 (a 4x4 matrix [[R, t], [0, 1]]).
  Isometry to_isometry() const noexcept {
    Isometry iso;
    iso.matrix() = matrix();
    return iso;
  }

  /// Logarithm: the twist xi = (v, w) with exp(xi) = T and |w| in [0, pi]: w = log(R) (as
  /// SO3::log, including the axis sign at exactly pi) and v = J_l(w)^-1 t, where
  /// J_l(w)^-1 = I - hat(w)/2 + ((1 - (t/2) cot(t/2))/t^2) hat(w)^2. The coefficient is a series
  /// below |w| < 2 and, above, h cot h (h = |w|/2) is read off the quaternion as
  /// h w_q/|v_q|, so that it stays accurate up to pi without dividing by sin|w|.
  /// J = J_r(xi)^-1 = [[A, B], [0, A]] (d log(X exp(tau))/d tau at 0), with
  /// A = J_r(w)^-1 = I + hat(w)/2 + c hat(w)^2 (c the coefficient above) and B its derivative
  /// along v, V/2 + c (W V + V W) + 2 c' (w.v) W^2 (equal to -A Q(-v, -w) A); c' also comes
  /// from the quaternion, so the Jacobian calls no trigonometric function. Finite at 0 and pi.
  Tangent log(OptionalJacobian<T, 6, 6> J = {}) const noexcept {
    // One out-of-line function, with or without J (detail/formulas/se3.hpp).
    return detail::se3_log(data(), J);
  }

  /// The inverse T^-1 = (R^T, -R^T t). J = -Ad_T.
  Plain inverse(OptionalJacobian<T, 6, 6> J = {}) const noexcept {
    const T* d = data();
    const Vector3 t = rotate(-d[0], -d[1], -d[2], d[3], d[4], d[5], d[6], T(0), T(0), T(0));
    if (J) *J = -adjoint();
    return Plain(-d[0], -d[1], -d[2], d[3], -t(0), -t(1), -t(2));
  }

  /// Composition T_ac = T_ab * T_bc = (R_ab R_bc, R_ab t_bc + t_ab) (apply T_bc first). The
  /// rotation is SO3's product (Hamilton product and one Newton step towards unit norm, so
  /// that |q| stays within a few ulp of 1 over any number of products); the translation is a
  /// quaternion rotation. Written out in scalars so that batch loops vectorise.
  template <class Other>
  Plain operator*(const SE3Base<Other>& o) const noexcept {
    const T* a = data();
    const T* b = o.data();
    T x, y, z, w;
    detail::quat_product(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], x, y, z, w);
    const Vector3 t = rotate(a, b[4], b[5], b[6], a[4], a[5], a[6]);
    return Plain(x, y, z, w, t(0), t(1), t(2));
  }

  /// Transforms a point: R p + t.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 3 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector3 operator*(const Eigen::MatrixBase<OtherDerived>& p) const noexcept {
    const T* d = data();
    return rotate(d, p(0), p(1), p(2), d[4], d[5], d[6]);
  }

  /// Transforms homogeneous coordinates (x, s): (R x + s t, s). A point is (p, 1), a free
  /// vector (v, 0); translation moves points and leaves vectors unchanged.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 4 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector4 operator*(const Eigen::MatrixBase<OtherDerived>& h) const noexcept {
    const T* d = data();
    const T s = h(3);
    const Vector3 r = rotate(d, h(0), h(1), h(2), s * d[4], s * d[5], s * d[6]);
    return Vector4(r(0), r(1), r(2), s);
  }

  /// Composition X Y, the same value as `*this * Y`. J_this = Ad_{Y^-1}
  /// = [[R_Y^T, -R_Y^T hat(t_Y)], [0, R_Y^T]], J_other = I.
  template <class Other>
  Plain compose(const SE3Base<Other>& o, OptionalJacobian<T, 6, 6> J_this = {},
                OptionalJacobian<T, 6, 6> J_other = {}) const noexcept {
    const Plain r = *this * o;
    if (J_this) *J_this = detail::se3_inverse_adjoint<T>(o.rotation().matrix(), o.translation());
    if (J_other) (*J_other).setIdentity();
    return r;
  }

  /// Transforms a point, R p + t (the same value as `*this * p`). J_this (3x6, tau = (v, w)):
  /// [R, -R hat(p)], since X exp(tau) p = R (p + w x p + v) + t to first order; J_point = R.
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 3 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector3 act(const Eigen::MatrixBase<OtherDerived>& p, OptionalJacobian<T, 3, 6> J_this = {},
              OptionalJacobian<T, 3, 3> J_point = {}) const noexcept {
    const Vector3 r = *this * p;
    if (J_this || J_point) {
      const Matrix3 m = rotation().matrix();
      if (J_this) {
        auto j = *J_this;
        j.template leftCols<3>() = m;
        j.template rightCols<3>() = m * hat(Vector3(-p));
      }
      if (J_point) *J_point = m;
    }
    return r;
  }

  /// Transforms homogeneous coordinates (x, s) to (R x + s t, s) (the same value as
  /// `*this * h`). J_this (4x6) = [[s R, -R hat(x)], [0, 0]]; J_point (4x4) = matrix().
  template <class OtherDerived, std::enable_if_t<OtherDerived::RowsAtCompileTime == 4 &&
                                                     OtherDerived::ColsAtCompileTime == 1,
                                                 int> = 0>
  Vector4 act(const Eigen::MatrixBase<OtherDerived>& h, OptionalJacobian<T, 4, 6> J_this = {},
              OptionalJacobian<T, 4, 4> J_point = {}) const noexcept {
    const Vector4 r = *this * h;
    if (J_this) {
      const Matrix3 m = rotation().matrix();
      auto j = *J_this;
      j.template topLeftCorner<3, 3>() = h(3) * m;
      j.template topRightCorner<3, 3>() = m * hat(Vector3(-h.template head<3>()));
      j.row(3).setZero();
    }
    if (J_point) *J_point = matrix();
    return r;
  }

  /// Right plus X (+) tau = X exp(tau). J_this = Ad_{exp(tau)}^-1, J_tau = J_r(tau).
  template <class OtherDerived>
  Plain plus(const Eigen::MatrixBase<OtherDerived>& tau, OptionalJacobian<T, 6, 6> J_this = {},
             OptionalJacobian<T, 6, 6> J_tau = {}) const noexcept {
    return compose(Plain::exp(tau, J_tau), J_this);
  }

  /// Right minus this (-) X = log(X^-1 this) = d. J_this = J_r^-1(d), J_other = -J_l^-1(d)
  /// = ad(d) - J_r^-1(d) (J_l^-1 = J_r^-1 - ad: the two differ by the odd part of x/(e^x - 1)).
  template <class Other>
  Tangent minus(const SE3Base<Other>& o, OptionalJacobian<T, 6, 6> J_this = {},
                OptionalJacobian<T, 6, 6> J_other = {}) const noexcept {
    const Plain e = o.inverse() * *this;
    if (!J_other) return e.log(J_this);
    Matrix6 jr;
    const Tangent d = e.log(jr);
    if (J_this) *J_this = jr;
    *J_other = rigid::ad(d) - jr;
    return d;
  }

  /// this^-1 Y (the same value as `inverse() * Y`). J_this = -Ad_{(this^-1 Y)^-1}, J_other = I.
  template <class Other>
  Plain between(const SE3Base<Other>& o, OptionalJacobian<T, 6, 6> J_this = {},
                OptionalJacobian<T, 6, 6> J_other = {}) const noexcept {
    const Plain r = inverse() * o;
    if (J_this) *J_this = -detail::se3_inverse_adjoint<T>(r.rotation().matrix(), r.translation());
    if (J_other) (*J_other).setIdentity();
    return r;
  }

  /// Left plus exp(tau) X. Jacobians in the right convention: J_this = I (exp(tau) X exp(d)),
  /// J_tau = Ad_X^-1 J_r(tau). Recipe: exp(tau) X = X exp(Ad_X^-1 tau).
  template <class OtherDerived>
  Plain lplus(const Eigen::MatrixBase<OtherDerived>& tau, OptionalJacobian<T, 6, 6> J_this = {},
              OptionalJacobian<T, 6, 6> J_tau = {}) const noexcept {
    if (J_this) (*J_this).setIdentity();
    if (!J_tau) return Plain::exp(tau) * *this;
    Matrix6 jr;
    const Plain r = Plain::exp(tau, jr) * *this;
    *J_tau = detail::se3_inverse_adjoint<T>(rotation().matrix(), translation()) * jr;
    return r;
  }

  /// Left minus log(this X^-1) = d. Jacobians in the right convention (perturbations
  /// this exp(e), X exp(e)): J_this = J_r^-1(d) Ad_X, J_other = -J_r^-1(d) Ad_X. Recipe:
  /// log(this X^-1) = Ad_X (this (-) X).
  template <class Other>
  Tangent lminus(const SE3Base<Other>& o, OptionalJacobian<T, 6, 6> J_this = {},
                 OptionalJacobian<T, 6, 6> J_other = {}) const noexcept {
    const Plain e = *this * o.inverse();
    if (!J_this && !J_other) return e.log();
    Matrix6 jr;
    const Tangent d = e.log(jr);
    const Matrix6 m = jr * o.adjoint();
    if (J_this) *J_this = m;
    if (J_other) *J_other = -m;
    return d;
  }

  /// Transforms a free vector (a direction, a velocity, a difference of points): R v. The
  /// translation does not act on vectors.
  template <class OtherDerived>
  Vector3 transform_vector(const Eigen::MatrixBase<OtherDerived>& v) const noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "transform_vector takes a 3-vector");
    return rotate(data(), v(0), v(1), v(2), T(0), T(0), T(0));
  }

  /// Transforms the points in the columns of a 3xN matrix: out.col(i) = R p_i + t. The pose is
  /// converted once to [R, t], then each point costs 9 multiply-adds, written in scalars so
  /// that the loop over points vectorises. Precondition: out is 3xN, like points (it may be
  /// points itself: each column is read before it is written).
  template <class InDerived, class OutDerived>
  void transform_points(const Eigen::MatrixBase<InDerived>& points,
                        Eigen::MatrixBase<OutDerived>& out) const noexcept {
    static_assert(InDerived::RowsAtCompileTime == 3 && OutDerived::RowsAtCompileTime == 3,
                  "transform_points takes 3xN matrices");
    const Matrix3x4 mt = matrix3x4();
    T m[12];  // [R t] row by row
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m[4 * r + c] = mt(r, c);
    const Eigen::Index n = points.cols();
    for (Eigen::Index i = 0; i < n; ++i) {
      T o0, o1, o2;
      detail::affine_apply(m, T(points(0, i)), T(points(1, i)), T(points(2, i)), o0, o1, o2);
      out(0, i) = o0;
      out(1, i) = o1;
      out(2, i) = o2;
    }
  }
  /// Transforms the points in the columns of a 3xN matrix; returns the 3xN result.
  template <class OtherDerived>
  Eigen::Matrix<T, 3, OtherDerived::ColsAtCompileTime> transform_points(
      const Eigen::MatrixBase<OtherDerived>& points) const {
    Eigen::Matrix<T, 3, OtherDerived::ColsAtCompileTime> out(3, points.cols());
    transform_points(points, out);
    return out;
  }

  /// Adjoint matrix for the twist order (v, w): Ad_T = [[R, hat(t) R], [0, R]], so that
  /// T exp(xi) T^-1 = exp(Ad_T xi) and Ad_T xi = vee(T hat(xi) T^-1).
  Matrix6 adjoint() const noexcept {
    const Matrix3 r = rotation().matrix();
    Matrix6 m;
    m << r, hat(translation()) * r, Matrix3::Zero(), r;
    return m;
  }
  /// Ad_T xi = (R v + t x (R w), R w) for xi = (v, w), without forming the 6x6 matrix.
  /// J_this = -Ad_T ad(xi) (Ad_{T exp(e)} xi = Ad_T (xi - ad(xi) e) to first order),
  /// J_tau = Ad_T.
  template <class OtherDerived>
  Tangent apply_adjoint(const Eigen::MatrixBase<OtherDerived>& xi,
                        OptionalJacobian<T, 6, 6> J_this = {},
                        OptionalJacobian<T, 6, 6> J_tau = {}) const noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 6 && OtherDerived::ColsAtCompileTime == 1,
                  "apply_adjoint takes a 6-vector");
    const Quaternion<T> q = quaternion();
    const Vector3 rw = q.rotate(xi.template tail<3>());
    const Tangent out =
        detail::stack(q.rotate(xi.template head<3>()) + Vector3(translation()).cross(rw), rw);
    if (J_this || J_tau) {
      const Matrix6 a = adjoint();
      if (J_this) *J_this = -a * rigid::ad(Vector6(xi));
      if (J_tau) *J_tau = a;
    }
    return out;
  }

  /// The same motion with scalar U.
  template <class U>
  SE3<U> cast() const noexcept {
    return SE3<U>(Eigen::Matrix<U, 7, 1>(coeffs().template cast<U>()));
  }

  /// True when the rotations agree as SO3::is_approx(tol) does (quaternions equal up to sign
  /// within tol) and |t_a - t_b| <= tol max(1, |t_a|, |t_b|) (absolute near the origin,
  /// relative far from it).
  template <class Other>
  bool is_approx(const SE3Base<Other>& o, T tol = default_approx_tolerance<T>()) const noexcept {
    using std::sqrt;
    if (!rotation().is_approx(o.rotation(), tol)) return false;
    const Vector3 ta = translation();
    const Vector3 tb = o.translation();
    T scale = T(1);
    if (ta.squaredNorm() > scale) scale = ta.squaredNorm();
    if (tb.squaredNorm() > scale) scale = tb.squaredNorm();
    return (ta - tb).squaredNorm() <= tol * tol * scale;
  }

 protected:
  /// This object as its storage type Derived (the CRTP downcast).
  const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }

 private:
  /// R p + (ox, oy, oz) for the unit quaternion q = (x, y, z, w) at d: R p = p + 2 (w c + u x c),
  /// c = u x p, u = (x, y, z) (the sandwich q p q*). Written out in scalars, without Eigen
  /// expressions (whose SSE packets on 3-vectors stop GCC's loop vectoriser), so that batch
  /// loops over poses vectorise.
  static Vector3 rotate(const T* d, T px, T py, T pz, T ox, T oy, T oz) noexcept {
    return rotate(d[0], d[1], d[2], d[3], px, py, pz, ox, oy, oz);
  }
  static Vector3 rotate(T x, T y, T z, T w, T px, T py, T pz, T ox, T oy, T oz) noexcept {
    Vector3 r;
    detail::pose_apply(x, y, z, w, px, py, pz, ox, oy, oz, r(0), r(1), r(2));
    return r;
  }
};

/// Operations that write to the storage (SE3<T> and Eigen::Map<SE3<T>>, not the const Map).
template <class Derived>
class SE3MutableBase : public SE3Base<Derived> {
 public:
  using typename SE3Base<Derived>::T;
  using typename SE3Base<Derived>::Vector3;

  using SE3Base<Derived>::data;
  using SE3Base<Derived>::rotation;
  using SE3Base<Derived>::translation;

  /// Mutable pointer to the 7 stored scalars (qx, qy, qz, qw, tx, ty, tz); writes must keep
  /// the quaternion unit.
  T* data() noexcept { return mut().coeffs().data(); }
  /// The rotation as a writable view into the storage: `pose.rotation() = SO3d::rot_z(a);`.
  Eigen::Map<SO3<T>> rotation() noexcept { return Eigen::Map<SO3<T>>(data()); }
  /// The translation as a writable view into the storage: `pose.translation() = t;`.
  Eigen::Map<Vector3> translation() noexcept { return Eigen::Map<Vector3>(data() + 4); }

  /// In-place composition *this = *this * o (o may alias *this).
  template <class Other>
  Derived& operator*=(const SE3Base<Other>& o) noexcept {
    const SE3<T> r = *this * o;
    mut().coeffs() = r.coeffs();
    return mut();
  }

  /// Rescales the rotation's quaternion to unit norm (e.g. after writing raw coefficients).
  void normalize() noexcept { rotation().normalize(); }

 private:
  Derived& mut() noexcept { return static_cast<Derived&>(*this); }
};

/// A rigid motion of 3-space (an element of SE(3)): T = (R, t), p -> R p + t, homogeneous
/// [[R, t], [0, 1]]. Stored as 7 scalars: the unit quaternion (x, y, z, w) of R, then t
/// (`data()`), followed by one scalar of zero padding (sizeof = 8 scalars); Eigen::Map<SE3<T>>
/// views 7 scalars without padding.
/// `T_a_b` maps coordinates in frame b to frame a and is at once the pose of b in a. Twists
/// are ordered linear part first, xi = (v, w).
template <class T>
class SE3 : public SE3MutableBase<SE3<T>> {
 public:
  /// The scalar type.
  using Scalar = T;
  /// A 3-vector over T.
  using Vector3 = rigid::Vector3<T>;
  /// A 6-vector over T (twists (v, w)).
  using Vector6 = rigid::Vector6<T>;
  /// A 3x3 matrix over T.
  using Matrix3 = rigid::Matrix3<T>;
  /// A 4x4 matrix over T.
  using Matrix4 = rigid::Matrix4<T>;
  /// A 6x6 matrix over T.
  using Matrix6 = rigid::Matrix6<T>;
  /// The tangent vector: the twist xi = (v, w), linear part first.
  using Tangent = Vector6;
  /// The 7 stored scalars (qx, qy, qz, qw, tx, ty, tz) as one vector.
  using Coeffs = Eigen::Matrix<T, 7, 1>;

  /// The identity motion.
  SE3() noexcept : data_{T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(0)} {}
  /// Copies any SE3 (including a Map).
  template <class Other>
  SE3(const SE3Base<Other>& o) noexcept {  // NOLINT: implicit by design
    set(o.coeffs());
  }
  /// The motion (R, t): p -> R p + t.
  template <class OtherRotation, class OtherDerived>
  SE3(const SO3Base<OtherRotation>& r, const Eigen::MatrixBase<OtherDerived>& t) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                  "the translation is a 3-vector");
    const auto& q = r.coeffs();
    data_[0] = q[0];
    data_[1] = q[1];
    data_[2] = q[2];
    data_[3] = q[3];
    data_[4] = t(0);
    data_[5] = t(1);
    data_[6] = t(2);
    data_[7] = T(0);
  }

  /// The identity motion.
  static SE3 identity() noexcept { return SE3(); }

  /// exp(xi) = (exp(w), J_l(w) v) for xi = (v, w), the matrix exponential of hat(xi), with
  /// J_l(w) v = v + ((1 - cos t)/t^2) w x v + ((t - sin t)/t^3) w x (w x v), t = |w|. All
  /// coefficients come from one sine and cosine of t/2 and series where the closed forms
  /// cancel, accurate to a few ulp for every xi.
  /// J = J_r(xi) = [[J_r(w), B], [0, J_r(w)]] (d exp(xi + d) (-) exp(xi) / d d), with
  /// J_r(w) = I - a hat(w) + b hat(w)^2 (a, b as above) and B its derivative along v,
  /// -a V - 2 a' (w.v) W + b (W V + V W) + 2 b' (w.v) W^2 (equal to Q(-v, -w); ' = d/d|w|^2),
  /// from the same a, b and series: no further trigonometric call.
  template <class OtherDerived>
  static SE3 exp(const Eigen::MatrixBase<OtherDerived>& xi,
                 OptionalJacobian<T, 6, 6> J = {}) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 6 && OtherDerived::ColsAtCompileTime == 1,
                  "exp takes a 6-vector");
    // One out-of-line function, with or without J (detail/formulas/se3.hpp). A reference for a
    // plain vector, a temporary for an expression: the function reads the caller's scalars
    // where they are (a fresh copy would make it wait for them).
    const auto& x = xi.eval();
    Coeffs c;
    detail::se3_exp(x.data(), c, J);
    return SE3(c);
  }

  /// From a 4x4 homogeneous matrix [[R, t], [0, 0, 0, 1]]. Throws std::invalid_argument,
  /// naming the failed test, unless every entry is finite, the bottom row is (0, 0, 0, 1)
  /// within tol, and the rotation block passes SO3::from_matrix(R, tol) (orthonormal within
  /// tol, det R > 0). Default tol: sqrt(epsilon) (double 1.5e-8, float 3.5e-4).
  template <class OtherDerived>
  static SE3 from_matrix(const Eigen::MatrixBase<OtherDerived>& m, T tol = default_tolerance<T>()) {
    static_assert(OtherDerived::RowsAtCompileTime == 4 && OtherDerived::ColsAtCompileTime == 4,
                  "from_matrix takes a 4x4 matrix");
    // A reference for a plain matrix (a copy is stored and reloaded entry by entry), a
    // temporary for an expression.
    const auto& a = m.eval();
    // One branch for every test; which one failed is worked out out of line, so that
    // from_matrix stays small enough to inline into callers' loops.
    if (!is_valid_transform(a, tol)) throw_invalid_transform(a, tol);
    return SE3(SO3<T>::from_matrix_unchecked(a.template topLeftCorner<3, 3>()),
               a.template topRightCorner<3, 1>());
  }
  /// As from_matrix without exceptions: the transform, or an empty optional when the matrix
  /// fails a test of from_matrix (a non-finite entry, the bottom row, the rotation block).
  template <class OtherDerived>
  static std::optional<SE3> try_from_matrix(const Eigen::MatrixBase<OtherDerived>& m,
                                            T tol = default_tolerance<T>()) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 4 && OtherDerived::ColsAtCompileTime == 4,
                  "try_from_matrix takes a 4x4 matrix");
    const auto& a = m.eval();  // as in from_matrix
    if (!is_valid_transform(a, tol)) return std::nullopt;
    return SE3(SO3<T>::from_matrix_unchecked(a.template topLeftCorner<3, 3>()),
               a.template topRightCorner<3, 1>());
  }

  /// From a homogeneous matrix assumed valid (not checked; the bottom row is ignored).
  template <class OtherDerived>
  static SE3 from_matrix_unchecked(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    return SE3(SO3<T>::from_matrix_unchecked(m.template topLeftCorner<3, 3>()),
               m.template topRightCorner<3, 1>());
  }

  /// From an Eigen::Transform (Isometry3 or Affine3). Throws std::invalid_argument unless the
  /// translation is finite and the linear part passes SO3::from_matrix(R, tol), since an
  /// Isometry3 may hold a reflection or an unnormalised matrix.
  template <int Mode, int Options>
  static SE3 from_isometry(const Eigen::Transform<T, 3, Mode, Options>& iso,
                           T tol = default_tolerance<T>()) {
    const Vector3 t = iso.translation();
    if (!t.allFinite())
      RIGID_THROW(std::invalid_argument,
                  "rigid::SE3::from_isometry: the translation has a non-finite entry (NaN or inf); "
                  "expected a finite translation");
    return SE3(checked_rotation(Matrix3(iso.linear()), tol, "from_isometry"), t);
  }

  /// The pure translation (I, t): p -> p + t.
  template <class OtherDerived>
  static SE3 from_translation(const Eigen::MatrixBase<OtherDerived>& t) noexcept {
    return SE3(SO3<T>(), t);
  }
  /// The pure rotation (R, 0).
  template <class OtherRotation>
  static SE3 from_rotation(const SO3Base<OtherRotation>& r) noexcept {
    return SE3(r, Vector3::Zero());
  }
  /// Pure rotations about the coordinate axes: (Rot(x, t), 0), (Rot(y, t), 0), (Rot(z, t), 0).
  ///@{
  static SE3 rot_x(T t) noexcept { return from_rotation(SO3<T>::rot_x(t)); }
  static SE3 rot_y(T t) noexcept { return from_rotation(SO3<T>::rot_y(t)); }
  static SE3 rot_z(T t) noexcept { return from_rotation(SO3<T>::rot_z(t)); }
  ///@}

  /// A random motion: a uniformly distributed rotation (SO3::random) and a translation with
  /// independent components uniform in [-translation_scale, translation_scale].
  template <class URBG>
  static SE3 random(URBG& gen, T translation_scale = T(1)) {
    const SO3<T> r = SO3<T>::random(gen);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double x = u(gen), y = u(gen), z = u(gen);
    return SE3(r, Vector3(T(x) * translation_scale, T(y) * translation_scale,
                          T(z) * translation_scale));
  }

  /// Left Jacobian of exp, exp(xi + d) ~ exp(J_l(xi) d) exp(xi), for xi = (v, w):
  /// J_l = [[J_l(w), Q(v, w)], [0, J_l(w)]] with J_l(w) the SO3 left Jacobian and
  /// Q = hat(v)/2 + b (W V + V W + W V W) + c (W W V + V W W - 3 W V W)
  ///   + d (W V W W + W W V W),  V = hat(v), W = hat(w), t = |w|,
  /// b = (t - sin t)/t^3, c = (t^2 + 2 cos t - 2)/(2 t^4), d = (2 t - 3 sin t + t cos t)/(2 t^5)
  /// (Barfoot & Furgale 2014; Sola et al. 2018, eq. 180), coefficients without cancellation.
  template <class OtherDerived>
  static Matrix6 left_jacobian(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 6 && OtherDerived::ColsAtCompileTime == 1,
                  "left_jacobian takes a 6-vector");
    const Vector3 v = xi.template head<3>();
    const Vector3 w = xi.template tail<3>();
    const Matrix3 jl = SO3<T>::left_jacobian(w);
    Matrix6 j;
    j << jl, q_block(v, w), Matrix3::Zero(), jl;
    return j;
  }
  /// J_l(xi)^-1 = [[J_l(w)^-1, -J_l(w)^-1 Q J_l(w)^-1], [0, J_l(w)^-1]], finite for |w| < 2 pi.
  template <class OtherDerived>
  static Matrix6 left_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 6 && OtherDerived::ColsAtCompileTime == 1,
                  "left_jacobian_inverse takes a 6-vector");
    const Vector3 v = xi.template head<3>();
    const Vector3 w = xi.template tail<3>();
    const Matrix3 ji = SO3<T>::left_jacobian_inverse(w);
    Matrix6 j;
    j << ji, -ji * q_block(v, w) * ji, Matrix3::Zero(), ji;
    return j;
  }
  /// Right Jacobian J_r(xi) = J_l(-xi): exp(xi + d) ~ exp(xi) exp(J_r(xi) d); the derivative of
  /// exp in the sense of Sola et al. Also J_l(xi) = Ad_exp(xi) J_r(xi).
  template <class OtherDerived>
  static Matrix6 right_jacobian(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return left_jacobian(Vector6(-xi));
  }
  /// J_r(xi)^-1 = J_l(-xi)^-1: log(exp(xi) exp(d)) ~ xi + J_r(xi)^-1 d.
  template <class OtherDerived>
  static Matrix6 right_jacobian_inverse(const Eigen::MatrixBase<OtherDerived>& xi) noexcept {
    return left_jacobian_inverse(Vector6(-xi));
  }

  /// The 7 stored scalars: quaternion (x, y, z, w), then translation (x, y, z), as a view; a
  /// write through the mutable form must keep the quaternion unit.
  ///@{
  Eigen::Map<const Coeffs> coeffs() const noexcept { return Eigen::Map<const Coeffs>(data_); }
  Eigen::Map<Coeffs> coeffs() noexcept { return Eigen::Map<Coeffs>(data_); }
  ///@}

 private:
  template <class>
  friend class SE3Base;

  explicit SE3(const Coeffs& c) noexcept { set(c); }
  SE3(T qx, T qy, T qz, T qw, T tx, T ty, T tz) noexcept
      : data_{qx, qy, qz, qw, tx, ty, tz, T(0)} {}

  template <class OtherDerived>
  void set(const Eigen::MatrixBase<OtherDerived>& c) noexcept {
    for (int i = 0; i < 7; ++i) data_[i] = c[i];
    data_[7] = T(0);
  }

  /// SO3::from_matrix(r, tol), its message prefixed with which SE3 factory failed.
  static SO3<T> checked_rotation(const Matrix3& r, T tol, const char* factory) {
    if (!detail::is_rotation_matrix(r, tol)) throw_invalid_rotation_block(r, tol, factory);
    return SO3<T>::from_matrix_unchecked(r);
  }

  /// The error of a rotation block r that fails the rotation test, for SE3::`factory`.
  [[noreturn]] EIGEN_DONT_INLINE static void throw_invalid_rotation_block(const Matrix3& r, T tol,
                                                                          const char* factory) {
    detail::throw_invalid_rotation_matrix<T>(
        r, tol,
        (std::string("rigid::SE3::") + factory + ": the rotation block is not a rotation").c_str());
  }

  /// The tests of from_matrix: every entry finite, the bottom row within tol of
  /// (0, 0, 0, 1), the rotation block a rotation within tol.
  static bool is_valid_transform(const Matrix4& a, T tol) noexcept {
    // All finite <=> the sum of 0 x is 0 (0 inf and 0 NaN are NaN): a few vector
    // operations, where allFinite() tests the 16 entries one branch at a time.
    return (a.array() * T(0)).sum() == T(0) && detail::homogeneous_bottom_row_error(a) <= tol &&
           detail::is_rotation_matrix(a.template topLeftCorner<3, 3>(), tol);
  }

  /// The error of from_matrix for an `a` that fails is_valid_transform: names the first
  /// failed test.
  [[noreturn]] EIGEN_DONT_INLINE static void throw_invalid_transform(const Matrix4& a, T tol) {
    if (!a.allFinite())
      RIGID_THROW(std::invalid_argument,
                  "rigid::SE3::from_matrix: the matrix has a non-finite entry (NaN or inf); "
                  "expected a finite 4x4 homogeneous transform");
    if (!(detail::homogeneous_bottom_row_error(a) <= tol)) {
      std::ostringstream os;
      os << "rigid::SE3::from_matrix: the bottom row is (" << a(3, 0) << ", " << a(3, 1) << ", "
         << a(3, 2) << ", " << a(3, 3) << "); expected (0, 0, 0, 1) within " << tol;
      RIGID_THROW(std::invalid_argument, os.str());
    }
    throw_invalid_rotation_block(a.template topLeftCorner<3, 3>(), tol, "from_matrix");
  }

  static Matrix3 q_block(const Vector3& v, const Vector3& w) noexcept {
    const T t2 = w.squaredNorm();
    const Matrix3 vh = hat(v);
    const Matrix3 wh = hat(w);
    const Matrix3 wv = wh * vh;
    const Matrix3 vw = vh * wh;
    const Matrix3 wvw = wv * wh;
    const T b = detail::t_minus_sin_over_t3(t2);
    const T c = detail::t2_plus_2cos_minus_2_over_2t4(t2);
    const T d = detail::two_t_minus_3sin_plus_tcos_over_2t5(t2);
    return vh / T(2) + b * (wv + vw + wvw) + c * (wh * wv + vw * wh - T(3) * wvw) +
           d * (wvw * wh + wh * wvw);
  }

  /// The 7 scalars (qx, qy, qz, qw, tx, ty, tz), then a zero. The padding gives arrays of
  /// poses a power-of-two stride (64 bytes for double), which compilers vectorise batch loops
  /// over: GCC 12 vectorises no loop over a stride of 7 scalars, and transforms points twice
  /// as fast over a stride of 8.
  T data_[8];
};

/// Geodesic interpolation a exp(t log(a^-1 b)): a at t = 0, b at t = 1, at constant body
/// twist (a screw motion). At a relative half turn the arc is log's choice.
/// With D = a^-1 b, d = log(D), E = exp(t d): J_b = t J_r(t d) J_r^-1(d) and
/// J_a = Ad_E^-1 - t J_r(t d) J_l^-1(d) (J_l^-1(d) = J_r^-1(d) Ad_D^-1 = J_r^-1(d) - ad(d)).
template <class DerivedA, class DerivedB>
SE3<typename DerivedA::Scalar> interpolate(
    const SE3Base<DerivedA>& a, const SE3Base<DerivedB>& b, typename DerivedA::Scalar t,
    OptionalJacobian<typename DerivedA::Scalar, 6, 6> J_a = {},
    OptionalJacobian<typename DerivedA::Scalar, 6, 6> J_b = {}) noexcept {
  using S = typename DerivedA::Scalar;
  if (!J_a && !J_b) return a * SE3<S>::exp(t * (a.inverse() * b).log());
  Matrix6<S> jlog, jexp;
  const Vector6<S> d = (a.inverse() * b).log(jlog);
  const SE3<S> e = SE3<S>::exp(t * d, jexp);
  const Matrix6<S> tj = t * jexp;
  if (J_b) *J_b = tj * jlog;
  if (J_a)
    *J_a = detail::se3_inverse_adjoint<S>(e.rotation().matrix(), e.translation()) -
           tj * (jlog - ad(d));
  return a * e;
}

/// @}

}  // namespace rigid

namespace Eigen {

/// @addtogroup lie_groups
/// @{

/// An SE3 view over 7 scalars (qx, qy, qz, qw, tx, ty, tz) in memory whose quaternion must be unit;
/// writes through the Map edit that memory. `Map(T* data)` views the scalars at data (the memory
/// must outlive the Map); a copy of the Map is another view of the same memory; assigning any SE3
/// (owned, or a Map, const or not) copies the motion into the mapped memory and never rebinds the
/// view; `coeffs()` is the 7 scalars (qx, qy, qz, qw, tx, ty, tz), a writable `Coeffs` =
/// `Eigen::Map<Eigen::Matrix<T, 7, 1>, Options>` (a write through it must keep the quaternion
/// unit). Options (`Eigen::Aligned16`, ...) states the alignment of data, as for any Eigen::Map.
/// See [Groups](docs/groups.md), views over raw memory.
template <class T, int Options>
class Map<rigid::SE3<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<rigid::SE3<T>, Options>, rigid::SE3MutableBase> {
 public:
  /// `Map(T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
  /// Copies an SE3 (owned or a Map) into the mapped memory.
  using Map::MappedCoeffs::operator=;
};

/// A read-only SE3 view over the 7 scalars (qx, qy, qz, qw, tx, ty, tz): `Map(const T* data)` views
/// the scalars at data (the memory must outlive the Map), `coeffs()` is a read-only `Coeffs` =
/// `Eigen::Map<const Eigen::Matrix<T, 7, 1>, Options>`.
template <class T, int Options>
class Map<const rigid::SE3<T>, Options>
    : public rigid::detail::MappedCoeffs<Map<const rigid::SE3<T>, Options>, rigid::SE3Base> {
 public:
  /// `Map(const T* data)`: views the scalars at data.
  using Map::MappedCoeffs::MappedCoeffs;
};

/// @}

}  // namespace Eigen

namespace rigid::detail {
/// The text form "SE3(qw: .., qx: .., qy: .., qz: .., tx: .., ty: .., tz: ..)" (see
/// detail/io.hpp): the quaternion validated as SO3's, the translation finite.
template <class T>
struct text_form<SE3<T>> {
  using Scalar = T;
  static constexpr const char* name = "SE3";
  static constexpr std::array<const char*, 7> labels{"qw", "qx", "qy", "qz", "tx", "ty", "tz"};
  template <class X>
  static std::array<T, 7> values(const X& g) {
    return group_text_fields<7, true>(g);
  }
  static std::optional<SE3<T>> make(const std::array<T, 7>& v, std::string& why) {
    const auto q = text_unit_quaternion(v[1], v[2], v[3], v[0], "SE3", why);
    if (!q || !text_finite_vector(std::array<T, 3>{v[4], v[5], v[6]}, "SE3", "translation", why))
      return std::nullopt;
    return group_from_text_fields<SE3<T>>(*q, v);
  }
};
}  // namespace rigid::detail
