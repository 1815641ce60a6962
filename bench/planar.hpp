// The Eigen-based stand-ins of the planar benchmarks (bench_planar.cpp, bench_batch.cpp): the
// textbook SE2 exp and log written with Eigen's types and std::sin/cos/atan2, the code a user
// of Eigen::Isometry2 would otherwise write (Eigen has no SE2 exp or log).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace rigid_bench {

template <class T>
using V2 = Eigen::Matrix<T, 2, 1>;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Rot2 = Eigen::Rotation2D<T>;
template <class T>
using Iso2 = Eigen::Transform<T, 2, Eigen::Isometry>;

/// The textbook SE2 exp written with Eigen's types: R = Rotation2D(w), t = V(w) v with
/// V = [[sin w, -(1 - cos w)], [1 - cos w, sin w]] / w (w != 0 for these inputs).
template <class T>
inline Iso2<T> eigen_se2_exp(const V3<T>& xi) {
  const T w = xi(2), s = std::sin(w), c = std::cos(w);
  Iso2<T> iso = Iso2<T>::Identity();
  iso.linear() << c, -s, s, c;
  iso.translation() << (s * xi(0) - (1 - c) * xi(1)) / w, ((1 - c) * xi(0) + s * xi(1)) / w;
  return iso;
}
/// The textbook SE2 log: w = Rotation2D(R).angle(), v = V(w)^-1 t with V^-1 =
/// (w/2) [[sin w/(1 - cos w), 1], [-1, sin w/(1 - cos w)]].
template <class T>
inline V3<T> eigen_se2_log(const Iso2<T>& iso) {
  const T w = Rot2<T>(iso.linear()).angle();
  const T h = w / 2, k = h * std::sin(w) / (1 - std::cos(w));
  const V2<T> t = iso.translation();
  return V3<T>(k * t(0) + h * t(1), -h * t(0) + k * t(1), w);
}

}  // namespace rigid_bench
