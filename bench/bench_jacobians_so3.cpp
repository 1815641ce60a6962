// SO3 Jacobians: the cost of asking for a Jacobian, and proof that not asking costs
// nothing. GROUP/KERNEL/IMPL pairs (bench/report.py, ratio = baseline ns / rigid ns):
// - so3/K_jac/rigid (the call with its Jacobians) against so3/K_jac/nojac (the same call
//   without): the ratio is 1 / (relative cost of the Jacobians); target 0.625 for log (the
//   requirement "log with its Jacobian at most 1.6x the plain log"), none for the others.
// - so3/K_opt/rigid (the call without Jacobians, through the OptionalJacobian defaults)
//   against so3/K_opt/direct (the same mathematics written out without the optional
//   arguments): must be 1.0 within noise, target 0.9.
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

struct VectorWithJ {
  Eigen::Vector3d v;
  Eigen::Matrix3d j;
};
struct RotationWithJ {
  SO3d r;
  Eigen::Matrix3d j;
};
struct RotationWith2J {
  SO3d r;
  Eigen::Matrix3d j1, j2;
};
struct VectorWith2J {
  Eigen::Vector3d v;
  Eigen::Matrix3d j1, j2;
};

// The pre-Jacobian log and exp, written out (the "direct" baselines).
Eigen::Vector3d direct_log(const SO3d& r) {
  using std::abs;
  const auto& c = r.coeffs();
  const double n2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  const double k = 2.0 * rigid::detail::canonical_sign(c[0], c[1], c[2], c[3]) *
                   rigid::detail::unit_log_coefficient(n2, abs(c[3]));
  return Eigen::Vector3d(k * c[0], k * c[1], k * c[2]);
}
SO3d direct_exp(const Eigen::Vector3d& w) {
  const double h2 = (w(0) * w(0) + w(1) * w(1) + w(2) * w(2)) / 4.0;
  double cw;
  double s;
  rigid::detail::unit_exp_coefficients(h2, cw, s, w(0) / 2.0, w(1) / 2.0, w(2) / 2.0);
  const double k = s / 2.0;
  return SO3d::from_quaternion_unchecked(
      rigid::Quaterniond::from_xyzw(k * w(0), k * w(1), k * w(2), cw));
}

const bool registered = [] {
  // log
  add(
      "so3/log_jac/rigid",
      [](benchmark::State& s) {
        std::vector<VectorWithJ> out(rigid_bench::kBatch);
        run_map(s, rotations(), out, [](const SO3d& r) {
          VectorWithJ o;
          o.v = r.log(o.j);
          return o;
        });
      },
      0.625);
  add("so3/log_jac/nojac", [](benchmark::State& s) {
    std::vector<Eigen::Vector3d> out(rigid_bench::kBatch);
    run_map(s, rotations(), out, [](const SO3d& r) { return r.log(); });
  });
  add(
      "so3/log_opt/rigid",
      [](benchmark::State& s) {
        std::vector<Eigen::Vector3d> out(rigid_bench::kBatch);
        run_map(s, rotations(), out, [](const SO3d& r) { return r.log(); });
      },
      0.9);
  add("so3/log_opt/direct", [](benchmark::State& s) {
    std::vector<Eigen::Vector3d> out(rigid_bench::kBatch);
    run_map(s, rotations(), out, [](const SO3d& r) { return direct_log(r); });
  });

  // exp
  add("so3/exp_jac/rigid", [](benchmark::State& s) {
    std::vector<RotationWithJ> out(rigid_bench::kBatch);
    run_map(s, tangents(), out, [](const Eigen::Vector3d& w) {
      RotationWithJ o;
      o.r = SO3d::exp(w, o.j);
      return o;
    });
  });
  add("so3/exp_jac/nojac", [](benchmark::State& s) {
    std::vector<SO3d> out(rigid_bench::kBatch);
    run_map(s, tangents(), out, [](const Eigen::Vector3d& w) { return SO3d::exp(w); });
  });
  add(
      "so3/exp_opt/rigid",
      [](benchmark::State& s) {
        std::vector<SO3d> out(rigid_bench::kBatch);
        run_map(s, tangents(), out, [](const Eigen::Vector3d& w) { return SO3d::exp(w); });
      },
      0.9);
  add("so3/exp_opt/direct", [](benchmark::State& s) {
    std::vector<SO3d> out(rigid_bench::kBatch);
    run_map(s, tangents(), out, [](const Eigen::Vector3d& w) { return direct_exp(w); });
  });

  // compose, both Jacobians
  add("so3/compose_jac/rigid", [](benchmark::State& s) {
    std::vector<RotationWith2J> out(rigid_bench::kBatch);
    run_zip(s, rotations(), rotations2(), out, [](const SO3d& a, const SO3d& b) {
      RotationWith2J o;
      o.r = a.compose(b, o.j1, o.j2);
      return o;
    });
  });
  add("so3/compose_jac/nojac", [](benchmark::State& s) {
    std::vector<SO3d> out(rigid_bench::kBatch);
    run_zip(s, rotations(), rotations2(), out,
            [](const SO3d& a, const SO3d& b) { return a.compose(b); });
  });

  // act on a point, both Jacobians
  add("so3/act_jac/rigid", [](benchmark::State& s) {
    std::vector<VectorWith2J> out(rigid_bench::kBatch);
    run_zip(s, rotations(), points(), out, [](const SO3d& r, const Eigen::Vector3d& p) {
      VectorWith2J o;
      o.v = r.act(p, o.j1, o.j2);
      return o;
    });
  });
  add("so3/act_jac/nojac", [](benchmark::State& s) {
    std::vector<Eigen::Vector3d> out(rigid_bench::kBatch);
    run_zip(s, rotations(), points(), out,
            [](const SO3d& r, const Eigen::Vector3d& p) { return r.act(p); });
  });
  return true;
}();

}  // namespace
