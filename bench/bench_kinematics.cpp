// Kinematics kernels: one step of attitude kinematics, rigid's exact exponential (constant
// rate) and RKMK4 (time-varying rate) against a plain quaternion RK4 written with Eigen
// (qdot = 1/2 q (0, w), four stages, normalise). Each entry also reports the user counter
// `err`: the largest attitude error over the batch (rad) against a long double reference.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common.hpp"
#include "rigid/kinematics.hpp"

namespace {

using rigid::SO3d;
using rigid_bench::add;
using rigid_bench::make_batch;
using rigid_bench::run_zip;
using L = long double;

/// Step of every kernel: 100 Hz, a typical IMU-driven attitude update.
constexpr double kDt = 0.01;

const std::vector<SO3d>& attitudes() {
  static const auto v = make_batch([](auto& g) { return SO3d::random(g); });
  return v;
}
/// Body rates with components uniform in [-3, 3] rad/s (|w| up to 5.2 rad/s, |w| dt <= 0.052).
const std::vector<Eigen::Vector3d>& rates() {
  static const auto v = make_batch([](auto& g) {
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    return Eigen::Vector3d(u(g), u(g), u(g));
  });
  return v;
}
std::vector<Eigen::Quaterniond> eigen_quaternions(const std::vector<SO3d>& r) {
  std::vector<Eigen::Quaterniond> q;
  for (const auto& x : r) q.push_back(x.quaternion().to_eigen());
  return q;
}

/// The baseline: classical RK4 on qdot = 1/2 q (0, w(t)) with Eigen's quaternions, then
/// normalised (RK4 leaves the unit sphere by O(dt^5) per step).
template <class W>
Eigen::Quaterniond eigen_rk4_step(const Eigen::Quaterniond& q, W&& w, double t, double dt) {
  auto f = [](const Eigen::Quaterniond& x, const Eigen::Vector3d& wv) {
    const Eigen::Quaterniond p = x * Eigen::Quaterniond(0.0, wv.x(), wv.y(), wv.z());
    return Eigen::Vector4d(0.5 * p.coeffs());
  };
  const Eigen::Vector4d k1 = f(q, w(t));
  const Eigen::Vector4d k2 = f(Eigen::Quaterniond(q.coeffs() + 0.5 * dt * k1), w(t + 0.5 * dt));
  const Eigen::Vector4d k3 = f(Eigen::Quaterniond(q.coeffs() + 0.5 * dt * k2), w(t + 0.5 * dt));
  const Eigen::Vector4d k4 = f(Eigen::Quaterniond(q.coeffs() + dt * k3), w(t + dt));
  Eigen::Quaterniond out(q.coeffs() + (dt / 6.0) * (k1 + 2.0 * (k2 + k3) + k4));
  out.normalize();
  return out;
}

/// Angle (rad) between a double-precision attitude and a long double reference.
L angle_to(const Eigen::Quaterniond& q, const rigid::SO3<L>& ref) {
  const auto r = rigid::SO3<L>::from_quaternion(
      rigid::Quaternion<L>::from_wxyz(L(q.w()), L(q.x()), L(q.y()), L(q.z())));
  return rigid::distance(r, ref);
}

/// Largest error over the batch of the constant-rate step, against q exp(w dt) in long double.
double constant_rate_error(const std::vector<Eigen::Quaterniond>& out) {
  L worst = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto ref = attitudes()[i].cast<L>() *
                     rigid::SO3<L>::exp(rigid::Vector3<L>(rates()[i].cast<L>() * L(kDt)));
    worst = std::max(worst, angle_to(out[i], ref));
  }
  return double(worst);
}

/// A coning motion per batch entry (half-angle a in [0.1, 1] rad, cone rate W in [1, 2 pi]
/// rad/s, start time t0 in [0, 1] s): q(t) = (cos a/2, sin a/2 cos Wt, sin a/2 sin Wt, 0),
/// w_b(t) = (-W sin a sin Wt, W sin a cos Wt, -W (1 - cos a)).
struct Cone {
  double a, big_w, t0;
  template <class T>
  rigid::Vector3<T> w_b(T t) const {
    using std::cos;
    using std::sin;
    const T aa = T(a), ww = T(big_w);
    return rigid::Vector3<T>(-ww * sin(aa) * sin(ww * t), ww * sin(aa) * cos(ww * t),
                             -ww * (1 - cos(aa)));
  }
  template <class T>
  rigid::Quaternion<T> q(T t) const {
    using std::cos;
    using std::sin;
    const T aa = T(a), ww = T(big_w);
    return rigid::Quaternion<T>::from_wxyz(cos(aa / 2), sin(aa / 2) * cos(ww * t),
                                           sin(aa / 2) * sin(ww * t), T(0));
  }
};
const std::vector<Cone>& cones() {
  static const auto v = make_batch([](auto& g) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return Cone{0.1 + 0.9 * u(g), 1.0 + (2 * rigid::pi<double>() - 1.0) * u(g), u(g)};
  });
  return v;
}
const std::vector<SO3d>& cone_starts() {
  static const auto v = [] {
    std::vector<SO3d> s;
    for (const Cone& c : cones()) s.push_back(SO3d::from_quaternion(c.q(c.t0)));
    return s;
  }();
  return v;
}
double coning_error(const std::vector<Eigen::Quaterniond>& out) {
  L worst = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Cone& c = cones()[i];
    const auto ref = rigid::SO3<L>::from_quaternion(c.q(L(c.t0) + L(kDt)));
    worst = std::max(worst, angle_to(out[i], ref));
  }
  return double(worst);
}

const bool registered = [] {
  // Constant rate over the step: the exact exponential R exp(w dt) (one sin/cos pair, one
  // product with its norm correction) against four RK4 stages and a normalisation.
  add("kinematics/attitude_step/rigid", [](benchmark::State& s) {
    std::vector<SO3d> out(rigid_bench::kBatch);
    run_zip(s, attitudes(), rates(), out, [](const SO3d& r, const Eigen::Vector3d& w) {
      return rigid::integrate_body_rate(r, w, kDt);
    });
    std::vector<Eigen::Quaterniond> q;
    for (const auto& r : out) q.push_back(r.quaternion().to_eigen());
    s.counters["err"] = constant_rate_error(q);
  });
  add("kinematics/attitude_step/eigen_rk4", [](benchmark::State& s) {
    const auto in = eigen_quaternions(attitudes());
    std::vector<Eigen::Quaterniond> out(rigid_bench::kBatch);
    run_zip(s, in, rates(), out, [](const Eigen::Quaterniond& q, const Eigen::Vector3d& w) {
      return eigen_rk4_step(
          q, [&w](double) { return w; }, 0.0, kDt);
    });
    s.counters["err"] = constant_rate_error(out);
  });

  // Time-varying rate (coning): rigid's RKMK4 (four rate evaluations, one exponential, on
  // SO3 at every stage) against the same Eigen RK4 evaluating w(t) at its stages.
  add("kinematics/coning_step/rigid", [](benchmark::State& s) {
    std::vector<SO3d> out(rigid_bench::kBatch);
    run_zip(s, cone_starts(), cones(), out, [](const SO3d& r, const Cone& c) {
      return rigid::rkmk4_step_body(
          r, [&c](double t) { return c.w_b(t); }, c.t0, kDt);
    });
    std::vector<Eigen::Quaterniond> q;
    for (const auto& r : out) q.push_back(r.quaternion().to_eigen());
    s.counters["err"] = coning_error(q);
  });
  add("kinematics/coning_step/eigen_rk4", [](benchmark::State& s) {
    const auto in = eigen_quaternions(cone_starts());
    std::vector<Eigen::Quaterniond> out(rigid_bench::kBatch);
    run_zip(s, in, cones(), out, [](const Eigen::Quaterniond& q, const Cone& c) {
      return eigen_rk4_step(
          q, [&c](double t) { return c.w_b(t); }, c.t0, kDt);
    });
    s.counters["err"] = coning_error(out);
  });
  return true;
}();

}  // namespace
