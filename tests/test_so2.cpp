// Tests of rigid::SO2 (so2.hpp) beyond the generic Lie-group suite: the storage, closed forms
// of exp/log and the action, the half turn and tiny angles, the product's norm step, the
// embedding into SO3 and the validation of from_matrix. Expected values come from the
// mathematics, evaluated in long double (cosl, sinl, atan2l), never from the library.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rigid/rigid.hpp"
#include "test_util.hpp"

// Explicit instantiation: every non-template member compiles for every scalar and storage.
template class rigid::SO2<float>;
template class rigid::SO2<double>;
template class rigid::SO2<long double>;
template class rigid::SO2Base<rigid::SO2<double>>;
template class rigid::SO2MutableBase<rigid::SO2<double>>;
template class Eigen::Map<rigid::SO2<float>>;
template class Eigen::Map<rigid::SO2<double>>;
template class Eigen::Map<const rigid::SO2<float>>;
template class Eigen::Map<const rigid::SO2<double>>;

namespace {

using LD = long double;
using rigid_test::eps;
using rigid_test::expect_invalid_argument;
const LD kPi = 3.141592653589793238462643383279502884L;

template <class T>
class SO2Test : public ::testing::Test {};
struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    return sizeof(T) == sizeof(float) ? "float" : "double";
  }
};
TYPED_TEST_SUITE(SO2Test, rigid_test::Scalars, ScalarNames);

TYPED_TEST(SO2Test, StorageIsCosThenSinAndExpIsTheRotationMatrix) {
  using T = TypeParam;
  using G = rigid::SO2<T>;
  EXPECT_EQ(G().coeffs(), rigid::Vector2<T>(T(1), T(0)));
  EXPECT_EQ(G::num_parameters, 2);
  EXPECT_EQ(G::DoF, 1);
  static_assert(std::is_same_v<typename G::Tangent, T>, "the tangent is the angle itself");
  for (const T t : {T(0.3), T(-2.5), T(3.1), T(10), T(-1e-7)}) {
    const G r = G::exp(t);
    EXPECT_EQ(r.data()[0], std::cos(t));
    EXPECT_EQ(r.data()[1], std::sin(t));
    const rigid::Matrix2<T> m = r.matrix();
    EXPECT_EQ(m(0, 0), std::cos(t));
    EXPECT_EQ(m(0, 1), -std::sin(t));
    EXPECT_EQ(m(1, 0), std::sin(t));
    EXPECT_EQ(m(1, 1), std::cos(t));
    // exp(t).matrix() = expm(hat(t)), and hat/vee invert each other.
    EXPECT_EQ(G::vee(G::hat(t)), t);
    // The action is counter-clockwise: R (1, 0) = (cos t, sin t), R (0, 1) = (-sin t, cos t).
    const rigid::Vector2<T> ex = r * rigid::Vector2<T>(T(1), T(0));
    EXPECT_NEAR(double(ex(0)), double(cosl(LD(t))), 2 * double(eps<T>()));
    EXPECT_NEAR(double(ex(1)), double(sinl(LD(t))), 2 * double(eps<T>()));
  }
}

TYPED_TEST(SO2Test, LogIsAtan2InMinusPiToPi) {
  using T = TypeParam;
  using G = rigid::SO2<T>;
  auto g = rigid_test::make_rng(2201);
  std::uniform_real_distribution<double> u(-3.14159, 3.14159);
  for (int n = 0; n < 200; ++n) {
    const T t = T(u(g));
    const G r = G::exp(t);
    // The angle of the stored (c, s), in long double.
    const LD ref = atan2l(LD(r.data()[1]), LD(r.data()[0]));
    EXPECT_LE(std::abs(LD(r.log()) - ref), LD(eps<T>()) * (1 + std::abs(ref)));
  }
  // Wrapping: exp(t + 2 pi k) has the log t.
  EXPECT_NEAR(double(G::exp(T(0.5 + 4 * kPi)).log()), 0.5, 64 * double(eps<T>()));
}

TYPED_TEST(SO2Test, HalfTurnIsPlusPiWhateverTheSignOfZero) {
  using T = TypeParam;
  using G = rigid::SO2<T>;
  const T pi = rigid::pi<T>();
  EXPECT_EQ(G::from_unit_complex_unchecked(T(-1), T(0)).log(), pi);
  EXPECT_EQ(G::from_unit_complex_unchecked(T(-1), T(-0.0)).log(), pi);
  // A hair either side: pi - d and -(pi - d), d = |s| to first order (atan2 near the cut).
  const T d = T(1e-6);
  EXPECT_NEAR(double(G::from_unit_complex_unchecked(T(-1), d).log()), double(kPi - 1e-6),
              4 * double(eps<T>()));
  EXPECT_NEAR(double(G::from_unit_complex_unchecked(T(-1), -d).log()), -double(kPi - 1e-6),
              4 * double(eps<T>()));
  // exp(pi) logs to +pi; exp(-pi) is the same rotation (its stored sin t is -1.2e-16, a hair
  // past the cut) and logs to pi to rounding in magnitude.
  EXPECT_NEAR(std::abs(double(G::exp(pi).log())), double(kPi), 4 * double(eps<T>()));
  // The inverse of a half turn is the same half turn, logged to +pi.
  EXPECT_EQ(G::from_unit_complex_unchecked(T(-1), T(0)).inverse().log(), pi);
  // The distance to it is pi, from either side.
  EXPECT_EQ(rigid::distance(G(), G::from_unit_complex_unchecked(T(-1), T(0))), pi);
}

TYPED_TEST(SO2Test, TinyAnglesRoundTripExactly) {
  using T = TypeParam;
  using G = rigid::SO2<T>;
  for (const double t : {1e-300, 1e-200, 1e-40, 1e-30, 1e-20, 1e-10, 1e-5}) {
    const T tt = T(t);
    if (tt == T(0)) continue;  // float underflows
    // cos t = 1 and sin t = t for t^2 < eps, so atan2 gives back t to within its ulp.
    EXPECT_LE(std::abs(LD(G::exp(tt).log()) - LD(tt)), LD(eps<T>()) * std::abs(LD(tt))) << t;
    EXPECT_LE(std::abs(LD(G::exp(-tt).log()) + LD(tt)), LD(eps<T>()) * std::abs(LD(tt))) << t;
  }
}

TYPED_TEST(SO2Test, ProductsStayUnitOverLongChains) {
  using T = TypeParam;
  using G = rigid::SO2<T>;
  // One million products of a rotation by 0.1 rad: |z| stays within a few ulp of 1 (a plain
  // complex product drifts linearly), and the angle is 1e5 rad mod 2 pi to the accumulated
  // rounding of the products (about n eps).
  const G step = G::exp(T(0.1));
  G r;
  const int n = 1000000;
  for (int k = 0; k < n; ++k) r = r * step;
  const LD norm = std::sqrt(LD(r.data()[0]) * LD(r.data()[0]) + LD(r.data()[1]) * LD(r.data()[1]));
  EXPECT_LE(std::abs(norm - 1), 4 * LD(eps<T>()));
  // The step itself is stored rounded: the reference is n times its own angle.
  const LD t_step = atan2l(LD(step.data()[1]), LD(step.data()[0]));
  const LD expected = remainderl(n * t_step, 2 * kPi);
  EXPECT_LE(std::abs(LD(r.log()) - expected), LD(n) * 4 * LD(eps<T>()));
}

TYPED_TEST(SO2Test, ActJacobiansAndIdentities) {
  using T = TypeParam;
  using G = rigid::SO2<T>;
  const G r = G::exp(T(0.7));
  const rigid::Vector2<T> p(T(2), T(-1));
  Eigen::Matrix<T, 2, 1> jr;
  Eigen::Matrix<T, 2, 2> jp;
  const rigid::Vector2<T> q = r.act(p, jr, jp);
  // d/dd R exp(d) p = R hat(1) p: the rotated point turned a further quarter turn.
  EXPECT_EQ(jr(0), -q(1));
  EXPECT_EQ(jr(1), q(0));
  EXPECT_EQ(jp, r.matrix());
  // The inverse's matrix is the transpose; compose/between/lplus/lminus are exact in the angle
  // for an abelian group.
  EXPECT_LE((r.inverse().matrix() - r.matrix().transpose()).cwiseAbs().maxCoeff(), T(0));
  const G s = G::exp(T(-2.9));
  EXPECT_NEAR(double(s.minus(r)), double(remainderl(LD(-2.9) - LD(0.7), 2 * kPi)),
              8 * double(eps<T>()));
  EXPECT_NEAR(double(s.lminus(r)), double(s.minus(r)), 8 * double(eps<T>()));
  EXPECT_NEAR(double(rigid::distance(r, s)), double(std::abs(remainderl(-3.6L, 2 * kPi))),
              8 * double(eps<T>()));
  // interpolate runs along the shorter arc: from 0.7 to -2.9 that passes through pi.
  const G mid = rigid::interpolate(r, s, T(0.5));
  EXPECT_NEAR(double(mid.log()),
              double(remainderl(0.7L + 0.5L * remainderl(-3.6L, 2 * kPi), 2 * kPi)),
              8 * double(eps<T>()));
}

TYPED_TEST(SO2Test, ToSo3IsTheRotationAboutZ) {
  using T = TypeParam;
  using G = rigid::SO2<T>;
  for (const double t : {0.0, 0.4, -1.3, 2.0, 3.0, -3.1, 3.141592653589793}) {
    const G r = G::exp(T(t));
    const rigid::SO3<T> q = r.to_so3();
    rigid::Matrix3<T> expected = rigid::Matrix3<T>::Identity();
    expected.template topLeftCorner<2, 2>() = r.matrix();
    EXPECT_LE((q.matrix() - expected).cwiseAbs().maxCoeff(), 4 * eps<T>()) << t;
    EXPECT_GE(q.coeffs()[3], T(0)) << t;
  }
  // The half turn: (0, 0, 1, 0) exactly, with either zero.
  for (const T s : {T(0), T(-0.0)}) {
    const rigid::SO3<T> q = G::from_unit_complex_unchecked(T(-1), s).to_so3();
    EXPECT_EQ(q.coeffs(), rigid::Vector4<T>(T(0), T(0), T(1), T(0)));
  }
}

TYPED_TEST(SO2Test, FromMatrixValidatesAndNamesTheDefect) {
  using T = TypeParam;
  using G = rigid::SO2<T>;
  using M2 = rigid::Matrix2<T>;
  const G r = G::exp(T(1.2));
  EXPECT_LE(std::abs(G::from_matrix(r.matrix()).log() - r.log()), 2 * eps<T>());
  M2 nan = M2::Identity();
  nan(0, 1) = std::numeric_limits<T>::quiet_NaN();
  expect_invalid_argument([&] { G::from_matrix(nan); }, {"rigid::SO2::from_matrix", "non-finite"});
  M2 scaled = T(1.01) * M2::Identity();
  expect_invalid_argument([&] { G::from_matrix(scaled); },
                          {"rigid::SO2::from_matrix", "not orthonormal", "tolerance"});
  M2 reflection;
  reflection << T(1), T(0), T(0), T(-1);
  expect_invalid_argument([&] { G::from_matrix(reflection); }, {"det R", "reflection"});
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> big =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Identity(3, 3);
  expect_invalid_argument([&] { G::from_matrix(big); }, {"is 3x3", "expected a 2x2 matrix"});
  EXPECT_FALSE(G::try_from_matrix(big).has_value());
  EXPECT_FALSE(G::try_from_matrix(nan).has_value());
  EXPECT_FALSE(G::try_from_matrix(reflection).has_value());
  EXPECT_TRUE(G::try_from_matrix(r.matrix()).has_value());
  // Within the tolerance: the nearest rotation.
  M2 near_ok = r.matrix();
  near_ok(0, 0) += rigid::default_tolerance<T>() / 4;
  EXPECT_NO_THROW(G::from_matrix(near_ok));
  // from_complex normalises, and refuses zero and non-finite input.
  EXPECT_LE(std::abs(G::from_complex(T(3), T(4)).data()[0] - T(0.6)), eps<T>());
  expect_invalid_argument([&] { G::from_complex(T(0), T(0)); }, {"rigid::SO2::from_complex"});
  EXPECT_FALSE(G::try_from_complex(std::numeric_limits<T>::infinity(), T(1)).has_value());
  EXPECT_LE(std::abs(G::from_complex(T(1e-30), T(1e-30)).log() - rigid::pi<T>() / 4), eps<T>());
}

}  // namespace
