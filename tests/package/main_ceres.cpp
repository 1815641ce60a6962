// Consumer of an installed rigid's ceres component (find_package(rigid COMPONENTS ceres),
// target rigid::ceres): solves a rotation prior with rigid's SO3 manifold from the identity.
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <iostream>
#include <rigid/ceres.hpp>

int main() {
  const rigid::SO3d prior = rigid::SO3d::exp(Eigen::Vector3d(0.3, -1.2, 2.0));
  rigid::SO3d r;
  ceres::Problem problem;
  problem.AddResidualBlock(new rigid::ceres::RotationPriorCost(prior, Eigen::Matrix3d::Identity()),
                           nullptr, r.data());
  problem.SetManifold(r.data(), new rigid::ceres::SO3Manifold);
  ceres::Solver::Options options;
  // Converge to rounding (the defaults stop at a relative cost change of 1e-6).
  options.function_tolerance = 1e-15;
  options.gradient_tolerance = 1e-15;
  options.parameter_tolerance = 1e-15;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  const double err = r.minus(prior).norm();
  if (!(err < 1e-10)) {
    std::cerr << "consumer_ceres: the solve missed the prior by " << err << "\n";
    return 1;
  }
  std::cout << "consumer_ceres: rigid::ceres found and usable: error " << err << "\n";
  return 0;
}
