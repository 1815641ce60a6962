// Euler-angle kernels against Eigen's own code for the same job (Z-X-Y, the headline
// sequence): angles -> matrix, angles -> quaternion, matrix -> angles, quaternion -> angles.
#include <Eigen/Geometry>
#include <random>
#include <rigid/euler.hpp>
#include <vector>

#include "common.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::make_batch;
using rigid_bench::run_map;

/// Z-X-Y angles (yaw, roll, pitch) uniform in (-pi, pi) x (-pi/2, pi/2) x (-pi, pi).
Eigen::Vector3d random_zxy(std::mt19937_64& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double p = rigid::pi<double>();
  return Eigen::Vector3d(p * u(gen), 0.5 * p * u(gen), p * u(gen));
}

Eigen::Matrix3d random_matrix(std::mt19937_64& gen) { return rigid::SO3d::random(gen).matrix(); }

Eigen::Quaterniond random_quaternion(std::mt19937_64& gen) {
  return rigid::SO3d::random(gen).quaternion().to_eigen();
}

/// Eigen's composition Rz(yaw) Rx(roll) Ry(pitch) of three AngleAxis (a quaternion product).
Eigen::Quaterniond eigen_zxy_quaternion(const Eigen::Vector3d& a) {
  return Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitY());
}

const bool registered = [] {
  add(
      "euler/zxy_to_matrix/rigid",
      [](benchmark::State& state) {
        const auto in = make_batch(random_zxy);
        std::vector<Eigen::Matrix3d> out(in.size());
        run_map(state, in, out, [](const Eigen::Vector3d& a) {
          return rigid::EulerZXYd(a[0], a[1], a[2]).matrix();
        });
      },
      2.5);
  add("euler/zxy_to_matrix/eigen", [](benchmark::State& state) {
    const auto in = make_batch(random_zxy);
    std::vector<Eigen::Matrix3d> out(in.size());
    run_map(state, in, out, [](const Eigen::Vector3d& a) {
      return (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitX()) *
              Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
    });
  });

  add(
      "euler/zxy_to_quaternion/rigid",
      [](benchmark::State& state) {
        const auto in = make_batch(random_zxy);
        std::vector<rigid::Quaterniond> out(in.size());
        run_map(state, in, out, [](const Eigen::Vector3d& a) {
          return rigid::EulerZXYd(a[0], a[1], a[2]).to_quaternion();
        });
      },
      1.2);
  add("euler/zxy_to_quaternion/eigen", [](benchmark::State& state) {
    const auto in = make_batch(random_zxy);
    std::vector<Eigen::Quaterniond> out(in.size());
    run_map(state, in, out, eigen_zxy_quaternion);
  });

  add(
      "euler/matrix_to_zxy/rigid",
      [](benchmark::State& state) {
        const auto in = make_batch(random_matrix);
        std::vector<Eigen::Vector3d> out(in.size());
        // The validating factory (orthonormality and determinant checks included).
        run_map(state, in, out,
                [](const Eigen::Matrix3d& r) { return rigid::EulerZXYd::from_matrix(r).angles(); });
      },
      1.2);
  add("euler/matrix_to_zxy/eigen", [](benchmark::State& state) {
    const auto in = make_batch(random_matrix);
    std::vector<Eigen::Vector3d> out(in.size());
    run_map(state, in, out, [](const Eigen::Matrix3d& r) { return r.eulerAngles(2, 0, 1); });
  });

  add(
      "euler/quaternion_to_zxy/rigid",
      [](benchmark::State& state) {
        const auto in = make_batch(random_quaternion);
        std::vector<Eigen::Vector3d> out(in.size());
        run_map(state, in, out, [](const Eigen::Quaterniond& q) {
          return rigid::EulerZXYd::from_quaternion(q).angles();
        });
      },
      1.5);
  add("euler/quaternion_to_zxy/eigen", [](benchmark::State& state) {
    const auto in = make_batch(random_quaternion);
    std::vector<Eigen::Vector3d> out(in.size());
    run_map(state, in, out,
            [](const Eigen::Quaterniond& q) { return q.toRotationMatrix().eulerAngles(2, 0, 1); });
  });
  return true;
}();

}  // namespace
