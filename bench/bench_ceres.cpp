// rigid/ceres.hpp against Ceres's own tools for the same job, in the same run:
// - ceres/relative_pose_eval: one evaluation (residual and both 6x7 Jacobians) of the
//   relative-pose residual L log(Z^-1 T_a^-1 T_b), rigid's analytic RelativePoseCost against
//   the same functor through ceres::AutoDiffCostFunction (what a user writes without
//   analytic Jacobians). Target: rigid at least 2x.
// - ceres/posegraph_solve: a whole solve of a sphere-like pose graph (10 rings of 20 poses,
//   odometry and loop closures, seeded noise), rigid's analytic cost with SE3Manifold against
//   Ceres's pose_graph_3d parameterisation: the autodiff residual on
//   EigenQuaternionManifold x EuclideanManifold<3>. Target: no slower (ratio >= 1).
#include <ceres/autodiff_cost_function.h>
#include <ceres/problem.h>
#include <ceres/product_manifold.h>
#include <ceres/solver.h>

#include <cmath>
#include <memory>
#include <random>
#include <rigid/ceres.hpp>
#include <vector>

#include "common.hpp"

namespace {

using rigid::SE3d;
using rigid::SO3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = rigid::Matrix6<double>;
using AutoDiffRelativePose =
    ceres::AutoDiffCostFunction<rigid::ceres::RelativePoseResidual, 6, 7, 7>;

/// A random edge: the two poses, the measurement and a full square-root information.
struct EdgeCase {
  SE3d a, b, z;
  Mat6 L;
};

const std::vector<EdgeCase>& edge_cases() {
  static const auto v = rigid_bench::make_batch([](auto& g) {
    std::normal_distribution<double> n(0.0, 0.1);
    EdgeCase e{SE3d::random(g, 5.0), SE3d::random(g, 5.0), SE3d::random(g, 5.0), Mat6::Identity()};
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) e.L(i, j) += n(g);
    }
    return e;
  });
  return v;
}

template <class Cost>
void run_eval(benchmark::State& state, const std::vector<std::unique_ptr<Cost>>& costs) {
  const auto& cases = edge_cases();
  double r[6], ja[42], jb[42];
  double* jac[2] = {ja, jb};
  for (auto _ : state) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const double* x[2] = {cases[i].a.data(), cases[i].b.data()};
      costs[i]->Evaluate(x, r, jac);
      benchmark::DoNotOptimize(r);
      benchmark::DoNotOptimize(ja);
      benchmark::DoNotOptimize(jb);
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cases.size()));
}

/// The sphere graph of the solve benchmark: truth on rings of radius 10 m, measurements
/// T_ab exp(n) with n ~ N(0, diag(0.05^2 I, 0.01^2 I)), the vertices dead-reckoned.
struct Graph {
  std::vector<SE3d> initial;
  std::vector<std::pair<int, int>> edges;
  std::vector<SE3d> measured;
  Mat6 L;
};

const Graph& sphere_graph() {
  static const Graph g = [] {
    const int rings = 10, per_ring = 20;
    const double pi = rigid::pi<double>();
    std::vector<SE3d> truth;
    for (int r = 0; r < rings; ++r) {
      const double lat = -pi / 2 + pi * (r + 1) / (rings + 1);
      for (int k = 0; k < per_ring; ++k) {
        const double lon = 2 * pi * k / per_ring;
        const SO3d rot = SO3d::rot_z(lon + pi / 2) * SO3d::rot_x(pi / 2 - lat);
        truth.emplace_back(rot,
                           Eigen::Vector3d(10 * std::cos(lat) * std::cos(lon),
                                           10 * std::cos(lat) * std::sin(lon), 10 * std::sin(lat)));
      }
    }
    std::mt19937_64 gen(2500);
    std::normal_distribution<double> nt(0.0, 0.05), nr(0.0, 0.01);
    Graph out;
    out.L = Vec6(20, 20, 20, 100, 100, 100).asDiagonal();
    const int n = rings * per_ring;
    for (int i = 0; i + 1 < n; ++i) out.edges.emplace_back(i, i + 1);
    for (int i = per_ring; i < n; ++i) out.edges.emplace_back(i - per_ring, i);
    for (const auto& [i, j] : out.edges) {
      const Vec6 noise(nt(gen), nt(gen), nt(gen), nr(gen), nr(gen), nr(gen));
      out.measured.push_back(truth[std::size_t(i)].inverse() * truth[std::size_t(j)] *
                             SE3d::exp(noise));
    }
    out.initial.push_back(truth[0]);
    for (int i = 0; i + 1 < n; ++i)
      out.initial.push_back(out.initial.back() * out.measured[std::size_t(i)]);
    return out;
  }();
  return g;
}

/// One whole solve from the dead-reckoned start (problem construction included).
void run_solve(benchmark::State& state, bool use_rigid) {
  const Graph& g = sphere_graph();
  rigid::ceres::SE3Manifold rigid_manifold;
  ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>
      ceres_manifold;
  double final_cost = 0;
  for (auto _ : state) {
    std::vector<SE3d> x = g.initial;
    ceres::Problem::Options po;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    for (std::size_t k = 0; k < g.edges.size(); ++k) {
      ceres::CostFunction* f = nullptr;
      if (use_rigid) {
        f = new rigid::ceres::RelativePoseCost(g.measured[k], g.L);
      } else {
        f = new AutoDiffRelativePose(new rigid::ceres::RelativePoseResidual{g.measured[k], g.L});
      }
      problem.AddResidualBlock(f, nullptr, x[std::size_t(g.edges[k].first)].data(),
                               x[std::size_t(g.edges[k].second)].data());
    }
    for (SE3d& p : x) {
      problem.SetManifold(
          p.data(), use_rigid ? static_cast<ceres::Manifold*>(&rigid_manifold) : &ceres_manifold);
    }
    problem.SetParameterBlockConstant(x[0].data());
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.max_num_iterations = 50;
    so.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    final_cost = summary.final_cost;
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["final_cost"] = final_cost;
  state.SetItemsProcessed(state.iterations());
}

[[maybe_unused]] const bool registered = [] {
  static std::vector<std::unique_ptr<rigid::ceres::RelativePoseCost>> analytic;
  static std::vector<std::unique_ptr<AutoDiffRelativePose>> autodiff;
  for (const EdgeCase& e : edge_cases()) {
    analytic.push_back(std::make_unique<rigid::ceres::RelativePoseCost>(e.z, e.L));
    autodiff.push_back(
        std::make_unique<AutoDiffRelativePose>(new rigid::ceres::RelativePoseResidual{e.z, e.L}));
  }
  rigid_bench::add(
      "ceres/relative_pose_eval/rigid", [](benchmark::State& s) { run_eval(s, analytic); }, 2.0);
  rigid_bench::add("ceres/relative_pose_eval/autodiff",
                   [](benchmark::State& s) { run_eval(s, autodiff); });
  rigid_bench::add(
      "ceres/posegraph_solve/rigid", [](benchmark::State& s) { run_solve(s, true); }, 1.0)
      ->Unit(benchmark::kMillisecond);
  rigid_bench::add("ceres/posegraph_solve/ceres", [](benchmark::State& s) {
    run_solve(s, false);
  })->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
