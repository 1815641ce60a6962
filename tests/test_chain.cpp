// Tests of rigid::ScrewChain (chain.hpp): the lecture notes' revolute-prismatic arm in closed
// form, the space and body Jacobians against 5-point differences of the forward kinematics in
// long double, and the validation of screws and joint counts.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rigid/chain.hpp"
#include "test_util.hpp"

// Explicit instantiation: every non-template member compiles for every scalar.
template class rigid::ScrewChain<float>;
template class rigid::ScrewChain<double>;
template class rigid::ScrewChain<long double>;

namespace {

using LD = long double;
using Matrix4L = Eigen::Matrix<LD, 4, 4>;
using rigid_test::eps;
using rigid_test::expect_invalid_argument;
using rigid_test::pose_matrix_ref;

/// Error bound of a 5-point central difference in long double with h = 2^-12 on functions
/// with |f^(5)|, |f| <= 10: h^4 |f^(5)|/30 + (3/2) eps |f|/h per entry, about 1e-14.
constexpr LD kDiffError = 1e-14L;

template <class M>
LD max_abs(const M& m) {
  return m.cwiseAbs().maxCoeff();
}

/// Names the typed instantiations ChainTest/float, ChainTest/double.
struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    return sizeof(T) == sizeof(float) ? "float" : "double";
  }
};

template <class T>
class ChainTest : public ::testing::Test {};
TYPED_TEST_SUITE(ChainTest, rigid_test::Scalars, ScalarNames);

TYPED_TEST(ChainTest, LectureNotesRevolutePrismaticExample) {
  using T = TypeParam;
  using V3 = rigid::Vector3<T>;
  const T l1 = T(0.8), l2 = T(0.5), l3 = T(0.35), l4 = T(0.1);
  // Revolute about z through the origin, then prismatic along z; home translation
  // (0, l2 + l3, l1 - l4).
  const rigid::ScrewChain<T> chain(
      std::vector<rigid::Vector6<T>>{rigid::revolute_screw(V3(T(0), T(0), T(1)), V3::Zero()),
                                     rigid::prismatic_screw(V3(T(0), T(0), T(1)))},
      rigid::SE3<T>::from_translation(V3(T(0), l2 + l3, l1 - l4)));
  EXPECT_EQ(chain.num_joints(), 2);
  for (const T q1 : {T(0), T(0.3), T(-1.2), T(2.5), T(3.1)}) {
    for (const T q2 : {T(0), T(0.25), T(-0.4)}) {
      const rigid::Matrix4<T> m = chain.forward(Eigen::Matrix<T, 2, 1>(q1, q2)).matrix();
      const T c1 = std::cos(q1), s1 = std::sin(q1);
      rigid::Matrix4<T> expected;
      expected << c1, -s1, 0, -s1 * (l2 + l3),  //
          s1, c1, 0, c1 * (l2 + l3),            //
          0, 0, 1, l1 - l4 + q2,                //
          0, 0, 0, 1;
      const T tol = 8 * eps<T>();
      EXPECT_LE((m - expected).cwiseAbs().maxCoeff(), tol) << "q1 " << q1 << " q2 " << q2;
      // The entries fixed by the structure come out exactly.
      EXPECT_EQ(m(0, 2), T(0));
      EXPECT_EQ(m(1, 2), T(0));
      EXPECT_EQ(m(2, 0), T(0));
      EXPECT_EQ(m(2, 1), T(0));
      EXPECT_EQ(m(2, 2), T(1));
      EXPECT_EQ(m(2, 3), l1 - l4 + q2);
      EXPECT_EQ(m.row(3), (rigid::Vector4<T>(T(0), T(0), T(0), T(1)).transpose()));
    }
  }
}

/// A 6-joint chain of mixed joint types, built in T and (from the same rounded numbers) in
/// long double.
template <class T>
rigid::ScrewChain<T> mixed_chain(std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<rigid::Vector6<T>> screws;
  for (int i = 0; i < 6; ++i) {
    const rigid::Vector3<T> axis = rigid_test::random_unit<T>(gen);
    const rigid::Vector3<T> point(T(u(gen)), T(u(gen)), T(u(gen)));
    if (i == 2)
      screws.push_back(rigid::prismatic_screw(axis));
    else if (i == 4)
      screws.push_back(rigid::helical_screw(axis, point, T(0.2)));
    else
      screws.push_back(rigid::revolute_screw(axis, point));
  }
  return rigid::ScrewChain<T>(screws, rigid::SE3<T>::random(gen, T(1)));
}

TYPED_TEST(ChainTest, JacobiansMatchDifferencesOfForwardKinematics) {
  using T = TypeParam;
  std::mt19937 gen(14);
  for (int trial = 0; trial < 5; ++trial) {
    const rigid::ScrewChain<T> chain = mixed_chain<T>(gen);
    const rigid::ScrewChain<LD> wide_chain(
        Eigen::Matrix<LD, 6, Eigen::Dynamic>(chain.space_screws().template cast<LD>()),
        chain.home().template cast<LD>());
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    Eigen::Matrix<T, Eigen::Dynamic, 1> q(6);
    for (int i = 0; i < 6; ++i) q(i) = T(u(gen));
    const Eigen::Matrix<LD, Eigen::Dynamic, 1> ql = q.template cast<LD>();
    const Matrix4L t = pose_matrix_ref(wide_chain.forward(ql));
    const Matrix4L t_inv = t.inverse();
    // 5-point differences of T(q) (kDiffError per entry, |T| <= ~6), then the spatial twist
    // vee(dT T^-1) and the body twist vee(T^-1 dT).
    const LD h = std::ldexp(1.0L, -12);
    Eigen::Matrix<LD, 6, Eigen::Dynamic> js(6, 6), jb(6, 6);
    for (int i = 0; i < 6; ++i) {
      const auto f = [&](LD d) {
        Eigen::Matrix<LD, Eigen::Dynamic, 1> qd = ql;
        qd(i) += d;
        return pose_matrix_ref(wide_chain.forward(qd));
      };
      const Matrix4L dt = (-f(2 * h) + 8 * f(h) - 8 * f(-h) + f(-2 * h)) / (12 * h);
      const Matrix4L s = dt * t_inv, b = t_inv * dt;
      js.col(i) << s.topRightCorner<3, 1>(), s(2, 1), s(0, 2), s(1, 0);
      jb.col(i) << b.topRightCorner<3, 1>(), b(2, 1), b(0, 2), b(1, 0);
    }
    // The difference quotient of T(q) is within kDiffError per entry; multiplying by T^-1
    // (rows of norm <= ~4 here) scales that by 4. The chain's Jacobian in T carries a few
    // dozen roundings of entries of size <= |J| (about 2 here).
    const LD tol = 4 * kDiffError + 64 * eps<T>() * (1 + max_abs(js));
    EXPECT_LE(max_abs(chain.space_jacobian(q).template cast<LD>().eval() - js), tol);
    EXPECT_LE(max_abs(chain.body_jacobian(q).template cast<LD>().eval() - jb), tol);
    // J_s = Ad_T J_b, and the body screws give the same forward kinematics from the right.
    const rigid::SE3<T> tq = chain.forward(q);
    EXPECT_LE(
        (chain.space_jacobian(q) - tq.adjoint() * chain.body_jacobian(q)).cwiseAbs().maxCoeff(),
        256 * eps<T>() * 10);
    rigid::SE3<T> right = chain.home();
    const auto body = chain.body_screws();
    for (int i = 0; i < 6; ++i) right *= rigid::SE3<T>::exp(rigid::Vector6<T>(body.col(i) * q(i)));
    EXPECT_TRUE(right.is_approx(tq, 256 * eps<T>()));
  }
}

TYPED_TEST(ChainTest, ScrewsAndJointCountsAreValidated) {
  using T = TypeParam;
  using V3 = rigid::Vector3<T>;
  using V6 = rigid::Vector6<T>;
  // A revolute screw: the points of its axis stay fixed; others turn about it.
  const V6 s = rigid::revolute_screw(V3(T(0), T(0), T(2)), V3(T(1), T(0), T(0)));
  EXPECT_EQ(s, (V6() << T(0), T(-1), T(0), T(0), T(0), T(1)).finished());
  const rigid::SE3<T> turn = rigid::SE3<T>::exp(V6(s * (rigid::pi<T>() / 2)));
  EXPECT_LE((turn * V3(T(1), T(0), T(5)) - V3(T(1), T(0), T(5))).norm(), 8 * eps<T>());
  EXPECT_LE((turn * V3(T(2), T(0), T(0)) - V3(T(1), T(1), T(0))).norm(), 8 * eps<T>());
  EXPECT_EQ(rigid::prismatic_screw(V3(T(0), T(3), T(0))),
            (V6() << T(0), T(1), T(0), T(0), T(0), T(0)).finished());
  expect_invalid_argument([] { rigid::revolute_screw(V3::Zero(), V3::Zero()); },
                          {"rigid::revolute_screw", "axis is zero"});
  expect_invalid_argument(
      [] { rigid::prismatic_screw(V3(T(1), std::numeric_limits<T>::quiet_NaN(), T(0))); },
      {"rigid::prismatic_screw", "not finite"});
  // Non-finite screws, screw matrices without 6 rows and wrong joint counts.
  expect_invalid_argument(
      [] {
        rigid::ScrewChain<T>(
            std::vector<V6>{V6::Zero(),
                            (V6() << 0, 0, std::numeric_limits<T>::infinity(), 0, 0, 1).finished()},
            rigid::SE3<T>());
      },
      {"rigid::ScrewChain", "screw 1", "non-finite"});
  expect_invalid_argument(
      [] {
        rigid::ScrewChain<T>(Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(5, 2),
                             rigid::SE3<T>());
      },
      {"rigid::ScrewChain", "5x2", "expected 6 rows"});
  const rigid::ScrewChain<T> chain(
      std::vector<V6>{rigid::revolute_screw(V3(T(0), T(0), T(1)), V3::Zero()),
                      rigid::prismatic_screw(V3(T(1), T(0), T(0)))},
      rigid::SE3<T>());
  const Eigen::Matrix<T, 3, 1> three(T(0), T(0), T(0));
  expect_invalid_argument([&] { chain.forward(three); },
                          {"rigid::ScrewChain::forward", "got 3x1", "expected a vector of 2"});
  expect_invalid_argument([&] { chain.space_jacobian(Eigen::Matrix<T, 1, 1>(T(0))); },
                          {"space_jacobian", "got 1x1"});
  expect_invalid_argument([&] { chain.body_jacobian(Eigen::Matrix<T, Eigen::Dynamic, 1>()); },
                          {"body_jacobian", "got 0x1"});
  EXPECT_NO_THROW(chain.forward(Eigen::Matrix<T, 2, 1>(T(0.1), T(0.2))));
  // An empty chain is the identity; its Jacobians have no columns.
  const rigid::ScrewChain<T> none;
  EXPECT_EQ(none.forward(Eigen::Matrix<T, Eigen::Dynamic, 1>()).coeffs(), rigid::SE3<T>().coeffs());
  EXPECT_EQ(none.space_jacobian(Eigen::Matrix<T, Eigen::Dynamic, 1>()).cols(), 0);
}

}  // namespace
