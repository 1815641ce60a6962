// Tests of rigid/rigid_body.hpp (inertia helpers, Newton-Euler equations).
//
// Expected values come from mathematics: Euler's equations in components, conservation of
// energy and angular momentum in torque-free motion, the persistence of spin about a principal
// axis, the linearised intermediate-axis instability, and closed-form free fall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rigid/rigid_body.hpp"
#include "test_util.hpp"

// Explicit instantiation: every non-template member compiles for every scalar.
template class rigid::RigidBody<float>;
template class rigid::RigidBody<double>;
template class rigid::RigidBody<long double>;
template struct rigid::RigidBodyState<double>;
template struct rigid::RigidBodyStateDerivative<double>;
template struct rigid::Wrench<double>;
template struct rigid::PrincipalInertia<double>;

namespace {

using rigid_test::eps;
using rigid_test::max_abs_diff;
using L = rigid_test::Ref;

template <class T>
using V3 = rigid::Vector3<T>;
template <class T>
using M3 = rigid::Matrix3<T>;
template <class T>
using SO3 = rigid::SO3<T>;

template <class T>
class RigidBodyTest : public ::testing::Test {};
TYPED_TEST_SUITE(RigidBodyTest, rigid_test::Scalars);

template <class T>
M3<T> general_inertia() {
  // Principal moments (2, 3, 4) (triangle inequality holds) in tilted axes.
  const SO3<T> q = SO3<T>::exp(V3<T>(T(0.3), T(-0.5), T(0.8)));
  return q.matrix() * V3<T>(2, 3, 4).asDiagonal() * q.matrix().transpose();
}

TYPED_TEST(RigidBodyTest, InertiaHelpers) {
  using T = TypeParam;
  auto g = rigid_test::make_rng(13);
  const M3<T> ib = general_inertia<T>();
  const T tol = 32 * eps<T>() * T(4);
  for (int n = 0; n < 20; ++n) {
    const SO3<T> r = SO3<T>::random(g);
    const M3<T> ia = rigid::rotate_inertia(r, ib);
    const V3<T> w = rigid_test::random_vec<T, 3>(g);
    EXPECT_LE(max_abs_diff(ia * (r * w), r * V3<T>(ib * w)), tol);
    EXPECT_NEAR((r * w).dot(ia * (r * w)), w.dot(ib * w), tol);
    EXPECT_LE(max_abs_diff(ia, M3<T>(ia.transpose())), tol);
  }

  // Parallel axis against the definition sum m (|x|^2 I - x x^T) over point masses.
  const std::vector<T> m = {T(1), T(2), T(0.5), T(1.5), T(3)};
  std::vector<V3<T>> x;
  for (size_t i = 0; i < m.size(); ++i) x.push_back(rigid_test::random_vec<T, 3>(g, 2.0));
  auto inertia_about = [&](const V3<T>& p) {
    M3<T> s = M3<T>::Zero();
    for (size_t i = 0; i < m.size(); ++i) {
      const V3<T> d = x[i] - p;
      s += m[i] * (d.squaredNorm() * M3<T>::Identity() - d * d.transpose());
    }
    return s;
  };
  T mass = 0;
  V3<T> c = V3<T>::Zero();
  for (size_t i = 0; i < m.size(); ++i) {
    mass += m[i];
    c += m[i] * x[i];
  }
  c /= mass;
  const M3<T> ic = inertia_about(c);
  const V3<T> p(T(0.5), T(-1), T(2));
  const M3<T> ip = inertia_about(p);
  const T ptol = 64 * eps<T>() * ip.norm();
  EXPECT_LE(max_abs_diff(rigid::parallel_axis(ic, mass, V3<T>(c - p)), ip), ptol);
  EXPECT_LE(max_abs_diff(rigid::parallel_axis(ic, mass, V3<T>(p - c)), ip), ptol);
  EXPECT_TRUE(rigid::is_valid_inertia(ic));
  EXPECT_TRUE(rigid::is_valid_inertia(ip));

  // Principal axes of Q diag(3, 1, 2.5) Q^T: moments ascending, axes Q's columns up to sign,
  // right-handed (the eigen-solver's signs are arbitrary, so many Q are tried).
  const T etol = 32 * eps<T>() * T(3);
  for (int n = 0; n < 20; ++n) {
    const SO3<T> q = SO3<T>::random(g);
    const M3<T> qm = q.matrix();
    const M3<T> iq = qm * V3<T>(3, 1, T(2.5)).asDiagonal() * qm.transpose();
    const rigid::PrincipalInertia<T> pa = rigid::principal_axes(iq);
    EXPECT_NEAR(pa.moments(0), T(1), etol);
    EXPECT_NEAR(pa.moments(1), T(2.5), etol);
    EXPECT_NEAR(pa.moments(2), T(3), etol);
    const M3<T> rp = pa.R_b_p.matrix();
    EXPECT_NEAR(rp.determinant(), T(1), 8 * eps<T>());
    EXPECT_LE(max_abs_diff(rp * pa.moments.asDiagonal() * rp.transpose(), iq), etol);
    EXPECT_NEAR(std::abs(rp.col(0).dot(qm.col(1))), T(1), etol);
    EXPECT_NEAR(std::abs(rp.col(1).dot(qm.col(2))), T(1), etol);
    EXPECT_NEAR(std::abs(rp.col(2).dot(qm.col(0))), T(1), etol);
  }
}

TYPED_TEST(RigidBodyTest, InertiaValidation) {
  using T = TypeParam;
  using E = std::invalid_argument;
  auto diag = [](T a, T b, T c) { return M3<T>(V3<T>(a, b, c).asDiagonal()); };
  // Valid: a cube (1, 1, 1), a lamina on the triangle inequality's edge (1, 1, 2).
  EXPECT_TRUE(rigid::is_valid_inertia(diag(1, 1, 1)));
  EXPECT_TRUE(rigid::is_valid_inertia(diag(1, 1, 2)));
  EXPECT_NO_THROW(rigid::check_inertia(diag(1, 1, 2)));
  M3<T> asym = diag(2, 3, 4);
  asym(0, 1) = T(0.1);
  M3<T> nan = diag(2, 3, 4);
  nan(2, 2) = std::numeric_limits<T>::quiet_NaN();
  const struct {
    M3<T> m;
    const char* needle;
  } bad[] = {{asym, "not symmetric"},
             {nan, "non-finite"},
             {diag(1, 2, -1), "not positive definite"},
             {diag(0, 1, 1), "not positive definite"},
             {diag(1, 1, T(2.1)), "triangle inequality"},
             {diag(1, 1, 3), "triangle inequality"}};
  for (const auto& b : bad) {
    EXPECT_FALSE(rigid::is_valid_inertia(b.m)) << b.needle;
    rigid_test::expect_throws_with<E>([&] { rigid::check_inertia(b.m); }, b.needle);
    rigid_test::expect_throws_with<E>([&] { rigid::principal_axes(b.m); }, b.needle);
    rigid_test::expect_throws_with<E>([&] { (void)rigid::RigidBody<T>(T(1), b.m); }, b.needle);
  }
  for (const T m :
       {T(0), T(-1), std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
    rigid_test::expect_throws_with<E>([&] { (void)rigid::RigidBody<T>(m, diag(1, 1, 1)); },
                                      "expected a finite mass > 0");
  }
}

TYPED_TEST(RigidBodyTest, EulerEquationsReduceToTheComponentForm) {
  using T = TypeParam;
  auto g = rigid_test::make_rng(17);
  const T i1 = T(1.5), i2 = T(2.5), i3 = T(3.2);
  const rigid::RigidBody<T> principal(T(2), M3<T>(V3<T>(i1, i2, i3).asDiagonal()));
  const rigid::RigidBody<T> general(T(2), general_inertia<T>());
  for (int n = 0; n < 50; ++n) {
    const V3<T> w = rigid_test::random_vec<T, 3>(g, 3.0);
    const V3<T> mo = rigid_test::random_vec<T, 3>(g, 2.0);
    const T tol = 32 * eps<T>() * (1 + w.squaredNorm() + mo.norm());
    // The notes: I1 w1_dot + (I3 - I2) w2 w3 = M1, and cyclically.
    const V3<T> component((mo(0) - (i3 - i2) * w(1) * w(2)) / i1,
                          (mo(1) - (i1 - i3) * w(2) * w(0)) / i2,
                          (mo(2) - (i2 - i1) * w(0) * w(1)) / i3);
    EXPECT_LE(max_abs_diff(principal.angular_acceleration(w, mo), component), tol);
    // General inertia: the residual of I w_dot + w x (I w) = M vanishes.
    const M3<T> ig = general.inertia();
    const V3<T> wd = general.angular_acceleration(w, mo);
    EXPECT_LE(max_abs_diff(V3<T>(ig * wd + w.cross(ig * w)), mo), 4 * tol);

    // The state derivative.
    rigid::RigidBodyState<T> s;
    s.p_w = rigid_test::random_vec<T, 3>(g);
    s.v_w = rigid_test::random_vec<T, 3>(g);
    s.R_w_b = SO3<T>::random(g);
    s.w_b = w;
    const V3<T> f = rigid_test::random_vec<T, 3>(g, 5.0);
    const rigid::RigidBodyStateDerivative<T> d = general.derivative(s, f, mo);
    EXPECT_EQ(d.p_w_dot, s.v_w);
    EXPECT_LE(max_abs_diff(d.v_w_dot, V3<T>(f / 2)), 4 * eps<T>() * 5);
    EXPECT_EQ(d.w_b, s.w_b);
    EXPECT_EQ(d.w_b_dot, wd);
    const rigid::RigidBodyStateDerivative<T> db = general.derivative_body_force(s, f, mo);
    EXPECT_LE(max_abs_diff(db.v_w_dot, V3<T>(s.R_w_b.matrix() * f / 2)), 16 * eps<T>() * 5);
  }
}

/// Torque-free motion of a body with general inertia over 20 s in n RKMK4 steps: the largest
/// relative errors of the rotational kinetic energy (the translational part is constant) and
/// of the world angular momentum.
template <class T>
std::pair<L, L> torque_free_errors(int n) {
  const rigid::RigidBody<T> b(T(2), general_inertia<T>());
  rigid::RigidBodyState<T> s;
  s.w_b = V3<T>(T(0.7), T(-1.2), T(0.9));
  s.R_w_b = SO3<T>::rot_y(T(0.4));
  s.v_w = V3<T>(T(0.5), T(-0.25), T(1));
  const L e0 = b.rotational_energy(s.w_b);
  const V3<L> l0 = b.angular_momentum_world(s).template cast<L>();
  const V3<L> p0 = s.p_w.template cast<L>(), v0 = s.v_w.template cast<L>();
  const T dt = T(20) / T(n);
  L de = 0, dl = 0;
  for (int i = 0; i < n; ++i) {
    s = b.step(s, dt, V3<T>::Zero(), V3<T>::Zero());
    de = std::max(de, std::abs(L(b.rotational_energy(s.w_b)) - e0) / e0);
    dl = std::max(dl, (b.angular_momentum_world(s).template cast<L>() - l0).norm() / l0.norm());
  }
  // No force: the centre of mass moves uniformly (RK4 is exact on a linear path).
  EXPECT_LE(max_abs_diff(s.v_w, v0), 4 * eps<T>());
  EXPECT_LE(max_abs_diff(s.p_w, V3<L>(p0 + L(20) * v0)), L(n) * eps<T>() * 32);
  return {de, dl};
}

TYPED_TEST(RigidBodyTest, TorqueFreeMotionConservesEnergyAndAngularMomentum) {
  using T = TypeParam;
  if constexpr (std::is_same_v<T, double>) {
    // dt = 0.05, 0.025, 0.0125 s (|w| ~ 1.7 rad/s): fourth-order convergence of both
    // invariants' errors (the error of an invariant along an RK4 solution is O(dt^4)), each
    // below (dt / 1 s)^4 over the 20 s.
    std::pair<L, L> prev{0, 0};
    for (const int n : {400, 800, 1600}) {
      const auto [de, dl] = torque_free_errors<T>(n);
      const L dt = L(20) / n;
      EXPECT_LE(de, dt * dt * dt * dt);
      EXPECT_LE(dl, dt * dt * dt * dt);
      if (prev.first > 0) {
        EXPECT_GE(prev.first / de, L(16) * L(0.85)) << "energy, n = " << n;
        EXPECT_LE(prev.first / de, L(16) * L(1.15)) << "energy, n = " << n;
        EXPECT_GE(prev.second / dl, L(16) * L(0.85)) << "momentum, n = " << n;
        EXPECT_LE(prev.second / dl, L(16) * L(1.15)) << "momentum, n = " << n;
      }
      prev = {de, dl};
    }
  } else {
    // Float: at dt = 0.1 s the truncation (7e-7 in double) already meets float's accumulated
    // rounding, so bound the error by truncation (dt^4) plus rounding (n eps).
    const int n = 200;
    const auto [de, dl] = torque_free_errors<T>(n);
    const L dt = L(20) / n;
    EXPECT_LE(de, dt * dt * dt * dt + n * eps<T>());
    EXPECT_LE(dl, dt * dt * dt * dt + n * eps<T>());
  }
}

TYPED_TEST(RigidBodyTest, SpinAboutAPrincipalAxisPersists) {
  using T = TypeParam;
  const rigid::RigidBody<T> b(T(1), M3<T>(V3<T>(1, 2, 3).asDiagonal()));
  const T big_w = T(1.3), dt = T(0.01);
  const int n = 1000;
  for (int axis = 0; axis < 3; ++axis) {
    rigid::RigidBodyState<T> s;
    s.w_b = big_w * V3<T>::Unit(axis);
    for (int i = 0; i < n; ++i) s = b.step(s, dt, V3<T>::Zero(), V3<T>::Zero());
    // w x (I w) = 0 exactly for w along a principal axis: the rate does not change at all, and
    // the attitude is the uniform rotation exp(W t e_axis) to n roundings.
    EXPECT_EQ(s.w_b, V3<T>(big_w * V3<T>::Unit(axis))) << "axis " << axis;
    const SO3<L> exact = SO3<L>::exp(V3<L>(L(n) * L(dt) * L(big_w) * V3<L>::Unit(axis)));
    EXPECT_LE(rigid::distance(s.R_w_b.template cast<L>(), exact), L(n) * eps<T>());
  }
}

TYPED_TEST(RigidBodyTest, IntermediateAxisIsUnstable) {
  using T = TypeParam;
  // I = diag(1, 2, 3), spin W = 1 rad/s about an axis, perturbed by d = 1e-6 rad/s on the other
  // two. Linearised about the intermediate axis: w1' = -W w3, w3' = -(W/3) w1, so
  // w1(t) = A e^(lt) + B e^(-lt) with l = W sqrt((I2 - I1)(I3 - I2)/(I1 I3)) = W/sqrt(3),
  // A = d (1 - sqrt 3)/2, B = d (1 + sqrt 3)/2. About the minor and major axes the
  // perturbation only oscillates.
  const rigid::RigidBody<T> b(T(1), M3<T>(V3<T>(1, 2, 3).asDiagonal()));
  const T d = T(1e-6), dt = T(0.01);
  for (int axis = 0; axis < 3; ++axis) {
    rigid::RigidBodyState<T> s;
    s.w_b = V3<T>::Constant(d);
    s.w_b(axis) = T(1);
    T dev = 0, w_min = 1;
    for (int i = 1; i <= 10000; ++i) {
      s = b.step(s, dt, V3<T>::Zero(), V3<T>::Zero());
      V3<T> dw = s.w_b;
      dw(axis) -= T(1);
      dev = std::max(dev, dw.norm());
      w_min = std::min(w_min, s.w_b(axis));
      if (axis == 1 && (i == 1000 || i == 1200)) {
        const L t = L(i) * L(dt), l = 1 / std::sqrt(L(3));
        const L w1 = L(d) * ((1 - std::sqrt(L(3))) / 2 * std::exp(l * t) +
                             (1 + std::sqrt(L(3))) / 2 * std::exp(-l * t));
        // The linearisation holds to (|w1|/W)^2 ~ 1e-7 relative at these amplitudes (1e-4).
        EXPECT_LE(std::abs(L(s.w_b(0)) / w1 - L(1)), L(1e-3)) << "t = " << t;
      }
    }
    if (axis == 1) {
      // The perturbation grows to order W and the body tumbles: w2 reverses.
      EXPECT_LT(w_min, T(-0.99));
    } else {
      EXPECT_LE(dev, 4 * d) << "axis " << axis;
      EXPECT_GT(w_min, T(1) - 4 * d);
    }
  }
}

TYPED_TEST(RigidBodyTest, TimeVaryingWrenchAndFreeFall) {
  using T = TypeParam;
  // About the principal axis z, a moment M(t) = M0 cos t gives w_z = w0 + (M0/I3) sin t and the
  // attitude exp(th(t) e_z), th = w0 t + (M0/I3)(1 - cos t); a constant world force m g gives
  // the parabola p0 + v0 t + g t^2/2, which RK4 integrates exactly.
  const T m = T(1.5), i3 = T(3), m0 = T(0.8), w0 = T(0.4);
  const rigid::RigidBody<T> b(m, M3<T>(V3<T>(1, 2, i3).asDiagonal()));
  const V3<T> grav(0, 0, T(-9.81));
  auto wrench = [&](T t, const rigid::RigidBodyState<T>&) {
    return rigid::Wrench<T>{m * grav, V3<T>(0, 0, m0 * std::cos(t))};
  };
  rigid::RigidBodyState<T> s;
  s.v_w = V3<T>(1, 2, 3);
  s.w_b = V3<T>(0, 0, w0);
  const int n = 400;
  const T dt = T(0.01);
  for (int i = 0; i < n; ++i) s = b.step(s, T(i) * dt, dt, wrench);
  const L t = L(n) * L(dt);
  const L wz = L(w0) + L(m0) / L(i3) * std::sin(t);
  const L th = L(w0) * t + L(m0) / L(i3) * (1 - std::cos(t));
  // Simpson's rule on a smooth rate: error ~ dt^4 |f^(4)| t / 180, far under dt^4.
  const L trunc = std::pow(L(dt), 4);
  EXPECT_LE(std::abs(L(s.w_b(2)) - wz), trunc + L(n) * eps<T>());
  EXPECT_EQ(s.w_b(0), T(0));
  EXPECT_EQ(s.w_b(1), T(0));
  EXPECT_LE(rigid::distance(s.R_w_b.template cast<L>(), SO3<L>::rot_z(th)), trunc + n * eps<T>());
  const V3<L> p = V3<L>(1, 2, 3) * t + grav.template cast<L>() * t * t / 2;
  // Each step rounds at the scale of |p| <= 100 m and |v| <= 40 m/s.
  EXPECT_LE(max_abs_diff(s.p_w, p), n * eps<T>() * 100);
  EXPECT_LE(max_abs_diff(s.v_w, V3<L>(V3<L>(1, 2, 3) + grav.template cast<L>() * t)),
            n * eps<T>() * 40);
}

}  // namespace
