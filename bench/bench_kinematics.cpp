// Kinematics kernels: one step of attitude kinematics, rigid's exact exponential (constant
// rate) and RKMK4 (time-varying rate) against a plain quaternion RK4 written with Eigen
// (qdot = 1/2 q (0, w), four stages, normalise), in double (`kinematics/...`) and float
// (`kinematicsf/...`). Each entry also reports the user counter `err`: the largest attitude
// error over the batch (rad) against a long double reference of the same step from the same
// (rounded) inputs.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "common.hpp"
#include "rigid/kinematics.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::convert;
using rigid_bench::group;
using rigid_bench::make_batch;
using rigid_bench::run_zip;
using L = long double;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using EQ = Eigen::Quaternion<T>;

/// Step of every kernel: 100 Hz, a typical IMU-driven attitude update.
template <class T>
constexpr T kDt = T(0.01);

template <class T>
const std::vector<rigid::SO3<T>>& attitudes() {
  static const auto v = convert(make_batch([](auto& g) { return rigid::SO3d::random(g); }),
                                [](const rigid::SO3d& r) { return r.cast<T>(); });
  return v;
}
/// Body rates with components uniform in [-3, 3] rad/s (|w| up to 5.2 rad/s, |w| dt <= 0.052).
template <class T>
const std::vector<V3<T>>& rates() {
  static const auto v = make_batch([](auto& g) {
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    return V3<T>(static_cast<T>(u(g)), static_cast<T>(u(g)), static_cast<T>(u(g)));
  });
  return v;
}
template <class T>
std::vector<EQ<T>> eigen_quaternions(const std::vector<rigid::SO3<T>>& r) {
  return convert(r, [](const rigid::SO3<T>& x) { return x.quaternion().to_eigen(); });
}
/// The baseline: classical RK4 on qdot = 1/2 q (0, w(t)) with Eigen's quaternions, then
/// normalised (RK4 leaves the unit sphere by O(dt^5) per step).
template <class T, class W>
EQ<T> eigen_rk4_step(const EQ<T>& q, W&& w, T t, T dt) {
  using V4 = Eigen::Matrix<T, 4, 1>;
  auto f = [](const EQ<T>& x, const V3<T>& wv) {
    const EQ<T> p = x * EQ<T>(T(0), wv.x(), wv.y(), wv.z());
    return V4(T(0.5) * p.coeffs());
  };
  const T h = T(0.5) * dt;
  const V4 k1 = f(q, w(t));
  const V4 k2 = f(EQ<T>(V4(q.coeffs() + h * k1)), w(t + h));
  const V4 k3 = f(EQ<T>(V4(q.coeffs() + h * k2)), w(t + h));
  const V4 k4 = f(EQ<T>(V4(q.coeffs() + dt * k3)), w(t + dt));
  EQ<T> out(V4(q.coeffs() + (dt / T(6)) * (k1 + T(2) * (k2 + k3) + k4)));
  out.normalize();
  return out;
}

/// Angle (rad) between an attitude and a long double reference.
template <class T>
L angle_to(const EQ<T>& q, const rigid::SO3<L>& ref) {
  const auto r = rigid::SO3<L>::from_quaternion(
      rigid::Quaternion<L>::from_wxyz(L(q.w()), L(q.x()), L(q.y()), L(q.z())));
  return rigid::distance(r, ref);
}

/// Largest error over the batch of the constant-rate step, against q exp(w dt) in long double.
template <class T>
double constant_rate_error(const std::vector<EQ<T>>& out) {
  L worst = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto ref =
        attitudes<T>()[i].template cast<L>() *
        rigid::SO3<L>::exp(rigid::Vector3<L>(rates<T>()[i].template cast<L>() * L(kDt<T>)));
    worst = std::max(worst, angle_to(out[i], ref));
  }
  return static_cast<double>(worst);
}

/// A coning motion per batch entry (half-angle a in [0.1, 1] rad, cone rate W in [1, 2 pi]
/// rad/s, start time t0 in [0, 1] s): q(t) = (cos a/2, sin a/2 cos Wt, sin a/2 sin Wt, 0),
/// w_b(t) = (-W sin a sin Wt, W sin a cos Wt, -W (1 - cos a)). The float kernels integrate
/// the cone with its parameters rounded to float; their error includes that rounding.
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
template <class T>
const std::vector<rigid::SO3<T>>& cone_starts() {
  static const auto v = convert(cones(), [](const Cone& c) {
    return rigid::SO3<T>::from_quaternion(c.q(static_cast<T>(c.t0)));
  });
  return v;
}
template <class T>
double coning_error(const std::vector<EQ<T>>& out) {
  L worst = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Cone& c = cones()[i];
    const auto ref = rigid::SO3<L>::from_quaternion(c.q(L(static_cast<T>(c.t0)) + L(kDt<T>)));
    worst = std::max(worst, angle_to(out[i], ref));
  }
  return static_cast<double>(worst);
}

template <class T>
void register_kinematics() {
  using R = rigid::SO3<T>;
  const std::string g = group<T>("kinematics");
  // Constant rate over the step: the exact exponential R exp(w dt) (one sin/cos pair, one
  // product with its norm correction) against four RK4 stages and a normalisation.
  add(g + "/attitude_step/rigid", [](benchmark::State& s) {
    std::vector<R> out(rigid_bench::kBatch);
    run_zip(s, attitudes<T>(), rates<T>(), out,
            [](const R& r, const V3<T>& w) { return rigid::integrate_body_rate(r, w, kDt<T>); });
    s.counters["err"] = constant_rate_error<T>(eigen_quaternions<T>(out));
  });
  add(g + "/attitude_step/eigen_rk4", [](benchmark::State& s) {
    const auto in = eigen_quaternions<T>(attitudes<T>());
    std::vector<EQ<T>> out(rigid_bench::kBatch);
    run_zip(s, in, rates<T>(), out, [](const EQ<T>& q, const V3<T>& w) {
      return eigen_rk4_step<T>(
          q, [&w](T) { return w; }, T(0), kDt<T>);
    });
    s.counters["err"] = constant_rate_error<T>(out);
  });

  // Time-varying rate (coning): rigid's RKMK4 (four rate evaluations, one exponential, on
  // SO3 at every stage) against the same Eigen RK4 evaluating w(t) at its stages.
  add(g + "/coning_step/rigid", [](benchmark::State& s) {
    std::vector<R> out(rigid_bench::kBatch);
    run_zip(s, cone_starts<T>(), cones(), out, [](const R& r, const Cone& c) {
      return rigid::rkmk4_step_body(
          r, [&c](T t) { return c.w_b(t); }, static_cast<T>(c.t0), kDt<T>);
    });
    s.counters["err"] = coning_error<T>(eigen_quaternions<T>(out));
  });
  add(g + "/coning_step/eigen_rk4", [](benchmark::State& s) {
    const auto in = eigen_quaternions<T>(cone_starts<T>());
    std::vector<EQ<T>> out(rigid_bench::kBatch);
    run_zip(s, in, cones(), out, [](const EQ<T>& q, const Cone& c) {
      return eigen_rk4_step<T>(
          q, [&c](T t) { return c.w_b(t); }, static_cast<T>(c.t0), kDt<T>);
    });
    s.counters["err"] = coning_error<T>(out);
  });
}

[[maybe_unused]] const bool registered = [] {
  rigid_bench::for_float_and_double(
      [](auto tag) { register_kinematics<typename decltype(tag)::type>(); });
  return true;
}();

}  // namespace
