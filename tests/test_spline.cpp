// Tests of rigid/spline.hpp.
//
// Expected values come from the mathematics: the closed-form cubic B-spline basis and the
// Cox-de Boor recursion on integer knots (in long double) for the R^n spline; long double
// central differences of the value (through rigid::body_angular_velocity, and vee(X^-1 dX/dt)
// for SE3) and of the velocity for the derivatives; long double central differences of the
// value, velocity and acceleration under right perturbations of each control point for the
// Jacobians; the constant-rate motion X_0 exp(((t - t0) / dt + (K - 2) / 2) d) of control
// points on one geodesic, evaluated in long double.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "rigid/kinematics.hpp"
#include "rigid/spline.hpp"
#include "test_util.hpp"

namespace {

using rigid_test::make_rng;
using LD = long double;

/// The uniform B-spline basis N_m(x) of order k on the integer knots 0, 1, 2, ... by the
/// Cox-de Boor recursion, in long double; support [m, m + k).
LD cox_de_boor(int m, int k, LD x) {
  if (k == 1) return (x >= m && x < m + 1) ? 1.0L : 0.0L;
  return (x - m) / (k - 1) * cox_de_boor(m, k - 1, x) +
         (m + k - x) / (k - 1) * cox_de_boor(m + 1, k - 1, x);
}

// The R^n spline is the classic uniform B-spline: with P_j = e_j (one control point 1, the
// rest 0) its value on segment i is the basis function of P_j there, the closed-form cubic
// (1-u)^3/6, (3u^3 - 6u^2 + 4)/6, (-3u^3 + 3u^2 + 3u + 1)/6, u^3/6 and, for order 5, the
// Cox-de Boor basis N_j(i + K - 1 + u) on integer knots.
template <int K>
void check_basis() {
  const int n = K + 3;
  for (int j = 0; j < n; ++j) {
    std::vector<Eigen::Matrix<double, 1, 1>> pts(static_cast<std::size_t>(n),
                                                 Eigen::Matrix<double, 1, 1>::Zero());
    pts[static_cast<std::size_t>(j)](0) = 1.0;
    const rigid::RnSpline<double, 1, K> s(pts, 0.5, 2.0);
    for (int step = 0; step <= 40; ++step) {
      const double t = s.t_min() + (s.t_max() - s.t_min()) * step / 40.0;
      const double x = (t - 2.0) / 0.5;
      // Segment i spans control points i..i+K-1; in Cox-de Boor's numbering on knots
      // 0, 1, ..., P_j's basis function is N_j, and segment i is [i + K - 1, i + K).
      const LD expected = cox_de_boor(j, K, LD(x) + K - 1 - (step == 40 ? 1e-15L : 0.0L));
      EXPECT_NEAR(s.value(t)(0), double(expected), 1e-14) << "K " << K << " j " << j << " t " << t;
      if (K == 4) {
        const int i = std::min(static_cast<int>(std::floor(x)), n - K);
        const double u = x - i;
        const int m = j - i;
        const double b = m == 0   ? (1 - u) * (1 - u) * (1 - u) / 6
                         : m == 1 ? (3 * u * u * u - 6 * u * u + 4) / 6
                         : m == 2 ? (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6
                         : m == 3 ? u * u * u / 6
                                  : 0.0;
        EXPECT_NEAR(s.value(t)(0), b, 1e-15);
      }
    }
  }
}

TEST(Spline, RnMatchesTheUniformBSplineBasis) {
  check_basis<4>();
  check_basis<5>();
  // The blending matrix of the cubic, (1/6) [[1, 4, 1, 0], [-3, 0, 3, 0], [3, -6, 3, 0],
  // [-1, 3, -3, 1]] transposed (rows: basis functions, columns: powers of u).
  Eigen::Matrix4d m;
  m << 1, -3, 3, -1, 4, 0, -6, 3, 1, 3, 3, -3, 0, 0, 0, 1;
  EXPECT_LT((rigid::bspline_blending_matrix<double, 4>() - m / 6).cwiseAbs().maxCoeff(), 1e-16);
}

/// Random control points: each a random step from the previous (tangent entries up to `step`).
template <class G>
std::vector<G> random_walk(std::mt19937_64& g, int n, double step) {
  std::vector<G> x{G::random(g)};
  for (int i = 1; i < n; ++i)
    x.push_back(x.back() * G::exp(rigid_test::random_vec<double, G::DoF>(g, step)));
  return x;
}

template <class G>
auto cast_ld(const G& x) {
  return x.template cast<LD>();
}

/// The body velocity from the long double value by central differences: SO3 through
/// rigid::body_angular_velocity(R, Rdot), SE3 as vee(X^-1 dX/dt).
template <class S>
Eigen::Matrix<LD, S::DoF, 1> velocity_by_differences(const S& s, LD t, LD h) {
  const auto x = s.value(t);
  const auto xdot = ((s.value(t + h).matrix() - s.value(t - h).matrix()) / (2 * h)).eval();
  if constexpr (S::DoF == 3) {
    return rigid::body_angular_velocity(x, xdot);
  } else {
    return rigid::vee((x.matrix().inverse() * xdot).eval());
  }
}

template <class G, int K>
void check_derivatives(unsigned seed) {
  auto g = make_rng(seed);
  using GL = decltype(cast_ld(std::declval<G>()));
  for (int trial = 0; trial < 4; ++trial) {
    const auto pts = random_walk<G>(g, K + 4, 1.0);
    std::vector<GL> pts_ld;
    for (const auto& p : pts) pts_ld.push_back(cast_ld(p));
    const double dt = 0.3;
    const rigid::UniformBSpline<G, K> s(pts, dt, 1.0);
    const rigid::UniformBSpline<GL, K> sl(pts_ld, dt, 1.0);
    std::uniform_real_distribution<double> ut(s.t_min() + 1e-3, s.t_max() - 1e-3);
    for (int k = 0; k < 10; ++k) {
      const double t = ut(g);
      const auto e = s.evaluate(t);
      const LD h = 1e-5L;
      const auto w_ref = velocity_by_differences(sl, LD(t), h);
      EXPECT_LT(rigid_test::max_abs_diff(e.velocity, w_ref), 1e-9 * (1 + w_ref.norm()))
          << "t " << t;
      const auto a_ref =
          ((sl.evaluate(t + h).velocity - sl.evaluate(t - h).velocity) / (2 * h)).eval();
      EXPECT_LT(rigid_test::max_abs_diff(e.acceleration, a_ref), 1e-8 * (1 + a_ref.norm()))
          << "t " << t;
    }
  }
}

TEST(Spline, SO3VelocityAndAccelerationMatchDifferences) {
  check_derivatives<rigid::SO3d, 4>(1);
  check_derivatives<rigid::SO3d, 5>(2);
}

TEST(Spline, SE3VelocityAndAccelerationMatchDifferences) {
  check_derivatives<rigid::SE3d, 4>(3);
  check_derivatives<rigid::SE3d, 5>(4);
}

// Control points on one geodesic, X_m = X_0 exp(m d): the spline is the constant-rate motion
// X_0 exp((s + (K - 2) / 2) d), s = (t - t0) / dt, with velocity d / dt and no acceleration;
// also with |d| just below a half turn, where the value stays within a few ulp.
template <class G, int K>
void check_geodesic(unsigned seed) {
  auto g = make_rng(seed);
  using GL = decltype(cast_ld(std::declval<G>()));
  using Tan = typename G::Tangent;
  for (double angle : {0.3, 2.0, 3.0, rigid::pi<double>() - 1e-6, rigid::pi<double>() - 1e-9}) {
    const G x0 = G::random(g);
    Tan d = Tan::Zero();
    d.template tail<3>() = rigid_test::random_unit<double>(g) * angle;
    if constexpr (G::DoF == 6) d.template head<3>() = rigid_test::random_vec<double, 3>(g, 2.0);
    std::vector<G> pts;
    for (int m = 0; m < K + 3; ++m)
      pts.push_back((cast_ld(x0) * GL::exp(LD(m) * d.template cast<LD>())).template cast<double>());
    const double dt = 0.25, t0 = -1.0;
    const rigid::UniformBSpline<G, K> s(pts, dt, t0);
    for (int step = 0; step <= 30; ++step) {
      const double t = s.t_min() + (s.t_max() - s.t_min()) * step / 30.0;
      const auto e = s.evaluate(t);
      const LD sl = (LD(t) - t0) / dt + LD(K - 2) / 2;
      const GL expected = cast_ld(x0) * GL::exp(sl * d.template cast<LD>());
      // The control points carry one rounding each; the value a few more.
      EXPECT_LT(rigid_test::max_abs_diff(e.value.matrix(), expected.matrix()),
                64 * rigid_test::eps<double>() * (1 + LD(K + 3) * d.norm()))
          << "angle " << angle << " t " << t;
      EXPECT_LT(rigid_test::max_abs_diff(e.velocity, (d / dt).eval()), 1e-12 * (1 + d.norm() / dt));
      EXPECT_LT(e.acceleration.norm(), 1e-10 * (1 + d.norm() / (dt * dt)));
    }
  }
}

TEST(Spline, GeodesicControlPointsGiveConstantRateMotion) {
  check_geodesic<rigid::SO3d, 4>(5);
  check_geodesic<rigid::SO3d, 5>(6);
  check_geodesic<rigid::SE3d, 4>(7);
  check_geodesic<rigid::SE3d, 5>(8);
}

// Jacobians with respect to the control points against long double central differences of
// the value (log(X^-1 X'(delta))), velocity and acceleration under X_m -> X_m exp(delta).
template <class G, int K>
void check_jacobians(unsigned seed) {
  auto g = make_rng(seed);
  using GL = decltype(cast_ld(std::declval<G>()));
  constexpr int D = G::DoF;
  const auto pts = random_walk<G>(g, K + 3, 1.2);
  std::vector<GL> pts_ld;
  for (const auto& p : pts) pts_ld.push_back(cast_ld(p));
  const double dt = 0.4;
  const rigid::UniformBSpline<G, K> s(pts, dt, 0.0);
  std::uniform_real_distribution<double> ut(s.t_min(), s.t_max());
  for (int k = 0; k < 6; ++k) {
    const double t = k == 0 ? s.t_max() : ut(g);
    typename rigid::UniformBSpline<G, K>::Jacobians j;
    const auto e = s.evaluate(t, &j);
    const auto el = rigid::UniformBSpline<GL, K>(pts_ld, dt, 0.0).evaluate(t);
    for (int m = 0; m < K; ++m) {
      const std::size_t idx = j.first + static_cast<std::size_t>(m);
      const auto perturbed = [&](const Eigen::Matrix<LD, D, 1>& delta) {
        auto p = pts_ld;
        p[idx] = p[idx] * GL::exp(delta);
        return rigid::UniformBSpline<GL, K>(p, dt, 0.0).evaluate(t);
      };
      const Eigen::Matrix<LD, D, 1> zero = Eigen::Matrix<LD, D, 1>::Zero();
      const LD h = 1e-6L;
      const auto jv = rigid_test::numeric_jacobian<D, D>(
          [&](const Eigen::Matrix<LD, D, 1>& dx) {
            return (el.value.inverse() * perturbed(dx).value).log();
          },
          zero, h);
      const auto jw = rigid_test::numeric_jacobian<D, D>(
          [&](const Eigen::Matrix<LD, D, 1>& dx) { return perturbed(dx).velocity; }, zero, h);
      const auto ja = rigid_test::numeric_jacobian<D, D>(
          [&](const Eigen::Matrix<LD, D, 1>& dx) { return perturbed(dx).acceleration; }, zero, h);
      const auto blk = [&](const auto& full) { return full.template block<D, D>(0, m * D); };
      EXPECT_LT(rigid_test::max_abs_diff(blk(j.value), jv), 1e-8) << "m " << m << " t " << t;
      EXPECT_LT(rigid_test::max_abs_diff(blk(j.velocity), jw), 1e-8 * (1 + jw.norm()))
          << "m " << m << " t " << t;
      EXPECT_LT(rigid_test::max_abs_diff(blk(j.acceleration), ja), 1e-7 * (1 + ja.norm()))
          << "m " << m << " t " << t;
    }
    (void)e;
  }
}

TEST(Spline, JacobiansMatchDifferences) {
  check_jacobians<rigid::SO3d, 4>(9);
  check_jacobians<rigid::SO3d, 5>(10);
  check_jacobians<rigid::SE3d, 4>(11);
  check_jacobians<rigid::SE3d, 5>(12);
}

// The R^n Jacobians are the basis functions times I.
TEST(Spline, RnJacobiansAreTheBasis) {
  auto g = make_rng(13);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 6; ++i) pts.push_back(rigid_test::random_vec<double, 3>(g, 3.0));
  const rigid::RnSpline<double, 3, 4> s(pts, 0.5);
  rigid::RnSpline<double, 3, 4>::Jacobians j;
  const auto e = s.evaluate(0.7, &j);
  const double u = 0.7 / 0.5 - 1;
  EXPECT_EQ(j.first, 1u);
  const double b[4] = {(1 - u) * (1 - u) * (1 - u) / 6, (3 * u * u * u - 6 * u * u + 4) / 6,
                       (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, u * u * u / 6};
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  for (int m = 0; m < 4; ++m) {
    EXPECT_LT(
        (j.value.block<3, 3>(0, 3 * m) - b[m] * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
        1e-15);
    value += b[m] * pts[static_cast<std::size_t>(1 + m)];
  }
  EXPECT_LT((e.value - value).cwiseAbs().maxCoeff(), 1e-14);
}

// Bad input: too few control points, dt not positive, t outside the valid range.
TEST(Spline, RejectsBadInput) {
  std::vector<rigid::SO3d> three(3), four(4);
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::SO3Spline<double>(three, 0.1); }, "at least 4 control points");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::SO3Spline<double, 5>(four, 0.1); }, "at least 5 control points");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::SO3Spline<double>(four, 0.0); }, "positive finite knot spacing");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::SO3Spline<double>(four, -1.0); }, "positive finite knot spacing");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::SO3Spline<double>(four, std::nan("")); }, "positive finite knot spacing");
  EXPECT_FALSE(rigid::SO3Spline<double>::try_create(three, 0.1).has_value());
  const rigid::SO3Spline<double> s(four, 0.1, 2.0);
  EXPECT_DOUBLE_EQ(s.t_min(), 2.0);
  EXPECT_DOUBLE_EQ(s.t_max(), 2.1);
  rigid_test::expect_throws_with<std::invalid_argument>([&] { s.evaluate(1.99); },
                                                        "expected t in [2, 2.1");
  rigid_test::expect_throws_with<std::invalid_argument>([&] { s.value(2.2); }, "got 2.2");
  EXPECT_FALSE(s.try_evaluate(std::nan("")).has_value());
  EXPECT_TRUE(s.try_evaluate(2.1).has_value());
  EXPECT_TRUE(s.value(2.0).is_approx(rigid::SO3d::identity()));
}

}  // namespace
