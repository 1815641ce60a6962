// SO3 kernels against Eigen's own Quaternion/AngleAxis code for the same job.
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "common.hpp"
#include "rigid/so3.hpp"

namespace {

using rigid::SO3d;
using rigid_bench::add;
using rigid_bench::make_batch;
using rigid_bench::run_map;
using rigid_bench::run_zip;

const std::vector<SO3d>& rotations() {
  static const auto v = make_batch([](auto& g) { return SO3d::random(g); });
  return v;
}
const std::vector<SO3d>& rotations2() {
  static const auto v = make_batch([](auto& g) { return SO3d::random(g); });
  return v;
}
std::vector<Eigen::Quaterniond> eigen_quaternions(const std::vector<SO3d>& r) {
  std::vector<Eigen::Quaterniond> q;
  for (const auto& x : r) q.push_back(x.quaternion().to_eigen());
  return q;
}
const std::vector<Eigen::Vector3d>& tangents() {
  static const auto v = make_batch([](auto& g) { return SO3d::random(g).log(); });
  return v;
}
const std::vector<Eigen::Vector3d>& points() {
  static const auto v = make_batch([](auto& g) {
    std::uniform_real_distribution<double> u(-10, 10);
    return Eigen::Vector3d(u(g), u(g), u(g));
  });
  return v;
}

const bool registered = [] {
  add(
      "so3/compose/rigid",
      [](benchmark::State& s) {
        std::vector<SO3d> out(rigid_bench::kBatch);
        run_zip(s, rotations(), rotations2(), out,
                [](const SO3d& a, const SO3d& b) { return a * b; });
      },
      1.0);
  add("so3/compose/eigen", [](benchmark::State& s) {
    const auto a = eigen_quaternions(rotations()), b = eigen_quaternions(rotations2());
    std::vector<Eigen::Quaterniond> out(rigid_bench::kBatch);
    run_zip(s, a, b, out,
            [](const Eigen::Quaterniond& x, const Eigen::Quaterniond& y) { return x * y; });
  });

  add(
      "so3/rotate/rigid",
      [](benchmark::State& s) {
        std::vector<Eigen::Vector3d> out(rigid_bench::kBatch);
        run_zip(s, rotations(), points(), out,
                [](const SO3d& r, const Eigen::Vector3d& p) { return Eigen::Vector3d(r * p); });
      },
      1.0);
  add("so3/rotate/eigen", [](benchmark::State& s) {
    const auto q = eigen_quaternions(rotations());
    std::vector<Eigen::Vector3d> out(rigid_bench::kBatch);
    run_zip(s, q, points(), out, [](const Eigen::Quaterniond& r, const Eigen::Vector3d& p) {
      return Eigen::Vector3d(r * p);
    });
  });

  add(
      "so3/exp/rigid",
      [](benchmark::State& s) {
        std::vector<SO3d> out(rigid_bench::kBatch);
        run_map(s, tangents(), out, [](const Eigen::Vector3d& w) { return SO3d::exp(w); });
      },
      1.0);
  add("so3/exp/eigen", [](benchmark::State& s) {
    std::vector<Eigen::Quaterniond> out(rigid_bench::kBatch);
    run_map(s, tangents(), out, [](const Eigen::Vector3d& w) {
      const double t = w.norm();
      return Eigen::Quaterniond(Eigen::AngleAxisd(t, w / t));
    });
  });

  add(
      "so3/log/rigid",
      [](benchmark::State& s) {
        std::vector<Eigen::Vector3d> out(rigid_bench::kBatch);
        run_map(s, rotations(), out, [](const SO3d& r) { return r.log(); });
      },
      1.3);
  add("so3/log/eigen", [](benchmark::State& s) {
    const auto q = eigen_quaternions(rotations());
    std::vector<Eigen::Vector3d> out(rigid_bench::kBatch);
    run_map(s, q, out, [](const Eigen::Quaterniond& x) {
      const Eigen::AngleAxisd aa(x);
      return Eigen::Vector3d(aa.angle() * aa.axis());
    });
  });

  add(
      "so3/matrix/rigid",
      [](benchmark::State& s) {
        std::vector<Eigen::Matrix3d> out(rigid_bench::kBatch);
        run_map(s, rotations(), out, [](const SO3d& r) { return r.matrix(); });
      },
      1.0);
  add("so3/matrix/eigen", [](benchmark::State& s) {
    const auto q = eigen_quaternions(rotations());
    std::vector<Eigen::Matrix3d> out(rigid_bench::kBatch);
    run_map(s, q, out, [](const Eigen::Quaterniond& x) { return x.toRotationMatrix(); });
  });

  add(
      "so3/from_matrix/rigid",
      [](benchmark::State& s) {
        std::vector<Eigen::Matrix3d> m;
        for (const auto& r : rotations()) m.push_back(r.matrix());
        std::vector<SO3d> out(rigid_bench::kBatch);
        run_map(s, m, out, [](const Eigen::Matrix3d& r) { return SO3d::from_matrix(r); });
      },
      0.7);
  add("so3/from_matrix/eigen", [](benchmark::State& s) {
    std::vector<Eigen::Matrix3d> m;
    for (const auto& r : rotations()) m.push_back(r.matrix());
    std::vector<Eigen::Quaterniond> out(rigid_bench::kBatch);
    run_map(s, m, out, [](const Eigen::Matrix3d& r) { return Eigen::Quaterniond(r); });
  });
  return true;
}();

}  // namespace
