// SE3 Jacobian benchmarks. For log, exp, compose and act: the call with its
// Jacobians (`se3/KERNEL_jac/rigid`) against the same call without them (`.../nojac`), so the
// ratio nojac/rigid is the inverse of the Jacobians' cost; and the call without Jacobians
// (`se3/log_opt/rigid`, `se3/exp_opt/rigid`) against the same mathematics written without the
// OptionalJacobian parameter (`.../direct`, the same formulas written without optional
// arguments over the same detail:: kernels), which must be 1.0 within noise: the empty
// OptionalJacobian costs nothing.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <random>
#include <rigid/rigid.hpp>
#include <vector>

#include "common.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::kBatch;
using rigid_bench::make_batch;
using rigid_bench::run_map;
using rigid_bench::run_zip;

using P = rigid::SE3d;
using Xi = rigid::Vector6<double>;
using M6 = rigid::Matrix6<double>;

P random_pose(std::mt19937_64& gen) { return P::random(gen, 2.0); }

/// A twist (v, w) with v in [-1, 1]^3 and w of uniformly random direction and angle in
/// (1e-3, 3.14), as in bench_se3.cpp.
Xi random_twist(std::mt19937_64& gen) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(1e-3, 3.14);
  Eigen::Vector3d axis(n(gen), n(gen), n(gen));
  axis.normalize();
  Xi xi;
  xi << u(gen), u(gen), u(gen), angle(gen) * axis;
  return xi;
}

Eigen::Vector3d random_point(std::mt19937_64& gen) {
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  return Eigen::Vector3d(u(gen), u(gen), u(gen));
}

/// Runs body(i) for i < n every iteration (body writes its outputs into caller-owned arrays,
/// which are kept with DoNotOptimize/ClobberMemory) and records items/s.
template <class F>
void run_loop(benchmark::State& state, std::size_t n, F&& body, void* keep) {
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    benchmark::DoNotOptimize(keep);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
}

/// SE3 log without the OptionalJacobian parameter: the pre-Jacobian member, copied.
Xi direct_log(const P& x) noexcept {
  using std::abs;
  using V3 = Eigen::Vector3d;
  const double* d = x.data();
  const double qx = d[0], qy = d[1], qz = d[2], qw = d[3];
  const double n2 = qx * qx + qy * qy + qz * qz;
  const double aw = abs(qw);
  const double c = rigid::detail::unit_log_coefficient(n2, aw);
  const double k = 2.0 * rigid::detail::canonical_sign(qx, qy, qz, qw) * c;
  const V3 w(k * qx, k * qy, k * qz);
  const double cinv = rigid::detail::inverse_jacobian_coefficient_from_cot(w.squaredNorm(), c * aw);
  const V3 p(d[4], d[5], d[6]);
  const V3 wxp = w.cross(p);
  Xi xi;
  // Halves by fixed-size blocks: the comma initializer trips GCC 12's -Warray-bounds under AVX.
  xi.head<3>() = p - wxp / 2.0 + cinv * w.cross(wxp);
  xi.tail<3>() = w;
  return xi;
}

/// SE3 exp without the OptionalJacobian parameter: the pre-Jacobian static, copied, writing
/// the 7 coefficients into dst.
void direct_exp(const Xi& xi, double* dst) noexcept {
  using V3 = Eigen::Vector3d;
  const V3 v = xi.head<3>();
  const V3 w = xi.tail<3>();
  double cos_half, sinc_half, a, b;
  rigid::detail::se3_exp_coefficients(w.squaredNorm(), cos_half, sinc_half, a, b);
  const double k = sinc_half / 2.0;
  const V3 wxv = w.cross(v);
  const V3 t = v + a * wxv + b * w.cross(wxv);
  dst[0] = k * w(0);
  dst[1] = k * w(1);
  dst[2] = k * w(2);
  dst[3] = cos_half;
  dst[4] = t(0);
  dst[5] = t(1);
  dst[6] = t(2);
}

void register_all() {
  const std::string g = "se3";
  // ---- log ----
  add(
      g + "/log_jac/rigid",
      [](benchmark::State& s) {
        const auto in = make_batch(random_pose);
        std::vector<Xi> out(kBatch);
        std::vector<M6> jac(kBatch);
        run_loop(
            s, in.size(), [&](std::size_t i) { out[i] = in[i].log(jac[i]); }, jac.data());
      },
      0.5);
  add(g + "/log_jac/nojac", [](benchmark::State& s) {
    const auto in = make_batch(random_pose);
    std::vector<Xi> out(kBatch);
    run_map(s, in, out, [](const P& x) { return x.log(); });
  });
  add(
      g + "/log_opt/rigid",
      [](benchmark::State& s) {
        const auto in = make_batch(random_pose);
        std::vector<Xi> out(kBatch);
        run_map(s, in, out, [](const P& x) { return x.log(); });
      },
      0.9);
  add(g + "/log_opt/direct", [](benchmark::State& s) {
    const auto in = make_batch(random_pose);
    std::vector<Xi> out(kBatch);
    run_map(s, in, out, [](const P& x) { return direct_log(x); });
  });
  // ---- exp ----
  add(g + "/exp_jac/rigid", [](benchmark::State& s) {
    const auto in = make_batch(random_twist);
    std::vector<P> out(kBatch);
    std::vector<M6> jac(kBatch);
    run_loop(
        s, in.size(), [&](std::size_t i) { out[i] = P::exp(in[i], jac[i]); }, jac.data());
  });
  add(g + "/exp_jac/nojac", [](benchmark::State& s) {
    const auto in = make_batch(random_twist);
    std::vector<P> out(kBatch);
    run_map(s, in, out, [](const Xi& xi) { return P::exp(xi); });
  });
  add(
      g + "/exp_opt/rigid",
      [](benchmark::State& s) {
        const auto in = make_batch(random_twist);
        std::vector<P> out(kBatch);
        run_map(s, in, out, [](const Xi& xi) { return P::exp(xi); });
      },
      0.9);
  add(g + "/exp_opt/direct", [](benchmark::State& s) {
    const auto in = make_batch(random_twist);
    std::vector<P> out(kBatch);
    run_loop(
        s, in.size(), [&](std::size_t i) { direct_exp(in[i], out[i].data()); }, out.data());
  });
  // ---- compose (both Jacobians) ----
  add(g + "/compose_jac/rigid", [](benchmark::State& s) {
    const auto a = make_batch(random_pose), b = make_batch(random_pose);
    std::vector<P> out(kBatch);
    std::vector<M6> ja(kBatch), jb(kBatch);
    run_loop(
        s, a.size(), [&](std::size_t i) { out[i] = a[i].compose(b[i], ja[i], jb[i]); }, ja.data());
  });
  add(g + "/compose_jac/nojac", [](benchmark::State& s) {
    const auto a = make_batch(random_pose), b = make_batch(random_pose);
    std::vector<P> out(kBatch);
    run_zip(s, a, b, out, [](const P& x, const P& y) { return x.compose(y); });
  });
  // ---- act on a point (both Jacobians) ----
  add(g + "/act_jac/rigid", [](benchmark::State& s) {
    const auto poses = make_batch(random_pose);
    const auto points = make_batch(random_point);
    std::vector<Eigen::Vector3d> out(kBatch);
    std::vector<Eigen::Matrix<double, 3, 6>> jx(kBatch);
    std::vector<Eigen::Matrix3d> jp(kBatch);
    run_loop(
        s, poses.size(), [&](std::size_t i) { out[i] = poses[i].act(points[i], jx[i], jp[i]); },
        jx.data());
  });
  add(g + "/act_jac/nojac", [](benchmark::State& s) {
    const auto poses = make_batch(random_pose);
    const auto points = make_batch(random_point);
    std::vector<Eigen::Vector3d> out(kBatch);
    run_zip(s, poses, points, out,
            [](const P& x, const Eigen::Vector3d& p) { return Eigen::Vector3d(x.act(p)); });
  });
}

const int registered = (register_all(), 0);

}  // namespace
