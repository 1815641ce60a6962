// Tests of rigid::SE23 (se23.hpp), the extended poses SE_2(3).
//
// Expected values come from mathematics: Sola, Deray & Atchuthan (2018)'s extended pose
// relations (exp(rho_v, rho_p, w) = (exp(w), J_l(w) rho_v, J_l(w) rho_p), whose blocks are
// SO3's left Jacobian and SE3's), IMU-style constant-acceleration kinematics integrated in
// closed form (v' = v + (R a + g) dt, p' = p + v dt + (R a + g) dt^2/2; the velocity increment
// of a body accelerating at a constant rate about z, a/w (sin wT, 1 - cos wT, 0)), and the group
// laws of the 5x5 matrices. None is copied from the library's output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rigid/rigid.hpp"
#include "test_util.hpp"

// Explicit instantiation: every non-template member compiles for every scalar and storage.
template class rigid::SE23<float>;
template class rigid::SE23<double>;
template class rigid::SE23<long double>;
template class Eigen::Map<rigid::SE23<double>>;
template class Eigen::Map<const rigid::SE23<double>>;

namespace {

using rigid_test::eps;
using rigid_test::expect_invalid_argument;
using rigid_test::max_abs_diff;

template <class T>
class SE23Test : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SE23Test, Scalars);

TYPED_TEST(SE23Test, LayoutAndMatrix) {
  using T = TypeParam;
  using G = rigid::SE23<T>;
  const rigid::SO3<T> r = rigid::SO3<T>::rot_x(T(0.4));
  const rigid::Vector3<T> v(T(1), T(2), T(3)), p(T(-4), T(5), T(-6));
  const G x(r, v, p);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(x.data()[i], r.coeffs()[i]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(x.data()[4 + i], v(i));
    EXPECT_EQ(x.data()[7 + i], p(i));
  }
  Eigen::Matrix<T, 5, 5> m = Eigen::Matrix<T, 5, 5>::Identity();
  m.template topLeftCorner<3, 3>() = r.matrix();
  m.template block<3, 1>(0, 3) = v;
  m.template block<3, 1>(0, 4) = p;
  EXPECT_EQ(x.matrix(), m);
  EXPECT_EQ(G().matrix(), (Eigen::Matrix<T, 5, 5>::Identity()));
  // Points move with the pose part (the matrix on (x, 0, 1)); vectors only rotate.
  const rigid::Vector3<T> q(T(0.5), T(-1), T(2));
  EXPECT_LE(max_abs_diff(x * q, r.matrix() * q + p), 8 * eps<T>());
  EXPECT_LE(max_abs_diff(x.transform_vector(q), r.matrix() * q), 8 * eps<T>());
}

TYPED_TEST(SE23Test, ExpIsTheExtendedPoseOfSola) {
  using T = TypeParam;
  using G = rigid::SE23<T>;
  using V9 = Eigen::Matrix<T, 9, 1>;
  std::mt19937_64 g(2301);
  for (const double angle : {0.0, 1e-9, 1e-4, 0.5, 2.0, 3.1}) {
    V9 xi;
    xi.template head<6>() = rigid_test::random_vec<T, 6>(g);
    xi.template tail<3>() = rigid_test::random_unit<T>(g) * T(angle);
    const G x = G::exp(xi);
    const rigid::Vector3<T> w = xi.template tail<3>();
    const rigid::Matrix3<T> jl = rigid::SO3<T>::left_jacobian(w);
    EXPECT_TRUE(x.rotation().is_approx(rigid::SO3<T>::exp(w), 4 * eps<T>()));
    EXPECT_LE(max_abs_diff(x.velocity(), jl * xi.template head<3>()), 16 * eps<T>());
    EXPECT_LE(max_abs_diff(x.position(), jl * xi.template segment<3>(3)), 16 * eps<T>());
    // Each linear part is an SE3 exponential with the same w.
    const rigid::SE3<T> ep =
        rigid::SE3<T>::exp(rigid::detail::stack(rigid::Vector3<T>(xi.template segment<3>(3)), w));
    EXPECT_LE(max_abs_diff(x.pose().matrix(), ep.matrix()), 8 * eps<T>());
    // The left Jacobian: SO3's on the diagonal, SE3's Q blocks in the w column, zeros between
    // the two linear parts.
    const Eigen::Matrix<T, 9, 9> j = G::left_jacobian(xi);
    for (int b = 0; b < 9; b += 3)
      EXPECT_LE(max_abs_diff(rigid::Matrix3<T>(j.template block<3, 3>(b, b)), jl), 8 * eps<T>());
    EXPECT_EQ(rigid::Matrix3<T>(j.template block<3, 3>(0, 3)), rigid::Matrix3<T>::Zero());
    EXPECT_EQ(rigid::Matrix3<T>(j.template block<3, 3>(3, 0)), rigid::Matrix3<T>::Zero());
    const rigid::Matrix6<T> jse3 = rigid::SE3<T>::left_jacobian(
        rigid::detail::stack(rigid::Vector3<T>(xi.template head<3>()), w));
    EXPECT_LE(max_abs_diff(rigid::Matrix3<T>(j.template block<3, 3>(0, 6)),
                           rigid::Matrix3<T>(jse3.template topRightCorner<3, 3>())),
              8 * eps<T>());
  }
}

TYPED_TEST(SE23Test, ConstantAccelerationIntegrationIsComposition) {
  // Barrau & Bonnabel's form of the IMU step at zero angular rate: X' = G_dt f_dt(X) U_dt with
  // G_dt = (I, g dt, g dt^2/2) (gravity, on the left), U_dt = (I, a dt, a dt^2/2) (the body's
  // specific force a, on the right) and f_dt(R, v, p) = (R, v, p + v dt) (the flow, an
  // automorphism), against the closed-form kinematics over N steps.
  using T = TypeParam;
  using G = rigid::SE23<T>;
  using V3 = rigid::Vector3<T>;
  const V3 gravity(T(0), T(0), T(-9.81)), a(T(0.5), T(-1.0), T(10.2));
  const rigid::SO3<T> r = rigid::SO3<T>::exp(V3(T(0.1), T(-0.4), T(1.2)));
  const V3 v0(T(1), T(2), T(0.5)), p0(T(10), T(-5), T(100));
  const T dt = T(0.01);
  const int n = 100;
  const G gdt(rigid::SO3<T>(), V3(gravity * dt), V3(gravity * (dt * dt / 2)));
  const G udt(rigid::SO3<T>(), V3(a * dt), V3(a * (dt * dt / 2)));
  G x(r, v0, p0);
  for (int k = 0; k < n; ++k) {
    const G flowed(x.rotation(), x.velocity(), V3(x.position() + x.velocity() * dt));
    x = gdt * flowed * udt;
  }
  const T tt = dt * T(n);
  const V3 acc = r.matrix() * a + gravity;
  const V3 v_ref = v0 + acc * tt;
  const V3 p_ref = p0 + v0 * tt + acc * (tt * tt / 2);
  EXPECT_LE(max_abs_diff(x.velocity(), v_ref), T(n) * 64 * eps<T>());
  EXPECT_LE(max_abs_diff(x.position(), p_ref), T(n) * 64 * eps<T>() * T(100));
  EXPECT_TRUE(x.rotation().is_approx(r, T(n) * 4 * eps<T>()));
}

TYPED_TEST(SE23Test, VelocityIncrementWhileTurning) {
  // A body turning at rate w about z with constant body acceleration a along x for a time T:
  // the velocity increment int_0^T Rz(w s) a ds = (a/w) (sin wT, 1 - cos wT, 0), and
  // exp((a T, 0, w T)) carries exactly that in its velocity.
  using T = TypeParam;
  using G = rigid::SE23<T>;
  const double w = 0.8, a = 2.0, tt = 1.7;
  Eigen::Matrix<T, 9, 1> xi = Eigen::Matrix<T, 9, 1>::Zero();
  xi(0) = T(a * tt);
  xi(8) = T(w * tt);
  const G x = G::exp(xi);
  EXPECT_NEAR(x.velocity()(0), T(a / w * std::sin(w * tt)), 16 * eps<T>());
  EXPECT_NEAR(x.velocity()(1), T(a / w * (1 - std::cos(w * tt))), 16 * eps<T>());
  EXPECT_EQ(x.velocity()(2), T(0));
  EXPECT_EQ(x.position(), rigid::Vector3<T>::Zero());
}

TYPED_TEST(SE23Test, EmbeddingOfSe3AgreesWithSe3) {
  using T = TypeParam;
  using G = rigid::SE23<T>;
  using E = rigid::SE3<T>;
  std::mt19937_64 g(2302);
  for (int n = 0; n < 20; ++n) {
    const E a = E::random(g), b = E::random(g);
    const rigid::Vector3<T> va = rigid_test::random_vec<T, 3>(g);
    const rigid::Vector3<T> vb = rigid_test::random_vec<T, 3>(g);
    const G xa(a, va), xb(b, vb);
    // pose() is a homomorphism: the pose of a product is the product of the poses.
    EXPECT_LE(max_abs_diff((xa * xb).pose().matrix(), (a * b).matrix()), 16 * eps<T>());
    EXPECT_LE(max_abs_diff(xa.inverse().pose().matrix(), a.inverse().matrix()), 16 * eps<T>());
    // With zero velocity the log is SE3's (0, v, w).
    const G za(a, rigid::Vector3<T>::Zero());
    const Eigen::Matrix<T, 9, 1> l = za.log();
    const rigid::Vector6<T> xi = a.log();
    EXPECT_LE(max_abs_diff(l.template head<3>(), rigid::Vector3<T>::Zero()), 0);
    EXPECT_LE(max_abs_diff(l.template tail<6>(), xi), 32 * eps<T>());
    // The velocity transforms as a vector: (X Y).v = R_X v_Y + v_X.
    EXPECT_LE(max_abs_diff((xa * xb).velocity(), a.rotation().matrix() * vb + va), 16 * eps<T>());
  }
}

TYPED_TEST(SE23Test, FromMatrixRejectsBadInput) {
  using T = TypeParam;
  using G = rigid::SE23<T>;
  using M5 = Eigen::Matrix<T, 5, 5>;
  std::mt19937_64 g(2303);
  const G x = G::random(g);
  EXPECT_TRUE(G::from_matrix(x.matrix()).is_approx(x, 8 * eps<T>()));
  M5 nan = x.matrix();
  nan(2, 4) = std::numeric_limits<T>::quiet_NaN();
  expect_invalid_argument([&] { G::from_matrix(nan); }, {"rigid::SE23::from_matrix", "non-finite"});
  M5 bottom = x.matrix();
  bottom(4, 3) = T(1);
  expect_invalid_argument([&] { G::from_matrix(bottom); }, {"bottom rows", "(0 0 0 0 1)"});
  M5 swapped = x.matrix();
  swapped(3, 3) = T(0);
  swapped(3, 4) = T(1);
  expect_invalid_argument([&] { G::from_matrix(swapped); }, {"bottom rows"});
  M5 scaled = x.matrix();
  scaled.template topLeftCorner<3, 3>() *= T(2);
  expect_invalid_argument([&] { G::from_matrix(scaled); }, {"rotation block", "not a rotation"});
  M5 reflection = M5::Identity();
  reflection(1, 1) = T(-1);
  expect_invalid_argument([&] { G::from_matrix(reflection); }, {"rotation block"});
  for (const M5& bad : {nan, bottom, swapped, scaled, reflection})
    EXPECT_FALSE(G::try_from_matrix(bad).has_value());
  M5 near_ok = x.matrix();
  near_ok(3, 0) = rigid::default_tolerance<T>() / 2;
  EXPECT_NO_THROW(G::from_matrix(near_ok));
}

}  // namespace
