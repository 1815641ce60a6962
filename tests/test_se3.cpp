// Tests of rigid::SE3 (se3.hpp).
//
// Expected values come from mathematics (identities, closed forms of the lecture notes'
// examples) or from independent long-double computations in this file: the matrix
// exponential of hat(xi) by a Taylor series with scaling and squaring, the logarithm by
// Gauss-Newton on that exponential, and derivatives by 5-point central differences. None is
// copied from the library's output.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rigid/rigid.hpp"
#include "test_util.hpp"

// Explicit instantiation: every non-template member compiles for every scalar and storage.
template class rigid::SE3<float>;
template class rigid::SE3<double>;
template class rigid::SE3<long double>;
template class rigid::SE3Base<rigid::SE3<double>>;
template class rigid::SE3MutableBase<rigid::SE3<double>>;
template class Eigen::Map<rigid::SE3<float>>;
template class Eigen::Map<rigid::SE3<double>>;
template class Eigen::Map<const rigid::SE3<float>>;
template class Eigen::Map<const rigid::SE3<double>>;
template class rigid::SE3Base<Eigen::Map<rigid::SE3<double>>>;
template class rigid::SE3Base<Eigen::Map<const rigid::SE3<double>>>;

namespace {

using LD = long double;
using Vector3L = Eigen::Matrix<LD, 3, 1>;
using Vector6L = Eigen::Matrix<LD, 6, 1>;
using Matrix3L = Eigen::Matrix<LD, 3, 3>;
using Matrix4L = Eigen::Matrix<LD, 4, 4>;
using Matrix6L = Eigen::Matrix<LD, 6, 6>;

const LD kPi = 3.141592653589793238462643383279502884L;

using rigid_test::eps;
using rigid_test::expect_invalid_argument;
using rigid_test::pose_matrix_ref;
using rigid_test::skew;

// ------------------------------------------------------------------------------------------
// Independent long-double references.
// ------------------------------------------------------------------------------------------

/// hat(xi) = [[hat(w), v], [0, 0]] for xi = (v, w).
Matrix4L hat_ref(const Vector6L& xi) {
  Matrix4L m = Matrix4L::Zero();
  m.topLeftCorner<3, 3>() = skew(xi.tail<3>());
  m.topRightCorner<3, 1>() = xi.head<3>();
  return m;
}

/// ad(xi) = [[hat(w), hat(v)], [0, hat(w)]].
Matrix6L ad_ref(const Vector6L& xi) {
  Matrix6L m = Matrix6L::Zero();
  m.topLeftCorner<3, 3>() = skew(xi.tail<3>());
  m.topRightCorner<3, 3>() = skew(xi.head<3>());
  m.bottomRightCorner<3, 3>() = skew(xi.tail<3>());
  return m;
}

/// Matrix exponential by scaling and squaring: A / 2^s with infinity norm <= 1/8, Taylor
/// series to 14 terms (remainder < (1/8)^15/15! ~ 3e-26), then s squarings; each squaring at
/// most doubles the relative error, so the result is within ~2^s eps(long double) ~ 1e-17
/// relative for the norms used here (s <= 6).
template <int N>
Eigen::Matrix<LD, N, N> expm_ref(const Eigen::Matrix<LD, N, N>& a) {
  using M = Eigen::Matrix<LD, N, N>;
  LD norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int s = 0;
  while (norm > 0.125L) {
    norm /= 2;
    ++s;
  }
  const M x = a / std::ldexp(1.0L, s);
  M term = M::Identity();
  M sum = M::Identity();
  for (int k = 1; k <= 14; ++k) {
    term = (term * x / LD(k)).eval();
    sum += term;
  }
  for (int i = 0; i < s; ++i) sum = (sum * sum).eval();
  return sum;
}

/// The twist xi with expm(hat(xi)) = target, by Newton's method (chord variant: one
/// Jacobian, at `start`) on the 12 entries of the top 3x4 block, least squares. `start` is
/// within ~1e-15 of the answer, and the central-difference Jacobian (h = 1e-7) is within
/// ~1e-12 of the true one, so each step shrinks the error by ~1e-12: two or three steps reach
/// the residual floor of expm_ref (~1e-18).
Vector6L log_ref(const Matrix4L& target, Vector6L xi) {
  const auto residual = [&](const Vector6L& x) {
    const Matrix4L e = expm_ref<4>(hat_ref(x)) - target;
    Eigen::Matrix<LD, 12, 1> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) r(4 * i + j) = e(i, j);
    return r;
  };
  const LD h = 1e-7L;
  Eigen::Matrix<LD, 12, 6> jac;
  for (int j = 0; j < 6; ++j) {
    const Vector6L d = Vector6L::Unit(j) * h;
    jac.col(j) = (residual(xi + d) - residual(xi - d)) / (2 * h);
  }
  const auto qr = jac.colPivHouseholderQr();
  for (int it = 0; it < 5; ++it) {
    const Vector6L step = qr.solve(-residual(xi));
    xi += step;
    if (step.norm() <= 1e-17L * (1 + xi.norm())) break;
  }
  return xi;
}

/// 5-point central difference of f at 0 along each of 6 directions: for a smooth f the error
/// is h^4 |f^(5)|/30 + (3/2) eps |f|/h per entry. In long double with h = 2^-12: h^4/30 =
/// 1.2e-16 and 1.5 eps/h = 6.7e-16, so the difference is within ~1e-14 for |f^(5)|, |f| <= 10.
template <class F>
Matrix6L diff5(F&& f) {
  const LD h = std::ldexp(1.0L, -12);
  Matrix6L j;
  for (int k = 0; k < 6; ++k) {
    const Vector6L e = Vector6L::Unit(k) * h;
    j.col(k) =
        (-f(Vector6L(2 * e)) + 8 * f(e) - 8 * f(Vector6L(-e)) + f(Vector6L(-2 * e))) / (12 * h);
  }
  return j;
}
constexpr LD kDiffError = 1e-14L;

// ------------------------------------------------------------------------------------------
// Random inputs (fixed seeds).
// ------------------------------------------------------------------------------------------

Vector3L random_unit(std::mt19937& gen) { return rigid_test::random_unit<LD>(gen); }

/// v uniform in [-1, 1]^3, w = angle u with u uniform on the sphere and angle uniform in
/// [0, max_angle].
template <class T>
rigid::Vector6<T> random_twist(std::mt19937& gen, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> a(0.0, max_angle);
  const Vector3L w = random_unit(gen) * LD(a(gen));
  rigid::Vector6<T> xi;
  xi << T(u(gen)), T(u(gen)), T(u(gen)), T(w(0)), T(w(1)), T(w(2));
  return xi;
}

template <class M>
LD max_abs(const M& m) {
  return m.cwiseAbs().maxCoeff();
}

template <class T, int R, int C>
Eigen::Matrix<LD, R, C> wide(const Eigen::Matrix<T, R, C>& m) {
  return m.template cast<LD>();
}

// ------------------------------------------------------------------------------------------
// The typed SE3 suite.
// ------------------------------------------------------------------------------------------

template <class T>
class SE3Test : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
/// Names the typed instantiations SE3Test/float, SE3Test/double.
struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    return sizeof(T) == sizeof(float) ? "float" : "double";
  }
};
TYPED_TEST_SUITE(SE3Test, Scalars, ScalarNames);

TYPED_TEST(SE3Test, DefaultIsIdentityAndLayoutIsQuaternionThenTranslation) {
  using T = TypeParam;
  const rigid::SE3<T> id;
  EXPECT_EQ(id.matrix(), rigid::Matrix4<T>::Identity());
  EXPECT_EQ(rigid::SE3<T>::identity().coeffs(), id.coeffs());
  const rigid::SO3<T> r = rigid::SO3<T>::rot_y(T(0.4));
  const rigid::Vector3<T> t(T(1.5), T(-2), T(0.25));
  const rigid::SE3<T> g(r, t);
  const T* d = g.data();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d[i], r.coeffs()[i]) << i;  // x y z w
  EXPECT_EQ(d[1], std::sin(T(0.2)));
  EXPECT_EQ(d[3], std::cos(T(0.2)));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(d[4 + i], t(i)) << i;
  EXPECT_EQ(rigid::SE3<T>::num_parameters, 7);
  EXPECT_EQ(rigid::SE3<T>::DoF, 6);
}

TYPED_TEST(SE3Test, GroupAxioms) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  std::mt19937 gen(1);
  const T tol = 64 * eps<T>();
  for (int i = 0; i < 100; ++i) {
    const G a = G::random(gen, T(2)), b = G::random(gen, T(2)), c = G::random(gen, T(2));
    EXPECT_TRUE(((a * b) * c).is_approx(a * (b * c), tol));
    EXPECT_TRUE((a * G()).is_approx(a, tol));
    EXPECT_TRUE((G() * a).is_approx(a, tol));
    EXPECT_TRUE((a * a.inverse()).is_approx(G(), tol));
    EXPECT_TRUE((a.inverse() * a).is_approx(G(), tol));
    // Composition is the product of homogeneous matrices; the inverse is the matrix inverse.
    const Matrix4L ma = pose_matrix_ref(a), mb = pose_matrix_ref(b);
    EXPECT_LE(max_abs(pose_matrix_ref(a * b) - ma * mb), 16 * eps<T>() * 8) << i;
    EXPECT_LE(max_abs(pose_matrix_ref(a.inverse()) - Matrix4L(ma.inverse())), 16 * eps<T>() * 4)
        << i;
    EXPECT_LE(max_abs(wide(a.matrix()) - ma), 8 * eps<T>() * 2) << i;
    // The rotation part of a product is SO3's product.
    EXPECT_TRUE(
        (a * b).rotation().is_approx(rigid::SO3<T>(a.rotation()) * b.rotation(), 4 * eps<T>()));
  }
  // Long chains of products keep a unit quaternion (no drift of |q|).
  G chain;
  const G step = G::random(gen, T(0.1));
  for (int i = 0; i < 20000; ++i) chain = chain * step;
  EXPECT_NEAR(chain.rotation().coeffs().norm(), T(1), 4 * eps<T>());
}

TYPED_TEST(SE3Test, ExpMatchesMatrixExponentialOfHat) {
  using T = TypeParam;
  std::mt19937 gen(2);
  for (double max_angle : {1e-6, 0.1, 1.0, 3.1, 10.0}) {
    for (int i = 0; i < 50; ++i) {
      const rigid::Vector6<T> xi = random_twist<T>(gen, max_angle);
      const Matrix4L ref = expm_ref<4>(hat_ref(wide(xi)));
      // Entries of R are <= 1, those of t <= |v| (1 + |w|): a few roundings of each.
      const LD scale = 1 + xi.template tail<3>().norm();
      EXPECT_LE(max_abs(pose_matrix_ref(rigid::SE3<T>::exp(xi)) - ref), 8 * eps<T>() * scale)
          << "max_angle " << max_angle << " xi " << xi.transpose();
      // The rotation part is SO3's exp.
      EXPECT_TRUE(rigid::SE3<T>::exp(xi).rotation().is_approx(
          rigid::SO3<T>::exp(xi.template tail<3>()), 4 * eps<T>()));
    }
  }
}

TYPED_TEST(SE3Test, ExpLogRoundTrips) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  std::mt19937 gen(3);
  for (int i = 0; i < 200; ++i) {
    const rigid::Vector6<T> xi = random_twist<T>(gen, 3.1);
    EXPECT_LE(max_abs(wide(G::exp(xi).log()) - wide(xi)), 32 * eps<T>()) << xi.transpose();
    const G g = G::random(gen, T(3));
    EXPECT_TRUE(G::exp(g.log()).is_approx(g, 32 * eps<T>()));
    EXPECT_LE(g.log().template tail<3>().norm(), rigid::pi<T>() * (1 + eps<T>()));
  }
  // At exactly a half turn (quaternion w = 0) the rotation part is SO3's log and exp(log T)
  // is still T.
  std::array<T, 7> buf = {T(0.6), T(0), T(-0.8), T(0), T(1), T(-2), T(0.5)};
  const Eigen::Map<const G> half(buf.data());
  const rigid::Vector6<T> xi = half.log();
  const rigid::Vector3<T> w = half.rotation().log();
  EXPECT_EQ(xi.template tail<3>(), w);
  EXPECT_NEAR(w.norm(), rigid::pi<T>(), 4 * eps<T>());
  EXPECT_TRUE(G::exp(xi).is_approx(half, 32 * eps<T>()));
}

TYPED_TEST(SE3Test, HatVeeAdAndLieBracket) {
  using T = TypeParam;
  std::mt19937 gen(4);
  for (int i = 0; i < 50; ++i) {
    const rigid::Vector6<T> a = random_twist<T>(gen, 3.0), b = random_twist<T>(gen, 3.0);
    EXPECT_EQ(rigid::vee(rigid::hat(a)), a);
    EXPECT_EQ(wide(rigid::Matrix4<T>(rigid::hat(a))), hat_ref(wide(a)));
    EXPECT_EQ(wide(rigid::Matrix6<T>(rigid::ad(a))), ad_ref(wide(a)));
    const Matrix4L ha = hat_ref(wide(a)), hb = hat_ref(wide(b));
    const Matrix4L comm = ha * hb - hb * ha;
    Vector6L expected;
    expected << comm.topRightCorner<3, 1>(), comm(2, 1), comm(0, 2), comm(1, 0);
    EXPECT_LE(max_abs(wide(rigid::lie_bracket(a, b)) - expected), 16 * eps<T>());
    EXPECT_LE(max_abs(wide(rigid::Vector6<T>(rigid::ad(a) * b)) - expected), 16 * eps<T>());
  }
}

TYPED_TEST(SE3Test, AdjointIdentities) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  std::mt19937 gen(5);
  for (int i = 0; i < 50; ++i) {
    const G a = G::random(gen, T(2)), b = G::random(gen, T(2));
    const rigid::Vector6<T> xi = random_twist<T>(gen, 3.0);
    // Ad_T xi = vee(T hat(xi) T^-1), with the right side in long double.
    const Matrix4L ma = pose_matrix_ref(a);
    const Matrix4L conj = ma * hat_ref(wide(xi)) * ma.inverse();
    Vector6L expected;
    expected << conj.topRightCorner<3, 1>(), conj(2, 1), conj(0, 2), conj(1, 0);
    const LD tol = 32 * eps<T>() * 8;
    EXPECT_LE(max_abs(wide(rigid::Vector6<T>(a.adjoint() * xi)) - expected), tol);
    EXPECT_LE(max_abs(wide(a.apply_adjoint(xi)) - expected), tol);
    // Ad is a homomorphism, Ad_{T^-1} = Ad_T^-1, and T exp(xi) T^-1 = exp(Ad_T xi).
    EXPECT_LE(max_abs(wide((a * b).adjoint()) - wide(a.adjoint()) * wide(b.adjoint())), tol);
    EXPECT_LE(max_abs(wide(a.inverse().adjoint()) - Matrix6L(wide(a.adjoint()).inverse())), tol);
    EXPECT_TRUE((a * G::exp(xi) * a.inverse()).is_approx(G::exp(a.apply_adjoint(xi)), T(tol)));
    // exp(ad(xi)) = Ad_exp(xi), with the matrix exponential in long double.
    const Matrix6L ref = expm_ref<6>(ad_ref(wide(xi)));
    EXPECT_LE(max_abs(wide(G::exp(xi).adjoint()) - ref), tol);
  }
}

TYPED_TEST(SE3Test, JacobiansMatchCentralDifferences) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  using GL = rigid::SE3<LD>;
  std::mt19937 gen(6);
  // Differences in long double (kDiffError), against Jacobians computed in T: a few dozen
  // roundings of entries of size <= |J|.
  for (double angle : {0.0, 1e-9, 1e-5, 0.3, 1.5, 2.5, 3.0}) {
    for (int i = 0; i < 5; ++i) {
      rigid::Vector6<T> xi = random_twist<T>(gen, 1.0);
      const Vector3L u = random_unit(gen) * LD(angle);
      xi.template tail<3>() = u.cast<T>();
      const Vector6L x = wide(xi);
      const GL e = GL::exp(x);
      const Matrix6L jr = diff5([&](const Vector6L& d) {
        return Vector6L((e.inverse() * GL::exp(Vector6L(x + d))).log());
      });
      const Matrix6L jl = diff5([&](const Vector6L& d) {
        return Vector6L((GL::exp(Vector6L(x + d)) * e.inverse()).log());
      });
      const Matrix6L jr_inv =
          diff5([&](const Vector6L& d) { return Vector6L((e * GL::exp(d)).log()); });
      const Matrix6L jl_inv =
          diff5([&](const Vector6L& d) { return Vector6L((GL::exp(d) * e).log()); });
      const auto tol = [&](const Matrix6L& j) {
        return kDiffError * (1 + max_abs(j)) + 32 * eps<T>() * (1 + max_abs(j));
      };
      const std::string where = "angle " + std::to_string(angle);
      EXPECT_LE(max_abs(wide(G::right_jacobian(xi)) - jr), tol(jr)) << where;
      EXPECT_LE(max_abs(wide(G::left_jacobian(xi)) - jl), tol(jl)) << where;
      EXPECT_LE(max_abs(wide(G::right_jacobian_inverse(xi)) - jr_inv), tol(jr_inv)) << where;
      EXPECT_LE(max_abs(wide(G::left_jacobian_inverse(xi)) - jl_inv), tol(jl_inv)) << where;
    }
  }
}

TYPED_TEST(SE3Test, JacobianIdentities) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  using M6 = rigid::Matrix6<T>;
  std::mt19937 gen(7);
  for (double max_angle : {1e-6, 1.0, 3.1}) {
    for (int i = 0; i < 30; ++i) {
      const rigid::Vector6<T> xi = random_twist<T>(gen, max_angle);
      const M6 jl = G::left_jacobian(xi), jr = G::right_jacobian(xi);
      const T tol = 64 * eps<T>() * (1 + jl.cwiseAbs().maxCoeff());
      EXPECT_LE((jl - G::exp(xi).adjoint() * jr).cwiseAbs().maxCoeff(), 2 * tol);
      EXPECT_LE((jr * G::right_jacobian_inverse(xi) - M6::Identity()).cwiseAbs().maxCoeff(), tol);
      EXPECT_LE((jl * G::left_jacobian_inverse(xi) - M6::Identity()).cwiseAbs().maxCoeff(), tol);
      EXPECT_EQ(jr, G::left_jacobian(rigid::Vector6<T>(-xi)));
      // exp(xi) = (exp(w), J_l(w) v): the top-left block applied to v is the translation.
      const rigid::Vector3<T> t = jl.template topLeftCorner<3, 3>() * xi.template head<3>();
      EXPECT_LE((t - G::exp(xi).translation()).cwiseAbs().maxCoeff(), 16 * eps<T>());
    }
  }
  // At w = 0: J_l = [[I, hat(v)/2], [0, I]] and J_l^-1 = [[I, -hat(v)/2], [0, I]] exactly.
  rigid::Vector6<T> xi;
  xi << T(0.5), T(-1.25), T(2), T(0), T(0), T(0);
  M6 expected = M6::Identity();
  expected.template topRightCorner<3, 3>() = rigid::hat(xi.template head<3>()) / T(2);
  EXPECT_EQ(G::left_jacobian(xi), expected);
  expected.template topRightCorner<3, 3>() *= T(-1);
  EXPECT_EQ(G::left_jacobian_inverse(xi), expected);
}

TYPED_TEST(SE3Test, PointsAndFreeVectors) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  using V3 = rigid::Vector3<T>;
  using V4 = rigid::Vector4<T>;
  // A translation moves points and leaves free vectors unchanged.
  const V3 d(T(1), T(-3), T(1));
  const G shift = G::from_translation(d);
  const V3 v(T(0.25), T(4), T(-7));
  EXPECT_EQ(shift.transform_vector(v), v);
  EXPECT_EQ(shift * V4(v(0), v(1), v(2), T(0)), V4(v(0), v(1), v(2), T(0)));
  EXPECT_EQ(shift * v, v + d);
  EXPECT_EQ(shift * V4(v(0), v(1), v(2), T(1)), V4(v(0) + d(0), v(1) + d(1), v(2) + d(2), T(1)));
  // The difference of two transformed points is the transformed difference vector.
  std::mt19937 gen(8);
  for (int i = 0; i < 20; ++i) {
    const G g = G::random(gen, T(2));
    const V3 p = g.translation() + V3(T(1), T(2), T(3)), q(T(-1), T(0.5), T(2));
    EXPECT_LE(((g * p - g * q) - g.transform_vector(p - q)).cwiseAbs().maxCoeff(), 32 * eps<T>());
    const V4 ph = g * V4(p(0), p(1), p(2), T(1));
    EXPECT_LE((ph.template head<3>() - g * p).cwiseAbs().maxCoeff(), 8 * eps<T>());
    EXPECT_EQ(ph(3), T(1));
    const V4 vh = g * V4(q(0), q(1), q(2), T(0));
    EXPECT_EQ(vh.template head<3>(), g.transform_vector(q));
    EXPECT_EQ(vh(3), T(0));
    // The inverse maps q' back to R^T (q' - t).
    const V3 back = g.rotation().inverse() * (p - g.translation());
    EXPECT_LE((g.inverse() * p - back).cwiseAbs().maxCoeff(), 32 * eps<T>());
  }
}

TYPED_TEST(SE3Test, WorkedExampleForwardAndBackward) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  using V3 = rigid::Vector3<T>;
  // R = Rot(x, pi/4), d = (1, -3, 1): q' = R (1, 2, 1) + d = (2, -3 + 1/sqrt2, 1 + 3/sqrt2).
  const G g(rigid::SO3<T>::rot_x(rigid::pi<T>() / 4), V3(T(1), T(-3), T(1)));
  const LD r = std::sqrt(0.5L);
  const Vector3L expected(2, -3 + r, 1 + 3 * r);  // (2, -2.2928932..., 3.1213203...)
  const V3 q = g * V3(T(1), T(2), T(1));
  EXPECT_LE(max_abs(wide(q) - expected), 8 * eps<T>());
  EXPECT_NEAR(q(1), T(-2.29289), T(1e-5));
  EXPECT_NEAR(q(2), T(3.12132), T(1e-5));
  // Backwards: p = R^T (q' - d) = (1, 2, 1).
  const V3 p = g.inverse() * q;
  EXPECT_LE(max_abs(wide(p) - Vector3L(1, 2, 1)), 16 * eps<T>());
  const V3 p_from_exact = g.inverse() * expected.cast<T>();
  EXPECT_LE(max_abs(wide(p_from_exact) - Vector3L(1, 2, 1)), 16 * eps<T>());
}

TYPED_TEST(SE3Test, MatrixIsometryAndFactories) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  std::mt19937 gen(9);
  for (int i = 0; i < 20; ++i) {
    const G g = G::random(gen, T(5));
    const rigid::Matrix4<T> m = g.matrix();
    EXPECT_EQ(m.row(3), (rigid::Vector4<T>(T(0), T(0), T(0), T(1)).transpose()));
    EXPECT_EQ(g.matrix3x4(), (m.template topRows<3>()));
    EXPECT_TRUE(G::from_matrix(m).is_approx(g, 8 * eps<T>()));
    EXPECT_TRUE(G::from_matrix_unchecked(m).is_approx(g, 8 * eps<T>()));
    const auto iso = g.to_isometry();
    EXPECT_EQ(iso.matrix(), m);
    EXPECT_TRUE(G::from_isometry(iso).is_approx(g, 8 * eps<T>()));
    const rigid::Vector3<T> p(T(0.3), T(-1), T(2));
    EXPECT_LE((iso * p - g * p).cwiseAbs().maxCoeff(), 32 * eps<T>());
    // transform_points agrees with the point-by-point product.
    Eigen::Matrix<T, 3, Eigen::Dynamic> pts = Eigen::Matrix<T, 3, Eigen::Dynamic>::Random(3, 9);
    const auto out = g.transform_points(pts);
    for (int k = 0; k < 9; ++k)
      EXPECT_LE((out.col(k) - g * rigid::Vector3<T>(pts.col(k))).cwiseAbs().maxCoeff(),
                32 * eps<T>());
    // In place (out aliases points), as documented.
    g.transform_points(pts, pts);
    EXPECT_EQ(pts, out);
  }
  // Elementary rotations: Rot(z, t) = [[c, -s, 0], [s, c, 0], [0, 0, 1]] etc., no translation.
  const T a = T(0.7);
  const T c = std::cos(a), s = std::sin(a);
  rigid::Matrix3<T> rz, rx, ry;
  rz << c, -s, 0, s, c, 0, 0, 0, 1;
  rx << 1, 0, 0, 0, c, -s, 0, s, c;
  ry << c, 0, s, 0, 1, 0, -s, 0, c;
  EXPECT_LE((G::rot_z(a).matrix().template topLeftCorner<3, 3>() - rz).cwiseAbs().maxCoeff(),
            4 * eps<T>());
  EXPECT_LE((G::rot_x(a).matrix().template topLeftCorner<3, 3>() - rx).cwiseAbs().maxCoeff(),
            4 * eps<T>());
  EXPECT_LE((G::rot_y(a).matrix().template topLeftCorner<3, 3>() - ry).cwiseAbs().maxCoeff(),
            4 * eps<T>());
  EXPECT_EQ(G::rot_z(a).translation(), rigid::Vector3<T>::Zero());
  EXPECT_EQ(G::from_rotation(rigid::SO3<T>::rot_z(a)).coeffs(), G::rot_z(a).coeffs());
}

TYPED_TEST(SE3Test, FromMatrixRejectsBadInput) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  using M4 = rigid::Matrix4<T>;
  M4 bottom = M4::Identity();
  bottom(3, 2) = T(1);  // bottom row (0 0 1 1)
  expect_invalid_argument([&] { G::from_matrix(bottom); },
                          {"rigid::SE3::from_matrix", "bottom row", "(0, 0, 1, 1)", "expected"});
  M4 nan = M4::Identity();
  nan(1, 3) = std::numeric_limits<T>::quiet_NaN();
  expect_invalid_argument([&] { G::from_matrix(nan); }, {"rigid::SE3::from_matrix", "non-finite"});
  M4 inf = M4::Identity();
  inf(0, 0) = std::numeric_limits<T>::infinity();
  expect_invalid_argument([&] { G::from_matrix(inf); }, {"non-finite"});
  // A NaN off the bottom row's corner passes the max-norm bottom-row test (comparisons with
  // NaN are false): only the finiteness test can catch it.
  M4 nan_bottom = M4::Identity();
  nan_bottom(3, 1) = std::numeric_limits<T>::quiet_NaN();
  expect_invalid_argument([&] { G::from_matrix(nan_bottom); }, {"non-finite"});
  EXPECT_FALSE(G::try_from_matrix(nan_bottom).has_value());
  M4 scaled = M4::Identity();
  scaled.template topLeftCorner<3, 3>() *= T(2);
  expect_invalid_argument([&] { G::from_matrix(scaled); },
                          {"rigid::SE3::from_matrix", "rotation block", "not a rotation"});
  M4 reflection = M4::Identity();
  reflection(2, 2) = T(-1);
  expect_invalid_argument([&] { G::from_matrix(reflection); }, {"rotation block"});
  Eigen::Transform<T, 3, Eigen::Isometry> iso(reflection);
  expect_invalid_argument([&] { G::from_isometry(iso); },
                          {"rigid::SE3::from_isometry", "rotation block"});
  // Within the tolerance the matrix is accepted.
  M4 near_ok = M4::Identity();
  near_ok(3, 2) = rigid::default_tolerance<T>() / 2;
  EXPECT_NO_THROW(G::from_matrix(near_ok));
}

TYPED_TEST(SE3Test, TryFromMatrixAgreesWithFromMatrix) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  using M4 = rigid::Matrix4<T>;
  M4 good = M4::Identity();
  good.template topLeftCorner<3, 3>() = rigid::SO3<T>::rot_x(T(0.7)).matrix();
  good.template topRightCorner<3, 1>() = rigid::Vector3<T>(T(1e30), T(-2), T(0.5));
  M4 bottom = good, nan = good, reflection = good, near_ok = good;
  bottom(3, 1) = T(0.5);
  nan(1, 3) = std::numeric_limits<T>::quiet_NaN();
  reflection.col(1) = -reflection.col(1);
  reflection(3, 1) = T(0);  // only the rotation block is wrong
  near_ok(3, 0) = rigid::default_tolerance<T>() / 2;
  for (const M4& m : {good, bottom, nan, reflection, near_ok}) {
    bool threw = false;
    G thrown;
    try {
      thrown = G::from_matrix(m);
    } catch (const std::invalid_argument&) {
      threw = true;
    }
    const auto tried = G::try_from_matrix(m);
    ASSERT_EQ(tried.has_value(), !threw) << m;
    if (tried) {
      EXPECT_EQ(tried->coeffs(), thrown.coeffs());
    }
  }
  const auto g = G::try_from_matrix(good);
  ASSERT_TRUE(g.has_value());
  EXPECT_TRUE((g->translation() == good.template topRightCorner<3, 1>()));  // copied, exactly
  EXPECT_FALSE(G::try_from_matrix(bottom).has_value());
  EXPECT_TRUE(G::try_from_matrix(bottom, T(0.6)).has_value());
  EXPECT_FALSE(G::try_from_matrix(reflection).has_value());
  EXPECT_FALSE(G::try_from_matrix(nan).has_value());
}

TYPED_TEST(SE3Test, MapsEditTheMemoryTheyWrap) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  std::mt19937 gen(10);
  const G a = G::random(gen), b = G::random(gen);
  std::array<T, 14> buf;
  buf.fill(T(-9));
  Eigen::Map<G> m(buf.data() + 7);
  m = a;
  for (int i = 0; i < 7; ++i) EXPECT_EQ(buf[std::size_t(7 + i)], a.coeffs()[i]);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(buf[i], T(-9));  // the neighbour is untouched
  // Writes through the rotation and translation views.
  m.translation() = rigid::Vector3<T>(T(1), T(2), T(3));
  EXPECT_EQ(buf[11], T(1));
  EXPECT_EQ(buf[12], T(2));
  EXPECT_EQ(buf[13], T(3));
  m.rotation() = rigid::SO3<T>::rot_z(T(0.5));
  EXPECT_EQ(buf[9], std::sin(T(0.25)));
  EXPECT_EQ(buf[10], std::cos(T(0.25)));
  // A const Map reads the same memory; a plain copy does not follow later writes.
  const Eigen::Map<const G> c(buf.data() + 7);
  const G copy = c;
  EXPECT_EQ(c.log(), copy.log());
  m = b;
  EXPECT_EQ(c.coeffs(), b.coeffs());
  EXPECT_NE(copy.coeffs(), b.coeffs());
  // Aliased in-place products.
  m *= m;
  EXPECT_TRUE(G(m).is_approx(b * b, 8 * eps<T>()));
  m = m * c;
  EXPECT_TRUE(G(m).is_approx(b * b * b * b, 64 * eps<T>()));
  // Maps compose with plain poses and the result is plain.
  const G mixed = a * c;
  EXPECT_TRUE(mixed.is_approx(a * G(c), 0));
  // A Map over the data of an SE3 sees the same motion.
  G d = a;
  Eigen::Map<G>(d.data()).translation() *= T(2);
  EXPECT_EQ(d.translation(), (T(2) * a.translation()).eval());
}

TYPED_TEST(SE3Test, CastIsApproxRandomAndInterpolate) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  std::mt19937 gen(11);
  const G a = G::random(gen, T(3)), b = G::random(gen, T(3));
  // cast
  EXPECT_TRUE(a.template cast<LD>().template cast<T>().is_approx(a, 0));
  EXPECT_TRUE(
      a.template cast<float>().is_approx(a.template cast<double>().template cast<float>(), 0));
  // is_approx: q and -q are the same motion; a translation change of 1e-3 is not small.
  G neg = a;
  for (int i = 0; i < 4; ++i) neg.data()[i] = -neg.data()[i];
  EXPECT_TRUE(neg.is_approx(a, 0));
  G moved = a;
  moved.translation()(0) += T(1e-3);
  EXPECT_FALSE(moved.is_approx(a));
  EXPECT_FALSE((a * G::rot_x(T(1e-3))).is_approx(a));
  // random: unit quaternion, translation inside the box, reproducible from the seed.
  std::mt19937 g1(12), g2(12);
  for (int i = 0; i < 50; ++i) {
    const G r1 = G::random(g1, T(0.5)), r2 = G::random(g2, T(0.5));
    EXPECT_EQ(r1.coeffs(), r2.coeffs());
    EXPECT_NEAR(r1.rotation().coeffs().norm(), T(1), 4 * eps<T>());
    EXPECT_LE(r1.translation().cwiseAbs().maxCoeff(), T(0.5));
  }
  // interpolate: the ends, and the midpoint halves the relative motion.
  EXPECT_TRUE(rigid::interpolate(a, b, T(0)).is_approx(a, 16 * eps<T>()));
  EXPECT_TRUE(rigid::interpolate(a, b, T(1)).is_approx(b, 128 * eps<T>()));
  const G mid = rigid::interpolate(a, b, T(0.5));
  const G half = a.inverse() * mid;
  EXPECT_TRUE((half * half).is_approx(a.inverse() * b, 128 * eps<T>()));
}

/// Coefficients against 25-digit values (mpmath, 150 digits) of the closed forms, at t exact in
/// float: cos(t/2), sin(t/2)/(t/2), (1 - cos t)/t^2, (t - sin t)/t^3,
/// (1 - (t/2) cot(t/2))/t^2, (t^2 + 2 cos t - 2)/(2 t^4), (2 t - 3 sin t + t cos t)/(2 t^5).
TYPED_TEST(SE3Test, CoefficientKernelsMatchHighPrecisionValues) {
  using T = TypeParam;
  struct Row {
    LD t, cos_half, sinc_half, a, b, c, q3, q4;
  };
  const Row rows[] = {
      {std::ldexp(1.0L, -30), 0.9999999999999999998915798L, 0.9999999999999999999638599L,
       0.4999999999999999999638599L, 0.1666666666666666666594387L, 0.083333333333333333334538L,
       0.041666666666666666665462L, 0.008333333333333333332989142L},
      {std::ldexp(1.0L, -14), 0.9999999995343387127284008L, 0.9999999998447795709046483L,
       0.499999999844779570916695L, 0.1666666666356225808489042L, 0.08333333333850734763721158L,
       0.04166666666149265236359153L, 0.008333333331855043532471114L},
      {std::ldexp(1.0L, -7), 0.999992370615170021884588L, 0.9999974568704298379922122L,
       0.4999974568736635919975284L, 0.1666661580411037276072413L, 0.08333341810450687156027819L,
       0.04166658189570871249434744L, 0.008333309113064031808386398L},
      {0.5L, 0.9689124217106447841445954L, 0.9896158370180917183873948L,
       0.4896697524385091355348737L, 0.1645956911663759978136965L, 0.08368263535405989495947889L,
       0.04132099024596345786050532L, 0.00823464212123771581243177L},
      {1.0L, 0.8775825618903727161162816L, 0.9588510772084060005465759L,
       0.4596976941318602825990634L, 0.1585290151921034933474977L, 0.08475613914377404036599028L,
       0.04030230586813971740093661L, 0.007944675722225098721714821L},
      {1.9375L, 0.5663301963933086979878265L, 0.8507648461074959904214721L,
       0.3619004116861556677423189L, 0.1380391898757244522979339L, 0.08906140499526449921273613L,
       0.03678823580472856301557374L, 0.006955042889126185443693844L},
      {2.125L, 0.4866896677019633308680654L, 0.8221881742748904660966455L,
       0.3379966969587388284077922L, 0.1328386459623351458944472L, 0.09036525877529376496436239L,
       0.03587616399529659163287646L, 0.006701092421122946355770186L},
      {3.0L, 0.07073720166770291008818985L, 0.6649966577360362872944822L,
       0.221110277400049495252397L, 0.1058844441459308436258983L, 0.09929197039400236964628096L,
       0.030987746955550056083067L, 0.005363503057652390868072114L},
      {3.140625L, 0.0004838267760202486938048763L, 0.6368158458624118150086983L,
       0.2027672107707295215846249L, 0.1013523919543570553622729L, 0.1013066019606544216462544L,
       0.0301345388649561119672626L, 0.005134572127153181553439086L},
      {5.0L, -0.8011436155469337148335028L, 0.2393888576415825976207419L,
       0.02865351258147094942133443L, 0.04767139419730510775114524L, 0.1738648128304151360210887L,
       0.01885385949674116202314662L, 0.002287213400208887476642025L},
  };
  const auto rel = [](T x, LD ref) { return std::abs((LD(x) - ref) / ref); };
  for (const Row& r : rows) {
    const T t = T(r.t);
    const T t2 = t * t;  // exact: every t above has few significant bits
    ASSERT_EQ(LD(t2), r.t * r.t);
    T cos_half, sinc_half, a, b;
    rigid::detail::se3_exp_coefficients(t2, cos_half, sinc_half, a, b);
    const LD u = eps<T>();
    EXPECT_LE(std::abs(LD(cos_half) - r.cos_half), 2 * u) << "t " << double(r.t);
    EXPECT_LE(rel(sinc_half, r.sinc_half), 4 * u) << "t " << double(r.t);
    EXPECT_LE(rel(a, r.a), 8 * u) << "t " << double(r.t);
    EXPECT_LE(rel(b, r.b), 8 * u) << "t " << double(r.t);
    const T h = t / 2;
    const T h_cot_h = h * std::cos(h) / std::sin(h);
    EXPECT_LE(rel(rigid::detail::inverse_jacobian_coefficient_from_cot(t2, h_cot_h), r.c), 8 * u)
        << "t " << double(r.t);
    EXPECT_LE(rel(rigid::detail::t2_plus_2cos_minus_2_over_2t4(t2), r.q3), 8 * u)
        << "t " << double(r.t);
    EXPECT_LE(rel(rigid::detail::two_t_minus_3sin_plus_tcos_over_2t5(t2), r.q4), 16 * u)
        << "t " << double(r.t);
  }
}

/// The accuracy table: relative error of log(exp(xi)) for |v| = 1 and the listed |w|, with the
/// exp and log also measured separately against the long-double references. The bound is
/// 1e-14 in double (and the same 45 epsilon in float).
TYPED_TEST(SE3Test, LogExpAccuracyTable) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  const LD bound = 1e-14L / eps<double>() * eps<T>();
  const LD angles[] = {0.0L, 1e-10L, 1e-7L,       1e-5L,       1e-3L,
                       1.0L, 3.0L,   kPi - 1e-4L, kPi - 1e-7L, kPi - 1e-10L};
  const char* labels[] = {"0", "1e-10", "1e-7",    "1e-5",    "1e-3",
                          "1", "3",     "pi-1e-4", "pi-1e-7", "pi-1e-10"};
  std::mt19937 gen(13);
  std::ostringstream table;
  table << "SE3<" << (sizeof(T) == 4 ? "float" : "double")
        << "> relative errors (max over samples), |v| = 1:\n"
        << "   |w|       |w| used (max)          log(exp(xi))   exp vs expm    log vs ref\n";
  for (int row = 0; row < 10; ++row) {
    const LD angle = angles[row];
    LD worst_round_trip = 0, worst_exp = 0, worst_log = 0, used = 0;
    for (int i = 0; i < 60; ++i) {
      const Vector3L u = random_unit(gen), vu = random_unit(gen);
      rigid::Vector6<T> xi;
      xi << vu.cast<T>(), (u * angle).cast<T>();
      // Within a few ulp of pi the round trip is ill-conditioned: log is discontinuous at pi
      // and exp's rounding (an ulp of the angle) may carry the rotation across the half turn.
      // Double keeps the listed |w| (pi - 1e-10 is 2e5 ulp below pi); float, which cannot hold
      // pi - 1e-7 or pi - 1e-10, uses pi (1 - 16 eps) for them instead.
      LD norm = wide(xi).template tail<3>().norm();
      if (norm > kPi * (1 - 16 * eps<T>())) {
        xi.template tail<3>() = (u * (kPi * (1 - 16 * eps<T>()))).template cast<T>();
        norm = wide(xi).template tail<3>().norm();
      }
      used = std::max(used, norm);
      ASSERT_LT(norm, kPi);
      const Vector6L x = wide(xi);
      const G g = G::exp(xi);
      const rigid::Vector6<T> back = g.log();
      worst_round_trip = std::max(worst_round_trip, (wide(back) - x).norm() / x.norm());
      const Matrix4L m = pose_matrix_ref(g);
      worst_exp = std::max(worst_exp, max_abs(m - expm_ref<4>(hat_ref(x))) /
                                          std::max(LD(1), x.template head<3>().norm()));
      const Vector6L ref = log_ref(m, x);
      worst_log = std::max(worst_log, (wide(back) - ref).norm() / ref.norm());
    }
    table << "   " << std::left << std::setw(10) << labels[row] << std::setprecision(17)
          << std::setw(24) << double(used) << std::setprecision(3) << std::setw(15)
          << double(worst_round_trip) << std::setw(15) << double(worst_exp) << double(worst_log)
          << "\n";
    EXPECT_LE(worst_round_trip, bound) << "|w| = " << double(angle);
    EXPECT_LE(worst_exp, bound) << "|w| = " << double(angle);
    EXPECT_LE(worst_log, bound) << "|w| = " << double(angle);
  }
  std::cout << table.str();
}

}  // namespace
