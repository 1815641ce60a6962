// Tests of rigid/kinematics.hpp (angular velocity, quaternion kinematics, integration, twists,
// point kinematics).
//
// Expected values come from mathematics: the lecture notes' closed forms (the composite
// rotation Rz(theta) Rx(phi), the Euler-parameter equations, the coning motion, Euler's
// equations in components, the linearised intermediate-axis instability), conservation laws,
// and derivatives of trajectories built from the group's exp, taken in long double by
// eighth-order central differences (error below 1e-16 for the steps used here: see d1, d2).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rigid/kinematics.hpp"
#include "test_util.hpp"

namespace {

using rigid_test::eps;
using rigid_test::max_abs_diff;
using L = rigid_test::Ref;

template <class T>
using V3 = rigid::Vector3<T>;
template <class T>
using V6 = rigid::Vector6<T>;
template <class T>
using M3 = rigid::Matrix3<T>;
template <class T>
using M4 = rigid::Matrix4<T>;
template <class T>
using SO3 = rigid::SO3<T>;
template <class T>
using SE3 = rigid::SE3<T>;
template <class T>
using Quat = rigid::Quaternion<T>;

template <class T>
class KinematicsTest : public ::testing::Test {};
TYPED_TEST_SUITE(KinematicsTest, rigid_test::Scalars);

// ---------------------------------------------------------------------------------------------
// Reference derivatives
// ---------------------------------------------------------------------------------------------

/// f'(t) by the eighth-order central difference sum_k c_k (f(t + k h) - f(t - k h))/h,
/// c = (4/5, -1/5, 4/105, -1/280), in long double. Truncation ~ h^8 |f^(9)|/630, rounding
/// ~ 2 eps_L |f|/h: for h = 1/256 and the trajectories below (|f^(n)| <~ 3.5^n |f|, or
/// (2 pi)^n with h = 1/512), both are under 1e-16 |f|, a fraction of double's epsilon.
template <class F>
auto d1(F&& f, L t, L h) {
  const L c[4] = {L(4) / 5, L(-1) / 5, L(4) / 105, L(-1) / 280};
  auto acc = (c[0] * (f(t + h) - f(t - h))).eval();
  for (int k = 2; k <= 4; ++k) acc += c[k - 1] * (f(t + k * h) - f(t - k * h));
  return decltype(acc)(acc / h);
}

/// f''(t) by the eighth-order central difference (-205/72 f(t) + sum_k c_k (f(t + k h) +
/// f(t - k h)))/h^2, c = (8/5, -1/5, 8/315, -1/560). Truncation ~ (h w)^8 |f''|/3150 for a
/// trajectory of angular rate w, rounding ~ 6.5 eps_L |f|/h^2: for h = 1/32 and rates under
/// 1 rad/s both are under 1e-15 |f|, below the 16 eps of double the tests allow.
template <class F>
auto d2(F&& f, L t, L h) {
  const L c[4] = {L(8) / 5, L(-1) / 5, L(8) / 315, L(-1) / 560};
  auto acc = (L(-205) / 72 * f(t)).eval();
  for (int k = 1; k <= 4; ++k) acc += c[k - 1] * (f(t + k * h) + f(t - k * h));
  return decltype(acc)(acc / (h * h));
}

/// The notes' elementary rotations, written out (independent of rigid::SO3).
template <class T>
M3<T> rot_x(T t) {
  M3<T> r;
  r << 1, 0, 0, 0, std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t);
  return r;
}
template <class T>
M3<T> rot_z(T t) {
  M3<T> r;
  r << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
  return r;
}

/// The composite rotation R(t) = Rz(theta(t)) Rx(phi(t)) of the notes, with non-uniform
/// angles (rates up to ~2.1 rad/s on the times used).
L theta_of(L t) { return L(0.4) + L(0.9) * t + L(0.3) * t * t; }
L theta_dot_of(L t) { return L(0.9) + L(0.6) * t; }
L phi_of(L t) { return L(-0.3) + L(0.6) * t - L(0.4) * t * t; }
L phi_dot_of(L t) { return L(0.6) - L(0.8) * t; }

/// The composite trajectory built from the group: exp(theta e_z) exp(phi e_x).
SO3<L> composite(L t) { return SO3<L>::rot_z(theta_of(t)) * SO3<L>::rot_x(phi_of(t)); }

/// The notes' results: w_b = Rx(phi)^T (0, 0, thetadot) + (phidot, 0, 0),
/// w_s = (0, 0, thetadot) + Rz(theta) (phidot, 0, 0).
V3<L> composite_w_b(L t) {
  return rot_x(phi_of(t)).transpose() * V3<L>(0, 0, theta_dot_of(t)) + V3<L>(phi_dot_of(t), 0, 0);
}
V3<L> composite_w_s(L t) {
  return V3<L>(0, 0, theta_dot_of(t)) + rot_z(theta_of(t)) * V3<L>(phi_dot_of(t), 0, 0);
}

constexpr L kTimes[] = {L(-0.7), L(0.35), L(1.2), L(2.0)};
constexpr L kStep1 = L(1) / 256;  // d1 step
constexpr L kStep2 = L(1) / 32;   // d2 step

/// Rotation angle between two rotations, in long double.
template <class A, class B>
L angle_between(const rigid::SO3Base<A>& a, const rigid::SO3Base<B>& b) {
  return rigid::distance(a.template cast<L>(), b.template cast<L>());
}

// ---------------------------------------------------------------------------------------------
// 1. Angular velocity of a rotating frame
// ---------------------------------------------------------------------------------------------

TYPED_TEST(KinematicsTest, CompositeRotationRatesOfTheNotes) {
  using T = TypeParam;
  for (const L t : kTimes) {
    const M3<L> r_dot = d1([](L s) { return M3<L>(composite(s).matrix()); }, t, kStep1);
    const V3<L> wb = composite_w_b(t), ws = composite_w_s(t);
    const SO3<T> r = composite(t).template cast<T>();
    const M3<T> rm = r.matrix();
    const M3<T> rd = r_dot.template cast<T>();
    // Each result is a few roundings of entries of size |w| (R is unit): 16 eps |w| bounds it.
    const T tol = 16 * eps<T>() * T(std::max(L(1), wb.norm()));

    EXPECT_LE(max_abs_diff(rigid::body_angular_velocity(rm, rd), wb), tol) << "t = " << t;
    EXPECT_LE(max_abs_diff(rigid::body_angular_velocity(r, rd), wb), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_angular_velocity(rm, rd), ws), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_angular_velocity(r, rd), ws), tol);
    EXPECT_LE(max_abs_diff(rigid::body_angular_velocity_checked(rm, rd), wb), tol);
    EXPECT_LE(max_abs_diff(rigid::body_angular_velocity_checked(r, rd), wb), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_angular_velocity_checked(rm, rd), ws), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_angular_velocity_checked(r, rd), ws), tol);

    // The derivative of R from either rate, and the change of axes between them.
    const V3<T> wbt = wb.template cast<T>(), wst = ws.template cast<T>();
    EXPECT_LE(max_abs_diff(rigid::rotation_derivative_body(rm, wbt), r_dot), tol);
    EXPECT_LE(max_abs_diff(rigid::rotation_derivative_body(r, wbt), r_dot), tol);
    EXPECT_LE(max_abs_diff(rigid::rotation_derivative_spatial(rm, wst), r_dot), tol);
    EXPECT_LE(max_abs_diff(rigid::rotation_derivative_spatial(r, wst), r_dot), tol);
    EXPECT_LE(max_abs_diff(rigid::to_spatial(rm, wbt), ws), tol);
    EXPECT_LE(max_abs_diff(rigid::to_spatial(r, wbt), ws), tol);
    EXPECT_LE(max_abs_diff(rigid::to_body(rm, wst), wb), tol);
    EXPECT_LE(max_abs_diff(rigid::to_body(r, wst), wb), tol);
  }
}

TYPED_TEST(KinematicsTest, CheckedAngularVelocityRejectsNonTangentDerivatives) {
  using T = TypeParam;
  auto g = rigid_test::make_rng(3);
  const SO3<T> r = SO3<T>::random(g);
  const M3<T> rm = r.matrix();
  const V3<T> w = rigid_test::random_vec<T, 3>(g, 2.0);
  const M3<T> rd = rigid::rotation_derivative_body(r, w);
  // A symmetric error of relative size 1e-2 (far above sqrt(eps)) is not tangent.
  M3<T> sym;
  sym << 1, 2, 0, 2, -1, 3, 0, 3, 2;
  const M3<T> bad_b = rd + T(1e-2) * w.norm() * rm * sym;
  const M3<T> bad_s = rd + T(1e-2) * w.norm() * sym * rm;
  using E = std::invalid_argument;
  rigid_test::expect_throws_with<E>([&] { rigid::body_angular_velocity_checked(rm, bad_b); },
                                    "not tangent to SO3");
  rigid_test::expect_throws_with<E>([&] { rigid::body_angular_velocity_checked(r, bad_b); },
                                    "R^T R_dot");
  rigid_test::expect_throws_with<E>([&] { rigid::spatial_angular_velocity_checked(rm, bad_s); },
                                    "not tangent to SO3");
  rigid_test::expect_throws_with<E>([&] { rigid::spatial_angular_velocity_checked(r, bad_s); },
                                    "R_dot R^T");
  // The unchecked versions project onto the skew part: the symmetric error is ignored.
  EXPECT_LE(max_abs_diff(rigid::body_angular_velocity(rm, bad_b), w), 16 * eps<T>() * w.norm());
  // R must be a rotation (a scaled R and a reflection are not), and entries finite.
  rigid_test::expect_throws_with<E>(
      [&] { rigid::body_angular_velocity_checked(M3<T>(T(1.01) * rm), rd); }, "not orthonormal");
  rigid_test::expect_throws_with<E>(
      [&] { rigid::spatial_angular_velocity_checked(M3<T>(-rm), rd); }, "det R");
  M3<T> nan_rd = rd;
  nan_rd(1, 2) = std::numeric_limits<T>::quiet_NaN();
  rigid_test::expect_throws_with<E>([&] { rigid::body_angular_velocity_checked(r, nan_rd); },
                                    "non-finite");
  M3<T> nan_r = rm;
  nan_r(0, 0) = std::numeric_limits<T>::infinity();
  rigid_test::expect_throws_with<E>([&] { rigid::spatial_angular_velocity_checked(nan_r, rd); },
                                    "non-finite");
  // A tangent R_dot passes, and so does R_dot = 0 (a frame at rest).
  EXPECT_NO_THROW(
      rigid::spatial_angular_velocity_checked(r, rigid::rotation_derivative_body(r, w)));
  EXPECT_EQ(rigid::body_angular_velocity_checked(r, M3<T>::Zero()), V3<T>::Zero());
}

// ---------------------------------------------------------------------------------------------
// 2. Quaternion kinematics
// ---------------------------------------------------------------------------------------------

/// The composite attitude as a quaternion, from the axis-angle definition (cos(t/2), sin(t/2) u)
/// and the Hamilton product: q_z(theta) q_x(phi).
Quat<L> composite_q(L t) {
  const L th = theta_of(t), ph = phi_of(t);
  return Quat<L>::from_wxyz(std::cos(th / 2), 0, 0, std::sin(th / 2)) *
         Quat<L>::from_wxyz(std::cos(ph / 2), std::sin(ph / 2), 0, 0);
}

TYPED_TEST(KinematicsTest, QuaternionKinematicsAndEulerParameters) {
  using T = TypeParam;
  for (const L t : kTimes) {
    const rigid::Vector4<L> qd = d1([](L s) { return composite_q(s).wxyz(); }, t, kStep1);
    const Quat<T> q = composite_q(t).template cast<T>();
    const Quat<T> q_dot = Quat<T>::from_wxyz(T(qd(0)), T(qd(1)), T(qd(2)), T(qd(3)));
    const V3<T> wb = composite_w_b(t).template cast<T>();
    const V3<T> ws = composite_w_s(t).template cast<T>();
    const T tol = 16 * eps<T>() * std::max(T(1), wb.norm());

    EXPECT_LE(max_abs_diff(rigid::quaternion_derivative_body(q, wb).wxyz(), qd), tol);
    EXPECT_LE(max_abs_diff(rigid::quaternion_derivative_spatial(q, ws).wxyz(), qd), tol);
    EXPECT_LE(max_abs_diff(rigid::body_angular_velocity(q, q_dot), composite_w_b(t)), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_angular_velocity(q, q_dot), composite_w_s(t)), tol);
    EXPECT_LE(max_abs_diff(rigid::quaternion_rate_matrix_body_wxyz(q) * wb, qd), tol);
    EXPECT_LE(max_abs_diff(rigid::quaternion_rate_matrix_spatial_wxyz(q) * ws, qd), tol);

    // The notes' Euler-parameter form, q = (eta, eps), written out.
    const T eta = q.w();
    const V3<T> e = q.vec();
    const M3<T> id = M3<T>::Identity();
    EXPECT_LE(std::abs(L(-e.dot(wb) / 2) - L(qd(0))), tol);
    EXPECT_LE(max_abs_diff(V3<T>((eta * id + rigid::hat(e)) * wb / 2), qd.template tail<3>()), tol);
    EXPECT_LE(std::abs(L(-e.dot(ws) / 2) - L(qd(0))), tol);
    EXPECT_LE(max_abs_diff(V3<T>((eta * id - rigid::hat(e)) * ws / 2), qd.template tail<3>()), tol);

    // Passivity: V = 2 (1 - eta) has V_dot = eps^T w (for w_b and w_s alike, as R eps = eps).
    const L v_dot =
        d1([](L s) { return Eigen::Matrix<L, 1, 1>(2 * (1 - composite_q(s).w())); }, t, kStep1)(0);
    EXPECT_LE(std::abs(L(e.dot(wb)) - v_dot), tol);
    EXPECT_LE(std::abs(L(e.dot(ws)) - v_dot), tol);
  }
}

TYPED_TEST(KinematicsTest, AngularVelocityFromAQuaternionIgnoresItsNorm) {
  using T = TypeParam;
  auto g = rigid_test::make_rng(5);
  for (int n = 0; n < 50; ++n) {
    const Quat<T> q = SO3<T>::random(g).quaternion();
    const V3<T> w = rigid_test::random_vec<T, 3>(g, 3.0);
    const T tol = 16 * eps<T>() * std::max(T(1), w.norm());
    const Quat<T> qd_b = rigid::quaternion_derivative_body(q, w);
    const Quat<T> qd_s = rigid::quaternion_derivative_spatial(q, w);
    // A radial part c q in q_dot changes |q|, not the rotation: it is discarded.
    const T c = T(0.7);
    EXPECT_LE(max_abs_diff(rigid::body_angular_velocity(q, Quat<T>(qd_b + c * q)), w), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_angular_velocity(q, Quat<T>(qd_s - c * q)), w), tol);
    // q(t) scaled by 2 (q_dot too) is the same rotation with the same angular velocity.
    EXPECT_LE(max_abs_diff(rigid::body_angular_velocity(T(2) * q, T(2) * qd_b), w), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_angular_velocity(T(2) * q, T(2) * qd_s), w), tol);
    // q_dot is tangent to the unit sphere (q . q_dot = 0) and G^T G = I/4.
    EXPECT_NEAR(q.dot(qd_b), T(0), tol);
    const Eigen::Matrix<T, 4, 3> gb = rigid::quaternion_rate_matrix_body_wxyz(q);
    const Eigen::Matrix<T, 4, 3> gs = rigid::quaternion_rate_matrix_spatial_wxyz(q);
    EXPECT_LE(max_abs_diff(gb.transpose() * gb, M3<T>(M3<T>::Identity() / 4)), 8 * eps<T>());
    EXPECT_LE(max_abs_diff(gs.transpose() * gs, M3<T>(M3<T>::Identity() / 4)), 8 * eps<T>());
  }
}

// ---------------------------------------------------------------------------------------------
// 3. Integration
// ---------------------------------------------------------------------------------------------

TYPED_TEST(KinematicsTest, ConstantRateStepIsExactToRounding) {
  using T = TypeParam;
  auto g = rigid_test::make_rng(7);
  std::uniform_real_distribution<double> u(0.0, 0.2);
  L worst = 0;
  for (int n = 0; n < 200; ++n) {
    const SO3<T> r = SO3<T>::random(g);
    const V3<T> w = rigid_test::random_vec<T, 3>(g, 4.0);
    const T dt = T(u(g));
    const SO3<L> rl = r.template cast<L>();
    const V3<L> wl = w.template cast<L>() * L(dt);
    const SO3<L> body = rl * SO3<L>::exp(wl), spatial = SO3<L>::exp(wl) * rl;
    // Rounding of w dt, of exp and of one product: a few eps of angle, with no truncation.
    const L tol = 6 * eps<T>();
    const L e1 = angle_between(rigid::integrate_body_rate(r, w, dt), body);
    const L e2 = angle_between(rigid::integrate_spatial_rate(r, w, dt), spatial);
    const L e3 = angle_between(
        SO3<T>::from_quaternion(rigid::integrate_body_rate(r.quaternion(), w, dt)), body);
    const L e4 = angle_between(
        SO3<T>::from_quaternion(rigid::integrate_spatial_rate(r.quaternion(), w, dt)), spatial);
    EXPECT_LE(e1, tol);
    EXPECT_LE(e2, tol);
    EXPECT_LE(e3, tol);
    EXPECT_LE(e4, tol);
    worst = std::max({worst, e1, e2, e3, e4});

    // SE3 with a constant twist: T exp(xi dt) and exp(xi dt) T.
    const SE3<T> x = SE3<T>::random(g, T(2));
    const V6<T> xi = rigid_test::random_vec<T, 6>(g, 3.0);
    const SE3<L> xl = x.template cast<L>();
    const V6<L> xil = xi.template cast<L>() * L(dt);
    const SE3<L> xb = xl * SE3<L>::exp(xil), xs = SE3<L>::exp(xil) * xl;
    const SE3<T> yb = rigid::integrate_body_twist(x, xi, dt);
    const SE3<T> ys = rigid::integrate_spatial_twist(x, xi, dt);
    EXPECT_LE(angle_between(yb.rotation(), xb.rotation()), tol);
    EXPECT_LE(angle_between(ys.rotation(), xs.rotation()), tol);
    // Translations of size <= ~4: rounding relative to the largest of |t|, |v dt|.
    EXPECT_LE(max_abs_diff(yb.translation(), xb.translation()), 16 * eps<T>() * T(4));
    EXPECT_LE(max_abs_diff(ys.translation(), xs.translation()), 16 * eps<T>() * T(4));
  }
  this->RecordProperty("worst_step_error_in_eps", std::to_string(double(worst / eps<T>())));
}

TYPED_TEST(KinematicsTest, ConstantRatesOverManyStepsDoNotDrift) {
  using T = TypeParam;
#if defined(NDEBUG)
  const int n = 1000000;
#else
  // Unoptimised builds (the sanitizer workflow) take a tenth of the steps: a million cost a
  // minute per type there. The optimised workflows run the million; the bounds scale with n.
  const int n = 100000;
#endif
  const T dt = T(1e-3);
  const V3<T> w(T(0.3), T(-1.1), T(0.7));
  V6<T> xi;
  xi << T(0.5), T(-0.2), T(0.1), w;
  const SO3<T> r0 = SO3<T>::rot_x(T(0.4));
  const SE3<T> x0(r0, V3<T>(1, 2, 3));
  SO3<T> rb = r0, rs = r0;
  Quat<T> qb = r0.quaternion(), qs = r0.quaternion();
  SE3<T> xb = x0, xs = x0;
  T drift = 0, t_max = 0;
  for (int i = 0; i < n; ++i) {
    rb = rigid::integrate_body_rate(rb, w, dt);
    rs = rigid::integrate_spatial_rate(rs, w, dt);
    qb = rigid::integrate_body_rate(qb, w, dt);
    qs = rigid::integrate_spatial_rate(qs, w, dt);
    xb = rigid::integrate_body_twist(xb, xi, dt);
    xs = rigid::integrate_spatial_twist(xs, xi, dt);
    drift = std::max({drift, std::abs(rb.coeffs().norm() - T(1)),
                      std::abs(rs.coeffs().norm() - T(1)), std::abs(qb.norm() - T(1)),
                      std::abs(qs.norm() - T(1)), std::abs(xb.quaternion().norm() - T(1)),
                      std::abs(xs.quaternion().norm() - T(1))});
    t_max = std::max({t_max, xb.translation().norm(), xs.translation().norm()});
  }
  // The unit norm: each product's Newton step maps |q| = 1 + d to 1 + O(d^2), so the norm
  // error stays at the level of one rounding whatever n (a plain product drifts linearly).
  EXPECT_LE(drift, 4 * eps<T>());
  // The attitude: no truncation, so the error is the sum of n roundings of one step, each under
  // eps of angle (rotations do not amplify earlier errors): bounded by n eps (measured ~0.07 n
  // eps in float, ~0.006 n eps in double, where the roundings partly cancel).
  const L total = L(n) * L(dt);
  const SO3<L> r0l = r0.template cast<L>();
  const V3<L> wl = w.template cast<L>() * total;
  const SO3<L> rb_exact = r0l * SO3<L>::exp(wl), rs_exact = SO3<L>::exp(wl) * r0l;
  const L bound = L(n) * eps<T>();
  const L eb = angle_between(rb, rb_exact), es = angle_between(rs, rs_exact);
  EXPECT_LE(eb, bound);
  EXPECT_LE(es, bound);
  EXPECT_LE(angle_between(SO3<T>::from_quaternion(qb), rb_exact), bound);
  EXPECT_LE(angle_between(SO3<T>::from_quaternion(qs), rs_exact), bound);
  const V6<L> xil = xi.template cast<L>() * total;
  const SE3<L> x0l = x0.template cast<L>();
  const SE3<L> xb_exact = x0l * SE3<L>::exp(xil), xs_exact = SE3<L>::exp(xil) * x0l;
  EXPECT_LE(angle_between(xb.rotation(), xb_exact.rotation()), bound);
  EXPECT_LE(angle_between(xs.rotation(), xs_exact.rotation()), bound);
  // Each translation step rounds t + (small) at the scale of |t|, and the attitude error turns
  // the remaining path: n eps (1 + max |t|) bounds both.
  const L tb = L(n) * eps<T>() * (1 + L(t_max));
  EXPECT_LE(max_abs_diff(xb.translation(), xb_exact.translation()), tb);
  EXPECT_LE(max_abs_diff(xs.translation(), xs_exact.translation()), tb);
  this->RecordProperty("norm_drift_in_eps", std::to_string(double(drift / eps<T>())));
  this->RecordProperty("attitude_error_in_n_eps", std::to_string(double(eb / bound)));
}

TYPED_TEST(KinematicsTest, Rkmk4IsExactForAConstantRate) {
  using T = TypeParam;
  auto g = rigid_test::make_rng(9);
  for (int n = 0; n < 50; ++n) {
    const SO3<T> r = SO3<T>::random(g);
    const V3<T> w = rigid_test::random_vec<T, 3>(g, 4.0);
    const T dt = T(0.1);
    const SO3<L> rl = r.template cast<L>();
    const V3<L> wl = w.template cast<L>() * L(dt);
    const SO3<L> body = rl * SO3<L>::exp(wl), spatial = SO3<L>::exp(wl) * rl;
    auto time_only = [&](T) { return w; };
    auto with_state = [&](T, const SO3<T>&) { return w; };
    auto with_q = [&](T, const Quat<T>&) { return w; };
    // All four stages see the same rate; the dexp^-1 corrections are cross products of
    // parallel vectors (zero to rounding), so the step is R exp(w dt) up to a few roundings.
    const L tol = 8 * eps<T>();
    EXPECT_LE(angle_between(rigid::rkmk4_step_body(r, time_only, T(0), dt), body), tol);
    EXPECT_LE(angle_between(rigid::rkmk4_step_body(r, with_state, T(0), dt), body), tol);
    EXPECT_LE(angle_between(rigid::rkmk4_step_spatial(r, time_only, T(0), dt), spatial), tol);
    EXPECT_LE(angle_between(rigid::rkmk4_step_spatial(r, with_state, T(0), dt), spatial), tol);
    const Quat<T> q = r.quaternion();
    EXPECT_LE(
        angle_between(SO3<T>::from_quaternion(rigid::rkmk4_step_body(q, with_q, T(0), dt)), body),
        tol);
    EXPECT_LE(
        angle_between(SO3<T>::from_quaternion(rigid::rkmk4_step_spatial(q, time_only, T(0), dt)),
                      spatial),
        tol);
  }
}

/// The classic coning motion: q(t) = (cos(a/2), sin(a/2) cos(W t), sin(a/2) sin(W t), 0), the
/// body axis z sweeping a cone of half-angle a at W rad/s. From w_b = 2 vec(q* qdot) and
/// w_s = 2 vec(qdot q*) (worked by hand):
///   w_b = (-W sin a sin Wt, W sin a cos Wt, -W (1 - cos a)),
///   w_s = (-W sin a sin Wt, W sin a cos Wt,  W (1 - cos a)).
template <class T>
Quat<T> coning_q(T a, T big_w, T t) {
  return Quat<T>::from_wxyz(std::cos(a / 2), std::sin(a / 2) * std::cos(big_w * t),
                            std::sin(a / 2) * std::sin(big_w * t), T(0));
}
template <class T>
V3<T> coning_w(T a, T big_w, T t, T z_sign) {
  return V3<T>(-big_w * std::sin(a) * std::sin(big_w * t),
               big_w * std::sin(a) * std::cos(big_w * t), z_sign * big_w * (1 - std::cos(a)));
}

TYPED_TEST(KinematicsTest, ConingMotionClosedFormRates) {
  using T = TypeParam;
  // The closed-form rates are the derivative of the closed-form attitude (checks the algebra
  // above before it is used as the reference of the convergence test).
  const L a = L(0.5), big_w = 2 * rigid::pi<L>();
  for (const L t : kTimes) {
    const rigid::Vector4<L> qd =
        d1([&](L s) { return coning_q(a, big_w, s).wxyz(); }, t, L(1) / 512);
    const Quat<L> q = coning_q(a, big_w, t);
    const Quat<L> q_dot = Quat<L>::from_wxyz(qd(0), qd(1), qd(2), qd(3));
    const T tol = 16 * eps<T>() * T(big_w);
    EXPECT_LE(max_abs_diff(rigid::body_angular_velocity(q, q_dot), coning_w(a, big_w, t, L(-1))),
              tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_angular_velocity(q, q_dot), coning_w(a, big_w, t, L(1))),
              tol);
  }
}

/// Integrates the coning motion over [0, 1] s in n RKMK4 steps with the given stepper
/// `step(R, t, dt)` and returns the attitude error against the closed form (rad), checking that
/// every step's attitude is a unit quaternion.
template <class T, class Step>
L coning_error(int n, Step&& step) {
  const T a = T(0.5), big_w = 2 * rigid::pi<T>();
  const T dt = T(1) / T(n);
  SO3<T> r = SO3<T>::from_quaternion(coning_q(a, big_w, T(0)));
  T worst_norm = 0;
  for (int i = 0; i < n; ++i) {
    r = step(r, T(i) * dt, dt);
    worst_norm = std::max(worst_norm, std::abs(r.coeffs().norm() - T(1)));
  }
  EXPECT_LE(worst_norm, 4 * eps<T>());
  const SO3<L> exact = SO3<L>::from_quaternion(coning_q(L(a), L(big_w), L(1)));
  return angle_between(r, exact);
}

TYPED_TEST(KinematicsTest, ConingMotionShowsFourthOrderConvergence) {
  using T = TypeParam;
  const T a = T(0.5), big_w = 2 * rigid::pi<T>();
  auto w_b = [=](T t) { return coning_w(a, big_w, t, T(-1)); };
  auto w_s = [=](T t) { return coning_w(a, big_w, t, T(1)); };
  // The same motion with rates that depend on the attitude: w_b = R^T w_s(t), w_s = R w_b(t),
  // which exercises the stage attitudes R exp(u).
  auto w_b_of_r = [=](T t, const SO3<T>& r) { return V3<T>(r.inverse() * w_s(t)); };
  auto w_s_of_r = [=](T t, const SO3<T>& r) { return V3<T>(r * w_b(t)); };
  auto w_b_of_q = [=](T t, const Quat<T>& q) { return V3<T>(q.conjugate().rotate(w_s(t))); };
  using R = SO3<T>;
  const std::vector<std::pair<std::string, std::function<R(const R&, T, T)>>> steppers = {
      {"body(t)", [&](const R& r, T t, T dt) { return rigid::rkmk4_step_body(r, w_b, t, dt); }},
      {"body(t,R)",
       [&](const R& r, T t, T dt) { return rigid::rkmk4_step_body(r, w_b_of_r, t, dt); }},
      {"spatial(t)",
       [&](const R& r, T t, T dt) { return rigid::rkmk4_step_spatial(r, w_s, t, dt); }},
      {"spatial(t,R)",
       [&](const R& r, T t, T dt) { return rigid::rkmk4_step_spatial(r, w_s_of_r, t, dt); }},
      {"quaternion body(t,q)",
       [&](const R& r, T t, T dt) {
         return R::from_quaternion_unchecked(
             rigid::rkmk4_step_body(r.quaternion(), w_b_of_q, t, dt));
       }},
  };
  // dt = 1/n s with W dt = 2 pi/n rad per step. Double: n = 16..128 (errors 3e-5 .. 7e-9, far
  // above rounding, ~n eps). Float: n = 4, 8, 16 only (errors 7e-3 .. 3e-5): at n = 32 the
  // error, 2e-6, is within a factor 20 of float's accumulated rounding (n eps ~ 4e-6 bound), so
  // the ratio would measure rounding, not the method.
  const std::vector<int> ns =
      std::is_same_v<T, float> ? std::vector<int>{4, 8, 16} : std::vector<int>{16, 32, 64, 128};
  for (const auto& [name, step] : steppers) {
    std::string orders;
    L prev = 0;
    for (const int n : ns) {
      const L e = coning_error<T>(n, step);
      if (prev > 0) {
        const L ratio = prev / e;
        // Fourth order: halving dt divides the error by 2^4 = 16 (within 15%).
        EXPECT_GE(ratio, L(16) * L(0.85)) << name << " n = " << n << " error " << e;
        EXPECT_LE(ratio, L(16) * L(1.15)) << name << " n = " << n << " error " << e;
        orders += std::to_string(double(std::log2(ratio))) + " ";
      }
      prev = e;
    }
    this->RecordProperty("order_" + name, orders);
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Twists and moving frames
// ---------------------------------------------------------------------------------------------

/// The origin of the moving frame, a polynomial path (its derivatives are exact).
V3<L> origin_of(L t) {
  return V3<L>(L(0.5) + t - L(0.2) * t * t, L(-1) + L(0.3) * t * t * t, L(0.7) * t);
}
V3<L> origin_dot_of(L t) { return V3<L>(1 - L(0.4) * t, L(0.9) * t * t, L(0.7)); }
V3<L> origin_ddot_of(L t) { return V3<L>(L(-0.4), L(1.8) * t, 0); }

SE3<L> moving_frame(L t) { return SE3<L>(composite(t), origin_of(t)); }

/// Ad_T for twists (v, w), written out: [[R, hat(t) R], [0, R]].
template <class T>
rigid::Matrix6<T> adjoint_of(const SE3<T>& x) {
  const M3<T> r = x.rotation().matrix();
  rigid::Matrix6<T> m;
  m << r, rigid::hat(V3<T>(x.translation())) * r, M3<T>::Zero(), r;
  return m;
}

TYPED_TEST(KinematicsTest, TwistsOfAMovingFrame) {
  using T = TypeParam;
  for (const L t : kTimes) {
    const M4<L> x_dot = d1([](L s) { return M4<L>(moving_frame(s).matrix()); }, t, kStep1);
    const SE3<L> xl = moving_frame(t);
    const V3<L> o = origin_of(t), o_dot = origin_dot_of(t);
    const V3<L> wb = composite_w_b(t), ws = composite_w_s(t);
    // vee(T^-1 Tdot) = (R^T o_dot, w_b); vee(Tdot T^-1) = (o_dot - w_s x o, w_s).
    V6<L> xi_b, xi_s;
    xi_b << xl.rotation().matrix().transpose() * o_dot, wb;
    xi_s << o_dot - ws.cross(o), ws;
    const SE3<T> x = xl.template cast<T>();
    const M4<T> xm = x.matrix();
    const M4<T> xd = x_dot.template cast<T>();
    const T scale = T((1 + o.norm()) * (1 + wb.norm()) + o_dot.norm());
    const T tol = 16 * eps<T>() * scale;
    EXPECT_LE(max_abs_diff(rigid::body_twist(x, xd), xi_b), tol) << "t = " << t;
    EXPECT_LE(max_abs_diff(rigid::body_twist(xm, xd), xi_b), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_twist(x, xd), xi_s), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_twist(xm, xd), xi_s), tol);
    const V6<T> xbt = xi_b.template cast<T>(), xst = xi_s.template cast<T>();
    EXPECT_LE(max_abs_diff(rigid::pose_derivative_body(x, xbt), x_dot), tol);
    EXPECT_LE(max_abs_diff(rigid::pose_derivative_spatial(x, xst), x_dot), tol);
    EXPECT_LE(max_abs_diff(rigid::to_spatial(x, xbt), xi_s), tol);
    EXPECT_LE(max_abs_diff(rigid::to_body(x, xst), xi_b), tol);
  }
}

TYPED_TEST(KinematicsTest, TwistsOfScrewMotions) {
  using T = TypeParam;
  auto g = rigid_test::make_rng(11);
  for (int n = 0; n < 20; ++n) {
    const SE3<L> x0 = SE3<T>::random(g, T(2)).template cast<L>();
    const V6<L> xi = rigid_test::random_vec<T, 6>(g, 1.0).template cast<L>();
    const L t = L(0.3);
    // T(t) = T0 exp(t xi): body twist xi, spatial twist Ad_T0 xi (Ad_exp(t xi) xi = xi).
    auto right = [&](L s) { return M4<L>((x0 * SE3<L>::exp(V6<L>(s * xi))).matrix()); };
    // T(t) = exp(t xi) T0: spatial twist xi, body twist Ad_T0^-1 xi.
    auto left = [&](L s) { return M4<L>((SE3<L>::exp(V6<L>(s * xi)) * x0).matrix()); };
    const SE3<T> xr = (x0 * SE3<L>::exp(V6<L>(t * xi))).template cast<T>();
    const SE3<T> xl = (SE3<L>::exp(V6<L>(t * xi)) * x0).template cast<T>();
    const M4<T> dr = d1(right, t, kStep1).template cast<T>();
    const M4<T> dl = d1(left, t, kStep1).template cast<T>();
    const V6<L> ad_xi = adjoint_of(x0) * xi;
    const V6<L> ad_inv_xi = adjoint_of(SE3<L>(x0.inverse())) * xi;
    const T tol = 16 * eps<T>() * T((1 + x0.translation().norm()) * (1 + xi.norm()));
    EXPECT_LE(max_abs_diff(rigid::body_twist(xr, dr), xi), tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_twist(xr, dr), ad_xi), 2 * tol);
    EXPECT_LE(max_abs_diff(rigid::spatial_twist(xl, dl), xi), 2 * tol);
    EXPECT_LE(max_abs_diff(rigid::body_twist(xl, dl), ad_inv_xi), 2 * tol);
    EXPECT_LE(max_abs_diff(rigid::to_spatial(xr, xi.template cast<T>()), ad_xi), 2 * tol);
    EXPECT_LE(max_abs_diff(rigid::to_body(xl, xi.template cast<T>()), ad_inv_xi), 2 * tol);
  }
}

/// A frame turning as R(t) = exp(a t e_z) exp(b t e_x) (uniform rates a, b), whose body
/// angular velocity and acceleration are, by the notes' composite-rotation rule,
/// w_b = (b, a sin bt, a cos bt) and alpha_b = d/dt w_b = (0, a b cos bt, -a b sin bt).
constexpr L kA = L(0.7), kB = L(-0.5);
SO3<L> turning(L t) { return SO3<L>::exp(V3<L>(0, 0, kA * t)) * SO3<L>::exp(V3<L>(kB * t, 0, 0)); }
V3<L> turning_w_b(L t) { return V3<L>(kB, kA * std::sin(kB * t), kA * std::cos(kB * t)); }
V3<L> turning_alpha_b(L t) {
  return V3<L>(0, kA * kB * std::cos(kB * t), -kA * kB * std::sin(kB * t));
}
/// The point's path in frame-b coordinates (polynomial: derivatives exact).
V3<L> r_of(L t) { return V3<L>(1 + L(0.3) * t, L(-0.5) * t * t, L(0.8) - L(0.1) * t * t * t); }
V3<L> r_dot_of(L t) { return V3<L>(L(0.3), -t, L(-0.3) * t * t); }
V3<L> r_ddot_of(L t) { return V3<L>(0, -1, L(-0.6) * t); }

TYPED_TEST(KinematicsTest, PointKinematicsInAMovingFrame) {
  using T = TypeParam;
  auto p_of = [](L s) { return V3<L>(origin_of(s) + turning(s) * r_of(s)); };
  for (const L t : kTimes) {
    const V3<L> v = d1(p_of, t, kStep1);
    const V3<L> acc = d2(p_of, t, kStep2);
    const SO3<T> r = turning(t).template cast<T>();
    const V3<T> w = turning_w_b(t).template cast<T>(), al = turning_alpha_b(t).template cast<T>();
    const V3<T> rb = r_of(t).template cast<T>(), rd = r_dot_of(t).template cast<T>(),
                rdd = r_ddot_of(t).template cast<T>();
    const V3<T> vo = origin_dot_of(t).template cast<T>(), ao = origin_ddot_of(t).template cast<T>();
    const T scale = T((1 + w.norm()) * (1 + w.norm()) * (1 + rb.norm() + rd.norm() + rdd.norm()) +
                      vo.norm() + ao.norm());
    const T tol = 16 * eps<T>() * scale;
    EXPECT_LE(max_abs_diff(rigid::point_velocity(r, vo, w, rb, rd), v), tol) << "t = " << t;
    EXPECT_LE(max_abs_diff(rigid::point_acceleration(r, ao, w, al, rb, rd, rdd), acc), tol)
        << "t = " << t;
  }
  // The rates used are those of the frame: check them against the frame's own derivative.
  for (const L t : kTimes) {
    const M3<L> r_dot = d1([](L s) { return M3<L>(turning(s).matrix()); }, t, kStep1);
    const V3<L> wb = rigid::body_angular_velocity(turning(t), r_dot);
    EXPECT_LE(max_abs_diff(wb, turning_w_b(t)), L(1e-15));
    const V3<L> alpha = d1([](L s) { return turning_w_b(s); }, t, kStep1);
    EXPECT_LE(max_abs_diff(alpha, turning_alpha_b(t)), L(1e-15));
  }
}

}  // namespace
