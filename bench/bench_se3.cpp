// SE3 benchmarks: rigid::SE3d against Eigen's Isometry3d (compose, transform points) and
// against the SO3 exp/log baselines (Quaterniond(AngleAxisd(...)), AngleAxisd(q)) for the
// full SE3 exp and log. Every kernel maps a batch of kBatch inputs to kBatch outputs; rigid
// and its baseline see the same inputs.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <rigid/rigid.hpp>
#include <vector>

#include "common.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::kBatch;
using rigid_bench::make_batch;
using rigid_bench::run_map;
using rigid_bench::run_zip;

rigid::SE3d random_pose(std::mt19937_64& gen) { return rigid::SE3d::random(gen, 2.0); }

std::vector<Eigen::Isometry3d> to_isometries(const std::vector<rigid::SE3d>& poses) {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(poses.size());
  for (const auto& p : poses) out.push_back(p.to_isometry());
  return out;
}

Eigen::Vector3d random_point(std::mt19937_64& gen) {
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  return Eigen::Vector3d(u(gen), u(gen), u(gen));
}

/// A twist (v, w) with v in [-1, 1]^3 and w of uniformly random direction and angle in (0, pi).
rigid::Vector6<double> random_twist(std::mt19937_64& gen) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(1e-3, 3.14);
  Eigen::Vector3d axis(n(gen), n(gen), n(gen));
  axis.normalize();
  rigid::Vector6<double> xi;
  xi << u(gen), u(gen), u(gen), angle(gen) * axis;
  return xi;
}

void compose_rigid(benchmark::State& state) {
  const auto a = make_batch(random_pose), b = make_batch(random_pose);
  std::vector<rigid::SE3d> out(kBatch);
  run_zip(state, a, b, out, [](const rigid::SE3d& x, const rigid::SE3d& y) { return x * y; });
}
void compose_eigen(benchmark::State& state) {
  const auto a = to_isometries(make_batch(random_pose)), b = to_isometries(make_batch(random_pose));
  std::vector<Eigen::Isometry3d> out(kBatch);
  run_zip(state, a, b, out,
          [](const Eigen::Isometry3d& x, const Eigen::Isometry3d& y) { return x * y; });
}

void transform_point_rigid(benchmark::State& state) {
  const auto poses = make_batch(random_pose);
  const auto points = make_batch(random_point);
  std::vector<Eigen::Vector3d> out(kBatch);
  run_zip(state, poses, points, out,
          [](const rigid::SE3d& g, const Eigen::Vector3d& p) { return Eigen::Vector3d(g * p); });
}
void transform_point_eigen(benchmark::State& state) {
  const auto poses = to_isometries(make_batch(random_pose));
  const auto points = make_batch(random_point);
  std::vector<Eigen::Vector3d> out(kBatch);
  run_zip(state, poses, points, out, [](const Eigen::Isometry3d& g, const Eigen::Vector3d& p) {
    return Eigen::Vector3d(g * p);
  });
}

/// The same 1024 points (columns of a 3xN matrix) for both kernels.
Eigen::Matrix3Xd point_cloud() {
  const auto points = make_batch(random_point);
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = points[i];
  return m;
}
void transform_points_one_pose_rigid(benchmark::State& state) {
  const rigid::SE3d pose = random_pose(rigid_bench::rng());
  const Eigen::Matrix3Xd points = point_cloud();
  Eigen::Matrix3Xd out(3, points.cols());
  for (auto _ : state) {
    pose.transform_points(points, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * points.cols());
}
void transform_points_one_pose_eigen(benchmark::State& state) {
  const Eigen::Isometry3d pose = random_pose(rigid_bench::rng()).to_isometry();
  const Eigen::Matrix3Xd points = point_cloud();
  Eigen::Matrix3Xd out(3, points.cols());
  for (auto _ : state) {
    for (Eigen::Index i = 0; i < points.cols(); ++i) out.col(i) = pose * points.col(i);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * points.cols());
}
/// Eigen's own batch product Isometry3d * Matrix3Xd, for reference.
void transform_points_one_pose_eigen_batch(benchmark::State& state) {
  const Eigen::Isometry3d pose = random_pose(rigid_bench::rng()).to_isometry();
  const Eigen::Matrix3Xd points = point_cloud();
  Eigen::Matrix3Xd out(3, points.cols());
  for (auto _ : state) {
    out.noalias() = pose * points;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * points.cols());
}

void exp_rigid(benchmark::State& state) {
  const auto xi = make_batch(random_twist);
  std::vector<rigid::SE3d> out(kBatch);
  run_map(state, xi, out, [](const rigid::Vector6<double>& x) { return rigid::SE3d::exp(x); });
}
void exp_eigen_so3(benchmark::State& state) {
  const auto xi = make_batch(random_twist);
  std::vector<Eigen::Vector3d> w(xi.size());
  for (std::size_t i = 0; i < xi.size(); ++i) w[i] = xi[i].tail<3>();
  std::vector<Eigen::Quaterniond> out(kBatch);
  run_map(state, w, out, [](const Eigen::Vector3d& v) {
    const double n = v.norm();
    return Eigen::Quaterniond(Eigen::AngleAxisd(n, v / n));
  });
}

void log_rigid(benchmark::State& state) {
  const auto poses = make_batch(random_pose);
  std::vector<rigid::Vector6<double>> out(kBatch);
  run_map(state, poses, out, [](const rigid::SE3d& g) { return g.log(); });
}
void log_eigen_so3(benchmark::State& state) {
  const auto poses = make_batch(random_pose);
  std::vector<Eigen::Quaterniond> q(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) q[i] = poses[i].quaternion().to_eigen();
  std::vector<Eigen::Vector3d> out(kBatch);
  run_map(state, q, out, [](const Eigen::Quaterniond& x) {
    const Eigen::AngleAxisd aa(x);
    return Eigen::Vector3d(aa.angle() * aa.axis());
  });
}

[[maybe_unused]] const bool registered = [] {
  add("se3/compose/rigid", compose_rigid, 2.0);
  add("se3/compose/eigen", compose_eigen);
  add("se3/transform_point/rigid", transform_point_rigid, 0.6);
  add("se3/transform_point/eigen", transform_point_eigen);
  add("se3/transform_points_one_pose/rigid", transform_points_one_pose_rigid, 1.0);
  add("se3/transform_points_one_pose/eigen", transform_points_one_pose_eigen);
  add("se3/transform_points_one_pose/eigen_batch", transform_points_one_pose_eigen_batch);
  add("se3/exp/rigid", exp_rigid, 1.0 / 2.5);
  add("se3/exp/eigen_so3_exp", exp_eigen_so3);
  add("se3/log/rigid", log_rigid, 1.0 / 2.5);
  add("se3/log/eigen_so3_log", log_eigen_so3);
  return true;
}();

}  // namespace
