// Tests of rigid::Sim3 (sim3.hpp).
//
// Expected values come from mathematics: Eade's coefficients A, B, C of Sim3's exp ("Lie
// groups for 2D and 3D transformations") as long double Gauss-Legendre quadratures of their
// defining integrals A = int_0^1 e^(s u) sin(u t)/t du, B = int_0^1 e^(s u) (1 - cos(u t))/t^2 du,
// C = int_0^1 e^(s u) du (integrands written without cancellation), and as long double closed
// forms where those do not cancel; SE3's closed forms at sigma = 0; the group laws of
// p -> s R p + t. None is copied from the library's output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "rigid/rigid.hpp"
#include "test_util.hpp"

// Explicit instantiation: every non-template member compiles for every scalar and storage.
template class rigid::Sim3<float>;
template class rigid::Sim3<double>;
template class rigid::Sim3<long double>;
template class Eigen::Map<rigid::Sim3<double>>;
template class Eigen::Map<const rigid::Sim3<double>>;

namespace {

using LD = long double;
using rigid_test::eps;
using rigid_test::expect_invalid_argument;

/// Gauss-Legendre nodes and weights on [0, 1] (n points, Newton on P_n in long double).
struct GaussLegendre {
  std::vector<LD> x, w;
  explicit GaussLegendre(int n) {
    const LD pi = 3.141592653589793238462643383279502884L;
    for (int i = 1; i <= n; ++i) {
      LD z = std::cos(pi * (LD(i) - 0.25L) / (LD(n) + 0.5L)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        LD p0 = 1, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const LD p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);
        const LD dz = p1 / dp;
        z -= dz;
        if (std::fabs(dz) < 1e-21L) break;
      }
      x.push_back((1 - z) / 2);
      w.push_back(1 / ((1 - z * z) * dp * dp));
    }
  }
};

/// sin(x)/x without cancellation (x = 0 included).
LD sinc(LD x) { return x == 0 ? LD(1) : std::sin(x) / x; }

/// Eade's A, B, C by 40-point quadrature of their integrals (the integrands are entire, so the
/// rule is exact to rounding for |sigma|, |t| <= 4). (1 - cos(u t))/t^2 = (u^2/2) sinc(u t/2)^2.
void coefficients_ref(LD s, LD t, LD& a, LD& b, LD& c) {
  static const GaussLegendre gl(40);
  a = b = c = 0;
  for (size_t i = 0; i < gl.x.size(); ++i) {
    const LD u = gl.x[i], e = std::exp(s * u), h = sinc(u * t / 2);
    a += gl.w[i] * e * u * sinc(u * t);
    b += gl.w[i] * e * u * u / 2 * h * h;
    c += gl.w[i] * e;
  }
}

template <class T>
class Sim3Test : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Sim3Test, Scalars);

TEST(Sim3Coefficients, MatchQuadratureAndClosedFormsEverywhere) {
  // Scales and angles from 1e-300 to 3, separately and together, on both sides of the series
  // threshold |z| = 2.
  const std::vector<double> sigmas = {0,   1e-300, -1e-300, 1e-12, -1e-8, 1e-4, -1e-4,
                                      0.3, -0.7,   1.5,     -1.9,  2.5,   -3.0, 4.0};
  const std::vector<double> thetas = {0,   1e-300,           1e-12, 1e-8, 1e-4, 0.5, 1.9,
                                      2.5, 3.141592653589793};
  for (const double s : sigmas)
    for (const double t : thetas) {
      double a, b, c;
      rigid::detail::sim3_exp_coefficients(s, t * t, a, b, c);
      LD ar, br, cr;
      coefficients_ref(s, t, ar, br, cr);
      // A few ulp on the series side; the closed forms (|z| >= 2) cancel by at most a factor
      // ~10 over this range (the terms e^s sigma sinc t against the result).
      const LD tol = 32 * LD(eps<double>());
      EXPECT_LE(std::fabs(a - ar) / ar, tol) << "A at sigma " << s << ", theta " << t;
      EXPECT_LE(std::fabs(b - br) / br, tol) << "B at sigma " << s << ", theta " << t;
      EXPECT_LE(std::fabs(c - cr) / cr, tol) << "C at sigma " << s << ", theta " << t;
    }
}

TEST(Sim3Coefficients, ReduceToSe3AndToThePureScale) {
  // sigma = 0: A = (1 - cos t)/t^2, B = (t - sin t)/t^3, C = 1 (SE3's J_l(w)).
  for (const LD t : {0.5L, 1.0L, 2.5L, 3.0L}) {
    double a, b, c;
    rigid::detail::sim3_exp_coefficients(0.0, double(t * t), a, b, c);
    EXPECT_NEAR(a, double((1 - std::cos(t)) / (t * t)), 4e-16);
    EXPECT_NEAR(b, double((t - std::sin(t)) / (t * t * t)), 4e-16);
    EXPECT_EQ(c, 1.0);
  }
  // t = 0: A = phi'(s) = (s e^s - e^s + 1)/s^2, B = phi''(s)/2, C = (e^s - 1)/s; closed forms in
  // long double away from s = 0, where they do not cancel.
  for (const LD s : {-3.0L, -2.5L, 2.5L, 3.0L, 5.0L}) {
    double a, b, c;
    rigid::detail::sim3_exp_coefficients(double(s), 0.0, a, b, c);
    const LD e = std::exp(s);
    const LD cr = (e - 1) / s;
    const LD ar = (s * e - e + 1) / (s * s);
    const LD br = (s * s * e - 2 * s * e + 2 * e - 2) / (2 * s * s * s);
    EXPECT_LE(std::fabs(c - cr) / cr, 8 * LD(eps<double>())) << s;
    EXPECT_LE(std::fabs(a - ar) / ar, 8 * LD(eps<double>())) << s;
    EXPECT_LE(std::fabs(b - br) / br, 32 * LD(eps<double>())) << s;
  }
}

TEST(Sim3Coefficients, LogCoefficientsInvertTheExpMap) {
  // (x I + y W + z W^2)(A W + B W^2 + C I) = I for W = hat(w), checked on random vectors.
  std::mt19937_64 g(2201);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const double s : {0.0, 1e-200, 1e-6, 0.5, -2.0, 3.0})
    for (const double t : {0.0, 1e-9, 0.3, 2.0, 3.141592653589793}) {
      double a, b, c, x, y, z;
      rigid::detail::sim3_exp_coefficients(s, t * t, a, b, c);
      rigid::detail::sim3_log_coefficients(a, b, c, t * t, x, y, z);
      const rigid::Vector3<double> w = rigid_test::random_unit<double>(g) * t;
      const rigid::Vector3<double> p(u(g), u(g), u(g));
      const rigid::Vector3<double> q = rigid::detail::scaled_rotation_form_apply(w, p, c, a, b);
      const rigid::Vector3<double> back = rigid::detail::scaled_rotation_form_apply(w, q, x, y, z);
      EXPECT_LE((back - p).norm(), 1e-14) << "sigma " << s << ", theta " << t;
    }
}

TYPED_TEST(Sim3Test, LayoutIdentityAndParts) {
  using T = TypeParam;
  using G = rigid::Sim3<T>;
  const G id;
  EXPECT_EQ(id.coeffs(), (Eigen::Matrix<T, 9, 1>() << 0, 0, 0, 1, 0, 0, 0, 1, 0).finished());
  const rigid::SO3<T> r = rigid::SO3<T>::rot_z(T(0.5));
  const rigid::Vector3<T> t(T(1), T(-2), T(3));
  const G x(r, t, T(2));
  EXPECT_EQ(x.scale(), T(2));
  EXPECT_EQ(x.log_scale(), std::log(T(2)));
  EXPECT_EQ(x.translation(), t);
  const rigid::Vector3<T> p(T(0.5), T(1), T(-1));
  EXPECT_LE((x * p - (T(2) * (r.matrix() * p) + t)).norm(), 8 * eps<T>());
  EXPECT_LE((x.transform_vector(p) - T(2) * (r.matrix() * p)).norm(), 8 * eps<T>());
  const rigid::Vector4<T> h = x * rigid::Vector4<T>(p(0), p(1), p(2), T(0));
  EXPECT_LE((h.template head<3>() - x.transform_vector(p)).norm(), 8 * eps<T>());
  EXPECT_EQ(h(3), T(0));
}

TYPED_TEST(Sim3Test, ExpOfPureScaleAndPureTranslation) {
  using T = TypeParam;
  using G = rigid::Sim3<T>;
  using V = Eigen::Matrix<T, 7, 1>;
  // (0, 0, sigma): the scale e^sigma alone.
  V xi = V::Zero();
  xi(6) = T(0.7);
  const G s = G::exp(xi);
  EXPECT_NEAR(s.scale(), std::exp(T(0.7)), 4 * eps<T>() * s.scale());
  EXPECT_EQ(s.log_scale(), T(0.7));
  EXPECT_EQ(s.translation(), rigid::Vector3<T>::Zero());
  // (v, 0, sigma): translation (e^sigma - 1)/sigma v (the integral of e^(sigma u) v).
  xi.template head<3>() << T(1), T(2), T(-1);
  const G st = G::exp(xi);
  const LD k = (std::exp(0.7L) - 1) / 0.7L;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(st.translation()(i), T(k * LD(xi(i))), 8 * eps<T>() * 2);
}

TYPED_TEST(Sim3Test, TinyLogScalesSurviveTheRoundTrip) {
  using T = TypeParam;
  using G = rigid::Sim3<T>;
  using V = Eigen::Matrix<T, 7, 1>;
  for (const double sg : {1e-30, 1e-12, -1e-9, 1e-5}) {
    V xi;
    xi << T(1e-3), T(2e-3), T(0), T(1e-6), T(0), T(-2e-6), T(sg);
    const V back = G::exp(xi).log();
    EXPECT_NEAR(back(6), T(sg), 2 * eps<T>() * std::fabs(T(sg))) << sg;
    EXPECT_LE((back - xi).norm(), 8 * eps<T>() * xi.norm());
  }
}

TYPED_TEST(Sim3Test, EmbeddingOfSe3AgreesWithSe3) {
  using T = TypeParam;
  using G = rigid::Sim3<T>;
  using E = rigid::SE3<T>;
  std::mt19937_64 g(2202);
  for (int n = 0; n < 20; ++n) {
    const E a = E::random(g), b = E::random(g);
    const G ga(a), gb(b);
    EXPECT_EQ(ga.scale(), T(1));
    EXPECT_EQ(ga.log_scale(), T(0));
    EXPECT_LE(rigid_test::max_abs_diff((ga * gb).matrix(), (a * b).matrix()), 16 * eps<T>());
    EXPECT_LE(rigid_test::max_abs_diff(ga.inverse().matrix(), a.inverse().matrix()), 16 * eps<T>());
    const rigid::Vector6<T> xi = a.log();
    const Eigen::Matrix<T, 7, 1> l = ga.log();
    EXPECT_LE(rigid_test::max_abs_diff(l.template head<6>(), xi), 32 * eps<T>());
    EXPECT_EQ(l(6), T(0));
    Eigen::Matrix<T, 7, 1> x7;
    x7 << xi, T(0);
    EXPECT_LE(rigid_test::max_abs_diff(G::exp(x7).matrix(), E::exp(xi).matrix()), 16 * eps<T>());
    // The rotation-translation corner of the adjoint is SE3's, the sigma column -t.
    const Eigen::Matrix<T, 7, 7> ad = ga.adjoint();
    EXPECT_LE(rigid_test::max_abs_diff(ad.template topLeftCorner<6, 6>(), a.adjoint()),
              16 * eps<T>());
    EXPECT_EQ(rigid::Vector3<T>(ad.template block<3, 1>(0, 6)),
              rigid::Vector3<T>(-a.translation()));
  }
}

TYPED_TEST(Sim3Test, FromMatrixRejectsBadInputAndRecoversTheScale) {
  using T = TypeParam;
  using G = rigid::Sim3<T>;
  using M4 = rigid::Matrix4<T>;
  std::mt19937_64 g(2203);
  const G x = G::random(g);
  const G y = G::from_matrix(x.matrix());
  EXPECT_TRUE(y.is_approx(x, 16 * eps<T>()));
  EXPECT_NEAR(y.log_scale(), x.log_scale(), 16 * eps<T>());
  M4 nan = x.matrix();
  nan(1, 3) = std::numeric_limits<T>::quiet_NaN();
  expect_invalid_argument([&] { G::from_matrix(nan); }, {"rigid::Sim3::from_matrix", "non-finite"});
  M4 bottom = x.matrix();
  bottom(3, 0) = T(0.5);
  expect_invalid_argument([&] { G::from_matrix(bottom); }, {"bottom row", "expected (0, 0, 0, 1)"});
  M4 negative = M4::Identity();
  negative.template topLeftCorner<3, 3>() *= T(-2);
  expect_invalid_argument([&] { G::from_matrix(negative); }, {"determinant", "s > 0"});
  M4 zero = M4::Identity();
  zero.template topLeftCorner<3, 3>().setZero();
  expect_invalid_argument([&] { G::from_matrix(zero); }, {"determinant"});
  M4 sheared = M4::Identity();
  sheared(0, 1) = T(0.3);
  expect_invalid_argument([&] { G::from_matrix(sheared); }, {"not a scaled rotation"});
  M4 anisotropic = M4::Identity();
  anisotropic(2, 2) = T(3);
  expect_invalid_argument([&] { G::from_matrix(anisotropic); }, {"not a scaled rotation"});
  for (const M4& bad : {nan, bottom, negative, zero, sheared, anisotropic})
    EXPECT_FALSE(G::try_from_matrix(bad).has_value());
  EXPECT_TRUE(G::try_from_matrix(x.matrix()).has_value());
}

TYPED_TEST(Sim3Test, DistanceAndInterpolationOfScale) {
  using T = TypeParam;
  using G = rigid::Sim3<T>;
  const G a(rigid::SO3<T>(), rigid::Vector3<T>::Zero(), T(1));
  const G b(rigid::SO3<T>(), rigid::Vector3<T>::Zero(), T(4));
  // The scale moves geometrically: halfway between 1 and 4 is 2.
  EXPECT_NEAR(interpolate(a, b, T(0.5)).scale(), T(2), 8 * eps<T>());
  EXPECT_NEAR(distance(a, b), std::log(T(4)), 8 * eps<T>());
}

}  // namespace
