// The B-splines of spline.hpp: the value, body velocity and acceleration of a cubic spline
// on SO3 and SE3 in closed form (`spline/so3_cubic/rigid`) against the same three quantities
// by central differences of the value (`spline/so3_cubic/numdiff`: the value at t and t +- h,
// velocity log(X(t-h)^-1 X(t+h)) / 2h and acceleration (log(X(t)^-1 X(t+h)) -
// log(X(t-h)^-1 X(t))) / h^2), the stand-in users write without closed-form derivatives.
// Both sides evaluate the same 1024 times on the same spline.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "common.hpp"
#include "rigid/spline.hpp"

namespace {

using rigid_bench::add;

/// A spline over 64 control points, each a random step of up to 1 (rad, m) from the last.
template <class G>
rigid::UniformBSpline<G, 4> make_spline() {
  auto& g = rigid_bench::rng();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<G> pts{G::random(g)};
  for (int i = 1; i < 64; ++i) {
    typename G::Tangent d;
    for (int k = 0; k < G::DoF; ++k) d(k) = u(g);
    pts.push_back(pts.back() * G::exp(d));
  }
  return rigid::UniformBSpline<G, 4>(pts, 0.1, 0.0);
}

/// 1024 times spread over the spline's range (away from its ends by the difference step).
template <class G>
const std::vector<double>& times(const rigid::UniformBSpline<G, 4>& s) {
  static const std::vector<double> t = [&] {
    std::uniform_real_distribution<double> u(s.t_min() + 1e-3, s.t_max() - 1e-3);
    std::vector<double> v(rigid_bench::kBatch);
    for (double& x : v) x = u(rigid_bench::rng());
    return v;
  }();
  return t;
}

template <class G>
void register_spline(const char* name) {
  const std::string k = std::string("spline/") + name;
  add(
      k + "/rigid",
      [](benchmark::State& state) {
        static const auto s = make_spline<G>();
        const auto& ts = times(s);
        for (auto _ : state) {
          for (double t : ts) {
            auto e = s.evaluate_unchecked(t);
            benchmark::DoNotOptimize(e);
          }
        }
        state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(ts.size()));
      },
      1.5);
  add(k + "/numdiff", [](benchmark::State& state) {
    static const auto s = make_spline<G>();
    const auto& ts = times(s);
    const double h = 1e-4;  // near the optimum eps^(1/4) of the second difference
    for (auto _ : state) {
      for (double t : ts) {
        const G x0 = s.value_unchecked(t - h);
        const G x1 = s.value_unchecked(t);
        const G x2 = s.value_unchecked(t + h);
        rigid::SplineSample<G> e{x1, (x0.inverse() * x2).log() / (2 * h),
                                 ((x1.inverse() * x2).log() - (x0.inverse() * x1).log()) / (h * h)};
        benchmark::DoNotOptimize(e);
      }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(ts.size()));
  });
}

[[maybe_unused]] const bool registered = [] {
  register_spline<rigid::SO3d>("so3_cubic");
  register_spline<rigid::SE3d>("se3_cubic");
  return true;
}();

}  // namespace
