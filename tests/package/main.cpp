// Consumer of an installed rigid: built by the package test against a temporary prefix with
// find_package(rigid). It checks a result that only a working rigid produces.
#include <cmath>
#include <iostream>
#include <rigid/rigid.hpp>

int main() {
  // The notes' worked example: Rot(x, pi/4) (1, 2, 1) + (1, -3, 1) = (2, -2.2929, 3.1213).
  const rigid::SO3d r = rigid::SO3d::rot_x(rigid::pi<double>() / 4);
  const Eigen::Vector3d q = r * Eigen::Vector3d(1, 2, 1) + Eigen::Vector3d(1, -3, 1);
  const Eigen::Vector3d expected(2, std::sqrt(0.5) - 3, 3 * std::sqrt(0.5) + 1);
  if ((q - expected).norm() > 1e-14) {
    std::cerr << "consumer: wrong result " << q.transpose() << "\n";
    return 1;
  }
  std::cout << "consumer: rigid "
            << "found and usable: q = " << q.transpose() << "\n";
  return 0;
}
