// Sim3 and SE23 benchmarks, double (`sim3/...`, `se23/...`) and float (`sim3f/...`,
// `se23f/...`). Eigen has neither group, so the baseline is the stand-in an Eigen user writes:
// the homogeneous matrix, a Matrix4 [[s R, t], [0, 1]] for Sim3 and a Matrix<5, 5>
// [[R, v, p], [0, 1, 0], [0, 0, 1]] for SE23, composed by matrix products and acting on points
// as (p, 1) (Sim3) or (p, 0, 1) (SE23); for exp and log, Eigen's generic matrix exponential is
// not in Eigen proper, so they are listed without a pair. Every kernel maps a batch of kBatch
// inputs to kBatch outputs; rigid and its baseline see the same elements.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <random>
#include <rigid/rigid.hpp>
#include <vector>

#include "common.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::convert;
using rigid_bench::group;
using rigid_bench::make_batch;
using rigid_bench::run_map;
using rigid_bench::run_zip;
using rigid_bench::target_for;

template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using M4 = Eigen::Matrix<T, 4, 4>;
template <class T>
using M5 = Eigen::Matrix<T, 5, 5>;
template <class T>
using V5 = Eigen::Matrix<T, 5, 1>;

/// Two batches of similarities (uniform rotation, translation in [-2, 2]^3, log-scale in
/// [-1, 1]), drawn in double and cast.
template <class T>
const std::vector<rigid::Sim3<T>>& sims(int which) {
  auto make = [](std::mt19937_64& g) { return rigid::Sim3d::random(g, 2.0); };
  static const auto a = make_batch(make);
  static const auto b = make_batch(make);
  static const auto ta = convert(a, [](const rigid::Sim3d& x) { return x.cast<T>(); });
  static const auto tb = convert(b, [](const rigid::Sim3d& x) { return x.cast<T>(); });
  return which == 0 ? ta : tb;
}
/// Two batches of extended poses (SE3::random with scale 2 and a velocity in [-2, 2]^3).
template <class T>
const std::vector<rigid::SE23<T>>& extended(int which) {
  auto make = [](std::mt19937_64& g) { return rigid::SE23d::random(g, 2.0); };
  static const auto a = make_batch(make);
  static const auto b = make_batch(make);
  static const auto ta = convert(a, [](const rigid::SE23d& x) { return x.cast<T>(); });
  static const auto tb = convert(b, [](const rigid::SE23d& x) { return x.cast<T>(); });
  return which == 0 ? ta : tb;
}
template <class T>
const std::vector<V3<T>>& points() {
  static const auto v = make_batch([](std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    return V3<T>(static_cast<T>(u(g)), static_cast<T>(u(g)), static_cast<T>(u(g)));
  });
  return v;
}
/// The points as the homogeneous vectors the matrix stand-ins act on: (p, 1) for Sim3.
template <class T>
std::vector<Eigen::Matrix<T, 4, 1>> points4() {
  return convert(points<T>(),
                 [](const V3<T>& p) { return Eigen::Matrix<T, 4, 1>(p(0), p(1), p(2), T(1)); });
}
/// (p, 0, 1) for SE23's 5x5 form.
template <class T>
std::vector<V5<T>> points5() {
  return convert(points<T>(), [](const V3<T>& p) {
    V5<T> h;
    h << p, T(0), T(1);
    return h;
  });
}

template <class T>
void register_sim3_se23() {
  using S = rigid::Sim3<T>;
  using X = rigid::SE23<T>;
  const std::string gs = group<T>("sim3");
  const std::string ge = group<T>("se23");

  add(
      gs + "/compose/rigid",
      [](benchmark::State& s) {
        run_zip(s, sims<T>(0), sims<T>(1), [](const S& a, const S& b) { return a * b; });
      },
      target_for<T>(1.0));
  add(gs + "/compose/eigen", [](benchmark::State& s) {
    const auto a = convert(sims<T>(0), [](const S& x) { return x.matrix(); });
    const auto b = convert(sims<T>(1), [](const S& x) { return x.matrix(); });
    run_zip(s, a, b, [](const M4<T>& x, const M4<T>& y) { return M4<T>(x * y); });
  });
  add(
      gs + "/act/rigid",
      [](benchmark::State& s) {
        run_zip(s, sims<T>(0), points<T>(),
                [](const S& a, const V3<T>& p) { return V3<T>(a * p); });
      },
      target_for<T>(1.0));
  add(gs + "/act/eigen", [](benchmark::State& s) {
    const auto a = convert(sims<T>(0), [](const S& x) { return x.matrix(); });
    run_zip(s, a, points4<T>(), [](const M4<T>& x, const Eigen::Matrix<T, 4, 1>& p) {
      return Eigen::Matrix<T, 4, 1>(x * p);
    });
  });
  add(gs + "/inverse/rigid",
      [](benchmark::State& s) { run_map(s, sims<T>(0), [](const S& a) { return a.inverse(); }); });
  add(gs + "/inverse/eigen", [](benchmark::State& s) {
    const auto a = convert(sims<T>(0), [](const S& x) { return x.matrix(); });
    run_map(s, a, [](const M4<T>& x) { return M4<T>(x.inverse()); });
  });
  add(gs + "/log/rigid",
      [](benchmark::State& s) { run_map(s, sims<T>(0), [](const S& a) { return a.log(); }); });
  add(gs + "/exp/rigid", [](benchmark::State& s) {
    const auto xi = convert(sims<T>(0), [](const S& a) { return a.log(); });
    run_map(s, xi, [](const typename S::Tangent& t) { return S::exp(t); });
  });

  add(
      ge + "/compose/rigid",
      [](benchmark::State& s) {
        run_zip(s, extended<T>(0), extended<T>(1), [](const X& a, const X& b) { return a * b; });
      },
      target_for<T>(1.0));
  add(ge + "/compose/eigen", [](benchmark::State& s) {
    const auto a = convert(extended<T>(0), [](const X& x) { return x.matrix(); });
    const auto b = convert(extended<T>(1), [](const X& x) { return x.matrix(); });
    run_zip(s, a, b, [](const M5<T>& x, const M5<T>& y) { return M5<T>(x * y); });
  });
  add(
      ge + "/act/rigid",
      [](benchmark::State& s) {
        run_zip(s, extended<T>(0), points<T>(),
                [](const X& a, const V3<T>& p) { return V3<T>(a * p); });
      },
      target_for<T>(1.0));
  add(ge + "/act/eigen", [](benchmark::State& s) {
    const auto a = convert(extended<T>(0), [](const X& x) { return x.matrix(); });
    run_zip(s, a, points5<T>(), [](const M5<T>& x, const V5<T>& p) { return V5<T>(x * p); });
  });
  add(ge + "/inverse/rigid", [](benchmark::State& s) {
    run_map(s, extended<T>(0), [](const X& a) { return a.inverse(); });
  });
  add(ge + "/inverse/eigen", [](benchmark::State& s) {
    const auto a = convert(extended<T>(0), [](const X& x) { return x.matrix(); });
    run_map(s, a, [](const M5<T>& x) { return M5<T>(x.inverse()); });
  });
  add(ge + "/log/rigid",
      [](benchmark::State& s) { run_map(s, extended<T>(0), [](const X& a) { return a.log(); }); });
  add(ge + "/exp/rigid", [](benchmark::State& s) {
    const auto xi = convert(extended<T>(0), [](const X& a) { return a.log(); });
    run_map(s, xi, [](const typename X::Tangent& t) { return X::exp(t); });
  });
}

[[maybe_unused]] const bool registered = [] {
  rigid_bench::for_float_and_double(
      [](auto tag) { register_sim3_se23<typename decltype(tag)::type>(); });
  return true;
}();

}  // namespace
