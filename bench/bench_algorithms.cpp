// The algorithms of align.hpp against Eigen's own code for the same job: align_points (the
// rigid Kabsch fit, with its residual RMS) against Eigen::umeyama(a, b, false) on the same
// 3 x N point sets, at 10 and 10^4 points (`align/points_10/rigid`, `.../eigen`).
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>

#include "common.hpp"
#include "rigid/align.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::target_for;

/// A point set of n columns and its image under a random motion plus noise (fixed seed).
template <class T>
const std::pair<rigid::Matrix3X<T>, rigid::Matrix3X<T>>& point_sets(Eigen::Index n) {
  static std::vector<std::pair<Eigen::Index, std::pair<rigid::Matrix3X<T>, rigid::Matrix3X<T>>>>
      cache;
  for (const auto& c : cache)
    if (c.first == n) return c.second;
  auto& g = rigid_bench::rng();
  std::normal_distribution<double> noise(0.0, 0.01);
  rigid::Matrix3X<double> a(3, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) a(k, i) = noise(g) * 100;
  const auto pose = rigid::SE3d::random(g, 2.0);
  rigid::Matrix3X<double> b(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    b.col(i) = pose * rigid::Vector3<double>(a.col(i));
    for (int k = 0; k < 3; ++k) b(k, i) += noise(g);
  }
  cache.emplace_back(n, std::make_pair(a.cast<T>().eval(), b.cast<T>().eval()));
  return cache.back().second;
}

/// Runs `f(a, b)` on the point sets of n columns each iteration; items/s count problems.
template <class T, class F>
void run_align(benchmark::State& state, Eigen::Index n, F&& f) {
  const auto& [a, b] = point_sets<T>(n);
  for (auto _ : state) {
    auto r = f(a, b);
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

template <class T>
void register_align() {
  const std::string g = rigid_bench::group<T>("align");
  for (Eigen::Index n : {Eigen::Index(10), Eigen::Index(10000)}) {
    const std::string k = g + "/points_" + std::to_string(n);
    add(
        k + "/rigid",
        [n](benchmark::State& s) {
          run_align<T>(s, n, [](const rigid::Matrix3X<T>& a, const rigid::Matrix3X<T>& b) {
            return rigid::align_points(a, b);
          });
        },
        target_for<T>(1.5));
    add(k + "/eigen", [n](benchmark::State& s) {
      run_align<T>(s, n, [](const rigid::Matrix3X<T>& a, const rigid::Matrix3X<T>& b) {
        return Eigen::Matrix<T, 4, 4>(Eigen::umeyama(a, b, false));
      });
    });
  }
}

// Double only: Eigen::umeyama for float trips GCC 12's -Warray-bounds (Eigen's 4-wide packet
// load of a 3-vector into a column of its 4x4 result), a false positive in the baseline.
[[maybe_unused]] const bool registered = [] {
  register_align<double>();
  return true;
}();

}  // namespace
