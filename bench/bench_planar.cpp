// SO2 and SE2 against Eigen's planar types for the same job, for double (`so2/...`, `se2/...`)
// and float (`so2f/...`, `se2f/...`): Eigen::Rotation2D (which stores the angle) for SO2 and
// Eigen::Isometry2 (a 3x3 matrix) for SE2. Where Eigen has no such operation (SE2 exp and log)
// the baseline is the textbook closed form written with Eigen's types and std::sin/cos/atan2,
// the code a user would otherwise write; its IMPL is still `eigen`. The batch kernels
// (rigid/batch/so2.hpp, se2.hpp) are paired in bench_batch.cpp.
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "common.hpp"
#include "planar.hpp"
#include "rigid/se2.hpp"
#include "rigid/so2.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::convert;
using rigid_bench::eigen_se2_exp;
using rigid_bench::eigen_se2_log;
using rigid_bench::group;
using rigid_bench::make_batch;
using rigid_bench::run_map;
using rigid_bench::run_zip;
using rigid_bench::target_for;

using rigid_bench::Iso2;
using rigid_bench::Rot2;
using rigid_bench::V2;
using rigid_bench::V3;

/// Two independent batches of uniform planar poses (drawn in double, then cast).
template <class T>
const std::vector<rigid::SE2<T>>& poses(int which) {
  static const auto a = make_batch([](auto& g) { return rigid::SE2d::random(g, 5.0); });
  static const auto b = make_batch([](auto& g) { return rigid::SE2d::random(g, 5.0); });
  static const auto ta = convert(a, [](const rigid::SE2d& x) { return x.cast<T>(); });
  static const auto tb = convert(b, [](const rigid::SE2d& x) { return x.cast<T>(); });
  return which == 0 ? ta : tb;
}
template <class T>
std::vector<rigid::SO2<T>> rotations(int which) {
  return convert(poses<T>(which), [](const rigid::SE2<T>& x) { return rigid::SO2<T>(x.so2()); });
}
template <class T>
std::vector<Rot2<T>> eigen_rotations(int which) {
  return convert(poses<T>(which), [](const rigid::SE2<T>& x) { return Rot2<T>(x.angle()); });
}
template <class T>
std::vector<Iso2<T>> isometries(int which) {
  return convert(poses<T>(which), [](const rigid::SE2<T>& x) { return x.to_isometry(); });
}
template <class T>
const std::vector<V2<T>>& points() {
  static const auto p = make_batch([](auto& g) {
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    return V2<double>(u(g), u(g));
  });
  static const auto tp = convert(p, [](const V2<double>& x) { return V2<T>(x.cast<T>()); });
  return tp;
}
/// Twists (vx, vy, w) with w in (-pi, pi] and |v| up to 5.
template <class T>
std::vector<V3<T>> twists() {
  return convert(poses<T>(0), [](const rigid::SE2<T>& x) {
    return V3<T>(x.translation()(0), x.translation()(1), x.angle());
  });
}

template <class T>
void register_planar() {
  using R = rigid::SO2<T>;
  using P = rigid::SE2<T>;
  const std::string g2 = group<T>("so2"), g3 = group<T>("se2");

  // Rotation2D composes by adding angles (and pays a sine and cosine at every action); rigid
  // multiplies unit complex numbers with a norm step.
  add(
      g2 + "/compose/rigid",
      [](benchmark::State& s) {
        run_zip(s, rotations<T>(0), rotations<T>(1), [](const R& a, const R& b) { return a * b; });
      },
      target_for<T>(1.0));
  add(g2 + "/compose/eigen", [](benchmark::State& s) {
    run_zip(s, eigen_rotations<T>(0), eigen_rotations<T>(1),
            [](const Rot2<T>& a, const Rot2<T>& b) { return Rot2<T>(a * b); });
  });
  add(
      g2 + "/act/rigid",
      [](benchmark::State& s) {
        run_zip(s, rotations<T>(0), points<T>(),
                [](const R& r, const V2<T>& p) { return V2<T>(r * p); });
      },
      target_for<T>(1.0));
  add(g2 + "/act/eigen", [](benchmark::State& s) {
    run_zip(s, eigen_rotations<T>(0), points<T>(),
            [](const Rot2<T>& r, const V2<T>& p) { return V2<T>(r * p); });
  });
  add(g2 + "/log/rigid",
      [](benchmark::State& s) { run_map(s, rotations<T>(0), [](const R& r) { return r.log(); }); });
  add(g2 + "/log/eigen", [](benchmark::State& s) {
    run_map(s, eigen_rotations<T>(0), [](const Rot2<T>& r) { return r.smallestAngle(); });
  });

  add(
      g3 + "/compose/rigid",
      [](benchmark::State& s) {
        run_zip(s, poses<T>(0), poses<T>(1), [](const P& a, const P& b) { return a * b; });
      },
      target_for<T>(1.0));
  add(g3 + "/compose/eigen", [](benchmark::State& s) {
    run_zip(s, isometries<T>(0), isometries<T>(1),
            [](const Iso2<T>& a, const Iso2<T>& b) { return Iso2<T>(a * b); });
  });
  add(
      g3 + "/act/rigid",
      [](benchmark::State& s) {
        run_zip(s, poses<T>(0), points<T>(),
                [](const P& x, const V2<T>& p) { return V2<T>(x * p); });
      },
      target_for<T>(1.0));
  add(g3 + "/act/eigen", [](benchmark::State& s) {
    run_zip(s, isometries<T>(0), points<T>(),
            [](const Iso2<T>& x, const V2<T>& p) { return V2<T>(x * p); });
  });
  add(g3 + "/inverse/rigid",
      [](benchmark::State& s) { run_map(s, poses<T>(0), [](const P& x) { return x.inverse(); }); });
  add(g3 + "/inverse/eigen", [](benchmark::State& s) {
    run_map(s, isometries<T>(0), [](const Iso2<T>& x) { return Iso2<T>(x.inverse()); });
  });
  add(g3 + "/exp/rigid", [](benchmark::State& s) {
    run_map(s, twists<T>(), [](const V3<T>& xi) { return P::exp(xi); });
  });
  add(g3 + "/exp/eigen", [](benchmark::State& s) {
    run_map(s, twists<T>(), [](const V3<T>& xi) { return eigen_se2_exp<T>(xi); });
  });
  add(g3 + "/log/rigid",
      [](benchmark::State& s) { run_map(s, poses<T>(0), [](const P& x) { return x.log(); }); });
  add(g3 + "/log/eigen", [](benchmark::State& s) {
    run_map(s, isometries<T>(0), [](const Iso2<T>& x) { return eigen_se2_log<T>(x); });
  });
}

[[maybe_unused]] const bool registered = [] {
  rigid_bench::for_float_and_double([](auto tag) {
    using T = typename decltype(tag)::type;
    register_planar<T>();
  });
  return true;
}();

}  // namespace
