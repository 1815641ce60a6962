// rigid/ceres.hpp: the SO3 and SE3 manifolds under Ceres's own manifold invariants
// (ceres/manifold_test_utils.h), the analytic cost functions against their autodiff functors,
// and small problems solved with rigid's manifolds and with Ceres's quaternion manifolds.
#include <ceres/autodiff_cost_function.h>
#include <ceres/manifold_test_utils.h>
#include <ceres/problem.h>
#include <ceres/product_manifold.h>
#include <ceres/solver.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <rigid/ceres.hpp>
#include <vector>

#include "test_util.hpp"

namespace {

using namespace ::ceres;  // the matchers of EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD
using rigid::SE3d;
using rigid::SO3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// The test elements: identity, random, near pi, exactly pi (w = 0), and tiny rotations.
std::vector<SO3d> rotations() {
  auto rng = rigid_test::make_rng(21);
  std::vector<SO3d> out{SO3d()};
  for (int i = 0; i < 4; ++i) out.push_back(SO3d::random(rng));
  for (const double a : {3.14159, 3.1415926, 1e-9, 1e-5}) {
    out.push_back(SO3d::exp(Eigen::Vector3d(a * rigid_test::random_unit<double>(rng))));
  }
  const Eigen::Vector3d u = rigid_test::random_unit<double>(rng);
  out.push_back(
      SO3d::from_quaternion_unchecked(rigid::Quaterniond::from_xyzw(u(0), u(1), u(2), 0.0)));
  return out;
}

std::vector<SE3d> poses() {
  auto rng = rigid_test::make_rng(22);
  std::vector<SE3d> out;
  for (const SO3d& r : rotations()) {
    out.push_back(SE3d(r, rigid_test::random_vec<double, 3>(rng, 3.0)));
  }
  out.push_back(SE3d());
  return out;
}

// Ceres's tolerance for its own quaternion manifolds (manifold_test.cc: kTolerance = 1e-9).
constexpr double kTolerance = 1e-9;

template <class M>
void so3_invariants() {
  const M manifold;
  auto rng = rigid_test::make_rng(23);
  for (const SO3d& x : rotations()) {
    // delta small enough that Plus stays inside the injectivity radius (|delta| < pi).
    const Vector delta = rigid_test::random_vec<double, 3>(rng, 0.5);
    const SO3d yr = SO3d::random(rng);
    const Vector xv = x.coeffs();
    // Minus is SO3's (angle <= pi), so Plus(x, Minus(y, x)) returns the representative of y
    // in x's hemisphere; Ceres compares ambient vectors, so y is given as that one.
    Vector y = yr.coeffs();
    if (y.dot(xv) < 0) y = -y;
    EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, xv, delta, y, kTolerance);
  }
}

template <class M>
void se3_invariants() {
  const M manifold;
  auto rng = rigid_test::make_rng(24);
  for (const SE3d& x : poses()) {
    const Vector delta = rigid_test::random_vec<double, 6>(rng, 0.5);
    const SE3d yr = SE3d::random(rng, 2.0);
    const Vector xv = x.coeffs();
    Vector y = yr.coeffs();  // the quaternion in x's hemisphere, as for SO3
    if (y.head<4>().dot(xv.head<4>()) < 0) y.head<4>() *= -1;
    EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, xv, delta, y, kTolerance);
  }
}

TEST(CeresManifold, SO3RightInvariants) { so3_invariants<rigid::ceres::SO3Manifold>(); }
TEST(CeresManifold, SO3LeftInvariants) { so3_invariants<rigid::ceres::SO3LeftManifold>(); }
TEST(CeresManifold, SE3RightInvariants) { se3_invariants<rigid::ceres::SE3Manifold>(); }
TEST(CeresManifold, SE3LeftInvariants) { se3_invariants<rigid::ceres::SE3LeftManifold>(); }

TEST(CeresManifold, PerturbationSides) {
  // Plus is X exp(tau) for the right manifold and exp(tau) X for the left one.
  auto rng = rigid_test::make_rng(25);
  const SE3d x = SE3d::random(rng, 2.0);
  const Vec6 tau = rigid_test::random_vec<double, 6>(rng, 0.5);
  Eigen::Matrix<double, 7, 1> out;
  rigid::ceres::SE3Manifold().Plus(x.data(), tau.data(), out.data());
  EXPECT_LT((out - (x * SE3d::exp(tau)).coeffs()).norm(), 1e-14);
  rigid::ceres::SE3LeftManifold().Plus(x.data(), tau.data(), out.data());
  EXPECT_LT((out - (SE3d::exp(tau) * x).coeffs()).norm(), 1e-14);
}

// ---------------------------------------------------------------------------------------------
// Cost functions: analytic Jacobians against the autodiff functors (ambient Jacobians along
// the manifold, i.e. multiplied by PlusJacobian, since only that part is defined).
// ---------------------------------------------------------------------------------------------

/// The tangent Jacobians J_amb PlusJacobian of a cost function at the parameter blocks.
std::vector<Eigen::MatrixXd> tangent_jacobians(const CostFunction& f,
                                               const std::vector<const double*>& x,
                                               const std::vector<const Manifold*>& m) {
  const int nr = f.num_residuals();
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> ja;
  std::vector<double*> jp;
  for (std::size_t i = 0; i < x.size(); ++i) {
    ja.emplace_back(nr, m[i]->AmbientSize());
  }
  for (auto& j : ja) jp.push_back(j.data());
  Eigen::VectorXd r(nr);
  EXPECT_TRUE(f.Evaluate(x.data(), r.data(), jp.data()));
  std::vector<Eigen::MatrixXd> out;
  for (std::size_t i = 0; i < x.size(); ++i) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> p(m[i]->AmbientSize(),
                                                                             m[i]->TangentSize());
    m[i]->PlusJacobian(x[i], p.data());
    out.emplace_back(ja[i] * p);
  }
  return out;
}

Eigen::VectorXd residual(const CostFunction& f, const std::vector<const double*>& x) {
  Eigen::VectorXd r(f.num_residuals());
  EXPECT_TRUE(f.Evaluate(x.data(), r.data(), nullptr));
  return r;
}

TEST(CeresCost, AnalyticMatchesAutodiffOnEveryManifold) {
  auto rng = rigid_test::make_rng(26);
  const rigid::ceres::SE3Manifold right;
  const rigid::ceres::SE3LeftManifold left;
  const ProductManifold<EigenQuaternionManifold, EuclideanManifold<3>> eigen_q;
  const std::vector<const Manifold*> manifolds{&right, &left, &eigen_q};
  double worst = 0;
  const std::vector<SE3d> ps = poses();
  for (std::size_t k = 0; k + 1 < ps.size(); ++k) {
    const SE3d a = ps[k], b = ps[k + 1];
    rigid::Matrix6<double> L = rigid::Matrix6<double>::Identity();
    L.diagonal() << 2, 3, 4, 5, 6, 7;
    L(0, 5) = 0.5;
    const SE3d z = SE3d::random(rng, 2.0);
    const rigid::ceres::RelativePoseCost analytic(z, L);
    const AutoDiffCostFunction<rigid::ceres::RelativePoseResidual, 6, 7, 7> autodiff(
        new rigid::ceres::RelativePoseResidual{z, L});
    const std::vector<const double*> x{a.data(), b.data()};
    EXPECT_LT((residual(analytic, x) - residual(autodiff, x)).norm(), 1e-12);
    for (const Manifold* m : manifolds) {
      const auto ja = tangent_jacobians(analytic, x, {m, m});
      const auto jd = tangent_jacobians(autodiff, x, {m, m});
      for (std::size_t i = 0; i < 2; ++i) {
        const double e = (ja[i] - jd[i]).norm() / std::max(1.0, jd[i].norm());
        worst = std::max(worst, e);
        EXPECT_LT(e, 1e-11) << "pose " << k << " block " << i;
      }
    }
  }
  std::printf("[ figures  ] RelativePoseCost vs AutoDiffCostFunction: max rel. difference %.2e\n",
              worst);
}

TEST(CeresCost, RotationPriorAndPointToPointMatchAutodiff) {
  auto rng = rigid_test::make_rng(27);
  const rigid::ceres::SO3Manifold so3;
  const EigenQuaternionManifold eq;
  const rigid::ceres::SE3Manifold se3;
  for (const SO3d& r : rotations()) {
    const SO3d prior = SO3d::random(rng);
    const Eigen::Matrix3d L = Eigen::Vector3d(1, 2, 3).asDiagonal();
    const rigid::ceres::RotationPriorCost analytic(prior, L);
    const AutoDiffCostFunction<rigid::ceres::RotationPriorResidual, 3, 4> autodiff(
        new rigid::ceres::RotationPriorResidual{prior, L});
    const std::vector<const double*> x{r.data()};
    EXPECT_LT((residual(analytic, x) - residual(autodiff, x)).norm(), 1e-12);
    for (const Manifold* m : std::vector<const Manifold*>{&so3, &eq}) {
      const auto ja = tangent_jacobians(analytic, x, {m});
      const auto jd = tangent_jacobians(autodiff, x, {m});
      EXPECT_LT((ja[0] - jd[0]).norm(), 1e-11 * std::max(1.0, jd[0].norm()));
    }
  }
  for (const SE3d& t : poses()) {
    const Eigen::Vector3d p = rigid_test::random_vec<double, 3>(rng, 2.0);
    const Eigen::Vector3d q = rigid_test::random_vec<double, 3>(rng, 2.0);
    const Eigen::Matrix3d L = Eigen::Vector3d(3, 2, 1).asDiagonal();
    const rigid::ceres::PointToPointCost analytic(p, q, L);
    const AutoDiffCostFunction<rigid::ceres::PointToPointResidual, 3, 7> autodiff(
        new rigid::ceres::PointToPointResidual{p, q, L});
    const std::vector<const double*> x{t.data()};
    EXPECT_LT((residual(analytic, x) - residual(autodiff, x)).norm(), 1e-12);
    const auto ja = tangent_jacobians(analytic, x, {&se3});
    const auto jd = tangent_jacobians(autodiff, x, {&se3});
    EXPECT_LT((ja[0] - jd[0]).norm(), 1e-11 * std::max(1.0, jd[0].norm()));
  }
}

// ---------------------------------------------------------------------------------------------
// Whole problems: a small pose loop, solved with rigid's manifold and with Ceres's
// quaternion x Euclidean product manifold (Ceres's pose_graph_3d parameterisation).
// ---------------------------------------------------------------------------------------------

struct Loop {
  std::vector<SE3d> truth, initial;
  std::vector<std::pair<int, int>> edges;
  std::vector<SE3d> measured;
};

Loop make_loop() {
  auto rng = rigid_test::make_rng(28);
  Loop l;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * rigid::pi<double>() * i / n;
    l.truth.push_back(
        SE3d(SO3d::rot_z(a + rigid::pi<double>() / 2),
             Eigen::Vector3d(5 * std::cos(a), 5 * std::sin(a), 0.3 * std::sin(3 * a))));
  }
  for (int i = 0; i < n; ++i) {
    for (const int j : {(i + 1) % n, (i + 3) % n}) {
      l.edges.emplace_back(i, j);
      const Vec6 noise = rigid_test::random_vec<double, 6>(rng, 0.02);
      l.measured.push_back(l.truth[std::size_t(i)].inverse() * l.truth[std::size_t(j)] *
                           SE3d::exp(noise));
    }
  }
  for (int i = 0; i < n; ++i) {
    l.initial.push_back(l.truth[std::size_t(i)] *
                        SE3d::exp(Vec6(rigid_test::random_vec<double, 6>(rng, 0.3))));
  }
  l.initial[0] = l.truth[0];
  return l;
}

/// Solves the loop with the given manifold; analytic = rigid's RelativePoseCost, else the
/// autodiff functor. Returns the final cost and the poses.
double solve(const Loop& l, Manifold* manifold, bool analytic, std::vector<SE3d>& x) {
  x = l.initial;
  Problem::Options po;
  po.manifold_ownership = DO_NOT_TAKE_OWNERSHIP;
  Problem problem(po);
  for (std::size_t k = 0; k < l.edges.size(); ++k) {
    CostFunction* f = nullptr;
    if (analytic) {
      f = new rigid::ceres::RelativePoseCost(l.measured[k],
                                             rigid::Matrix6<double>::Identity() * 50);
    } else {
      f = new AutoDiffCostFunction<rigid::ceres::RelativePoseResidual, 6, 7, 7>(
          new rigid::ceres::RelativePoseResidual{l.measured[k],
                                                 rigid::Matrix6<double>::Identity() * 50});
    }
    problem.AddResidualBlock(f, nullptr, x[static_cast<std::size_t>(l.edges[k].first)].data(),
                             x[static_cast<std::size_t>(l.edges[k].second)].data());
  }
  for (SE3d& p : x) problem.SetManifold(p.data(), manifold);
  problem.SetParameterBlockConstant(x[0].data());
  Solver::Options so;
  so.max_num_iterations = 100;
  so.function_tolerance = 1e-16;
  so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-16;
  Solver::Summary summary;
  Solve(so, &problem, &summary);
  EXPECT_TRUE(summary.IsSolutionUsable()) << summary.BriefReport();
  return summary.final_cost;
}

TEST(CeresSolve, SameOptimumAsCeresQuaternionManifold) {
  const Loop l = make_loop();
  rigid::ceres::SE3Manifold right;
  rigid::ceres::SE3LeftManifold left;
  ProductManifold<EigenQuaternionManifold, EuclideanManifold<3>> eigen_q;
  std::vector<SE3d> xr, xl, xe, xa;
  const double cr = solve(l, &right, true, xr);
  const double cl = solve(l, &left, true, xl);
  const double ce = solve(l, &eigen_q, false, xe);
  const double ca = solve(l, &eigen_q, true, xa);
  EXPECT_NEAR(cl, cr, 1e-9 * cr);
  EXPECT_NEAR(ce, cr, 1e-9 * cr);
  EXPECT_NEAR(ca, cr, 1e-9 * cr);
  double dmax = 0;
  for (std::size_t i = 0; i < xr.size(); ++i) {
    dmax = std::max(
        {dmax, xr[i].minus(xe[i]).norm(), xr[i].minus(xl[i]).norm(), xr[i].minus(xa[i]).norm()});
  }
  EXPECT_LT(dmax, 1e-6);
  std::printf(
      "[ figures  ] loop of 12 poses: final cost %.12g (rigid right), %.12g (left), "
      "%.12g (Ceres EigenQuaternion x Euclidean, autodiff); max pose difference %.1e\n",
      cr, cl, ce, dmax);
  // The optimum is near the truth: the measurement noise is 0.02 per component.
  for (std::size_t i = 0; i < xr.size(); ++i) EXPECT_LT(xr[i].minus(l.truth[i]).norm(), 0.1);
}

}  // namespace
