// Tests of rigid::Quaternion: the Hamilton algebra, exp/log, slerp, normalisation.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rigid/quaternion.hpp"
#include "rigid/so3.hpp"
#include "test_util.hpp"

template class rigid::Quaternion<float>;
template class rigid::Quaternion<double>;

namespace {

using rigid_test::eps;
using rigid_test::Ref;

template <class T>
class QuaternionTest : public ::testing::Test {};
TYPED_TEST_SUITE(QuaternionTest, rigid_test::Scalars);

template <class T>
rigid::Quaternion<T> random_quaternion(std::mt19937_64& g, double s = 1.0) {
  const auto v = rigid_test::random_vec<T, 4>(g, s);
  return rigid::Quaternion<T>::from_wxyz(v(0), v(1), v(2), v(3));
}

TYPED_TEST(QuaternionTest, HamiltonRules) {
  using T = TypeParam;
  using Q = rigid::Quaternion<T>;
  const Q one = Q::identity();
  const Q i = Q::from_wxyz(0, 1, 0, 0), j = Q::from_wxyz(0, 0, 1, 0), k = Q::from_wxyz(0, 0, 0, 1);
  const Q minus_one = Q::from_wxyz(-1, 0, 0, 0);
  EXPECT_EQ((i * i).wxyz(), minus_one.wxyz());
  EXPECT_EQ((j * j).wxyz(), minus_one.wxyz());
  EXPECT_EQ((k * k).wxyz(), minus_one.wxyz());
  EXPECT_EQ((i * j * k).wxyz(), minus_one.wxyz());
  EXPECT_EQ((i * j).wxyz(), k.wxyz());
  EXPECT_EQ((j * i).wxyz(), (-k).wxyz());
  EXPECT_EQ((one * i).wxyz(), i.wxyz());
}

TYPED_TEST(QuaternionTest, ProductFormulaAndAccessors) {
  using T = TypeParam;
  using Q = rigid::Quaternion<T>;
  auto g = rigid_test::make_rng();
  for (int n = 0; n < 100; ++n) {
    const Q p = random_quaternion<T>(g), q = random_quaternion<T>(g);
    // (p0, p)(q0, q) = (p0 q0 - p.q, p0 q + q0 p + p x q), in long double.
    const Ref p0 = p.w(), q0 = q.w();
    const auto pv = p.vec().template cast<Ref>().eval(), qv = q.vec().template cast<Ref>().eval();
    const Ref w = p0 * q0 - pv.dot(qv);
    const Eigen::Matrix<Ref, 3, 1> v = p0 * qv + q0 * pv + pv.cross(qv);
    const Q pq = p * q;
    EXPECT_LE(std::abs(Ref(pq.w()) - w), 8 * eps<T>());
    EXPECT_LE(rigid_test::max_abs_diff(pq.vec(), v), 8 * eps<T>());
    // Norm is multiplicative; conjugation reverses products.
    EXPECT_NEAR(pq.norm(), p.norm() * q.norm(), 8 * eps<T>());
    EXPECT_TRUE((pq.conjugate()).is_approx(q.conjugate() * p.conjugate(), 8 * eps<T>()));
  }
  const Q q = Q::from_wxyz(1, 2, 3, 4);
  EXPECT_EQ(q.xyzw(), (rigid::Vector4<T>(2, 3, 4, 1)));
  EXPECT_EQ(q.wxyz(), (rigid::Vector4<T>(1, 2, 3, 4)));
  EXPECT_EQ(Q::from_xyzw(2, 3, 4, 1).wxyz(), q.wxyz());
  EXPECT_EQ(q.data()[3], T(1));  // memory order x y z w, as Eigen
  EXPECT_EQ(Q::pure(rigid::Vector3<T>(5, 6, 7)).wxyz(), (rigid::Vector4<T>(0, 5, 6, 7)));
  EXPECT_EQ(q.dot(Q::from_wxyz(1, 1, 1, 1)), T(10));
  EXPECT_EQ(q.squared_norm(), T(30));
  EXPECT_EQ((q + q).wxyz(), (q * T(2)).wxyz());
  EXPECT_EQ((q - q).wxyz(), rigid::Vector4<T>::Zero());
  EXPECT_EQ((T(2) * q / T(2)).wxyz(), q.wxyz());
  // Eigen's quaternion holds the same coefficients (same Hamilton convention).
  const Eigen::Quaternion<T> e = q.to_eigen();
  EXPECT_EQ(e.w(), T(1));
  EXPECT_EQ(e.x(), T(2));
  EXPECT_EQ(Q::from_eigen(e).wxyz(), q.wxyz());
}

TYPED_TEST(QuaternionTest, InverseAndNormalized) {
  using T = TypeParam;
  using Q = rigid::Quaternion<T>;
  auto g = rigid_test::make_rng(7);
  for (int n = 0; n < 100; ++n) {
    const Q q = random_quaternion<T>(g, 3.0);
    EXPECT_TRUE((q * q.inverse()).is_approx(Q::identity(), 16 * eps<T>()));
    EXPECT_NEAR(q.normalized().norm(), T(1), 2 * eps<T>());
  }
  EXPECT_THROW(Q::real(0).inverse(), std::domain_error);
  EXPECT_THROW(Q::real(0).normalized(), std::domain_error);
  EXPECT_THROW(Q::from_wxyz(std::numeric_limits<T>::quiet_NaN(), 0, 0, 1).normalized(),
               std::domain_error);
  EXPECT_THROW(Q::from_wxyz(std::numeric_limits<T>::infinity(), 0, 0, 1).inverse(),
               std::domain_error);
}

TYPED_TEST(QuaternionTest, NormalisationDoesNotOverflowOrUnderflow) {
  using T = TypeParam;
  using Q = rigid::Quaternion<T>;
  // Components whose squares overflow (huge) or underflow (tiny) in T.
  const T huge = std::numeric_limits<T>::max() / T(8);
  const T tiny = std::numeric_limits<T>::min() * T(4);
  for (T s : {huge, tiny, std::numeric_limits<T>::denorm_min() * T(16)}) {
    const Q q = Q::from_wxyz(s, T(2) * s, T(2) * s, T(4) * s);  // norm 5 s
    const Q u = q.normalized();
    EXPECT_NEAR(u.w(), T(0.2), 4 * eps<T>()) << "scale " << s;
    EXPECT_NEAR(u.z(), T(0.8), 4 * eps<T>()) << "scale " << s;
    const auto r = rigid::SO3<T>::from_quaternion(q);
    EXPECT_NEAR(r.coeffs().norm(), T(1), 4 * eps<T>()) << "scale " << s;
  }
  const Q big = Q::from_wxyz(huge, 0, 0, huge);
  EXPECT_NEAR(big.norm() / huge, std::sqrt(T(2)), 2 * eps<T>());
  EXPECT_NEAR((big.inverse() * big).w(), T(1), 8 * eps<T>());
}

TYPED_TEST(QuaternionTest, ExpLog) {
  using T = TypeParam;
  using Q = rigid::Quaternion<T>;
  auto g = rigid_test::make_rng(11);
  for (int n = 0; n < 200; ++n) {
    const Q q = random_quaternion<T>(g, 2.0);
    // exp(log q) = q for every non-zero q.
    EXPECT_TRUE(q.log().exp().is_approx(q, 32 * eps<T>())) << q;
    // log(exp p) = p when |vec p| < pi (the principal branch).
    Q p = random_quaternion<T>(g, 1.5);
    EXPECT_TRUE(p.exp().log().is_approx(p, 32 * eps<T>())) << p;
  }
  // exp of a pure quaternion (0, u t/2) is the rotation quaternion (cos t/2, sin t/2 u).
  const rigid::Vector3<T> u = rigid::Vector3<T>(1, 2, 2) / T(3);
  const T t = T(0.7);
  const Q e = Q::pure(u * (t / T(2))).exp();
  EXPECT_NEAR(e.w(), std::cos(t / 2), 2 * eps<T>());
  EXPECT_LE(rigid_test::max_abs_diff(e.vec(), u * std::sin(t / 2)), 2 * eps<T>());
  // exp of a real quaternion is e^w; log of a negative real has imaginary part pi.
  EXPECT_NEAR(Q::real(1).exp().w(), std::exp(T(1)), 2 * eps<T>() * std::exp(T(1)));
  const Q l = Q::real(-2).log();
  EXPECT_NEAR(l.w(), std::log(T(2)), 2 * eps<T>());
  EXPECT_NEAR(l.vec().norm(), rigid::pi<T>(), 2 * eps<T>());
  EXPECT_THROW(Q::real(0).log(), std::domain_error);
  // Tiny imaginary parts (whose squares underflow) keep full relative accuracy.
  const Q small = Q::from_wxyz(1, T(1e-30), T(-2e-30), 0);
  EXPECT_NEAR(small.log().x() / T(1e-30), T(1), 2 * eps<T>());
  EXPECT_NEAR(Q::pure(rigid::Vector3<T>(T(1e-30), 0, 0)).exp().x() / T(1e-30), T(1), 2 * eps<T>());
}

TYPED_TEST(QuaternionTest, CanonicalAndRotate) {
  using T = TypeParam;
  using Q = rigid::Quaternion<T>;
  EXPECT_EQ(Q::from_wxyz(-1, 2, 3, 4).canonical().wxyz(), (rigid::Vector4<T>(1, -2, -3, -4)));
  EXPECT_EQ(Q::from_wxyz(1, 2, 3, 4).canonical().wxyz(), (rigid::Vector4<T>(1, 2, 3, 4)));
  auto g = rigid_test::make_rng(3);
  for (int n = 0; n < 100; ++n) {
    const Q q = random_quaternion<T>(g).normalized();
    const rigid::Vector3<T> v = rigid_test::random_vec<T, 3>(g);
    // q v q* as a full quaternion product, in long double.
    const Q qv = q * Q::pure(v) * q.conjugate();
    EXPECT_LE(rigid_test::max_abs_diff(q.rotate(v), qv.vec()), 16 * eps<T>());
    EXPECT_NEAR(qv.w(), T(0), 16 * eps<T>());
    // Same as Eigen's rotation (same convention, active).
    EXPECT_LE(rigid_test::max_abs_diff(q.rotate(v), q.to_eigen() * v), 16 * eps<T>());
  }
  // Rotating x by a quarter turn about z gives y (active rotation).
  const T h = std::sqrt(T(0.5));
  const rigid::Vector3<T> y = Q::from_wxyz(h, 0, 0, h).rotate(rigid::Vector3<T>::UnitX());
  EXPECT_LE(rigid_test::max_abs_diff(y, rigid::Vector3<T>::UnitY()), 2 * eps<T>());
}

TYPED_TEST(QuaternionTest, Slerp) {
  using T = TypeParam;
  using Q = rigid::Quaternion<T>;
  const rigid::Vector3<T> u = rigid::Vector3<T>(2, -1, 2) / T(3);
  auto rot = [&](T angle) {
    return Q::from_wxyz(std::cos(angle / 2), std::sin(angle / 2) * u(0), std::sin(angle / 2) * u(1),
                        std::sin(angle / 2) * u(2));
  };
  const Q a = rot(T(0.2)), b = rot(T(1.4));
  EXPECT_TRUE(slerp(a, b, T(0)).is_approx(a, 4 * eps<T>()));
  EXPECT_TRUE(slerp(a, b, T(1)).is_approx(b, 4 * eps<T>()));
  // Same axis: slerp moves the angle linearly.
  EXPECT_TRUE(slerp(a, b, T(0.5)).is_approx(rot(T(0.8)), 8 * eps<T>()));
  EXPECT_TRUE(slerp(a, b, T(0.25)).is_approx(rot(T(0.5)), 8 * eps<T>()));
  // Shorter arc: -b is the same rotation, the path must not change.
  EXPECT_TRUE(slerp(a, -b, T(0.5)).is_approx(rot(T(0.8)), 8 * eps<T>()));
  // From angle 0.2 to angle 6.0 (= -0.283 the short way): midpoint at -0.0416.
  const Q c = rot(T(6.0));
  const Q mid = slerp(a, c, T(0.5));
  EXPECT_TRUE(
      mid.canonical().is_approx(rot(T(0.1) + T(3.0) - rigid::pi<T>()).canonical(), 16 * eps<T>()));
  // Stable when a ~ b: no 0/0, exact interpolation of a tiny arc.
  const Q d = rot(T(0.2) + T(1e-6));
  const Q m = slerp(a, d, T(0.5));
  EXPECT_TRUE(m.is_approx(rot(T(0.2) + T(0.5e-6)), 8 * eps<T>()));
  EXPECT_TRUE(slerp(a, a, T(0.3)).is_approx(a, 2 * eps<T>()));
}

TYPED_TEST(QuaternionTest, PrintsLabelledComponents) {
  using Q = rigid::Quaternion<TypeParam>;
  std::ostringstream os;
  os << Q::from_wxyz(1, 2, 3, 4);
  EXPECT_EQ(os.str(), "Quaternion(w: 1, x: 2, y: 3, z: 4)");
}

TYPED_TEST(QuaternionTest, CanonicalPicksOneRepresentativeOfEveryHalfTurn) {
  using T = TypeParam;
  using Q = rigid::Quaternion<T>;
  using V4 = rigid::Vector4<T>;
  // At w = 0 (a half turn) q and -q both have w >= 0; the rule of SciPy's
  // as_quat(canonical=True) makes the first non-zero of x, y, z positive.
  const V4 cases[] = {V4(0, 1, 0, 0),
                      V4(0, 0, 1, 0),
                      V4(0, 0, 0, 1),
                      V4(0, T(0.6), T(-0.8), 0),
                      V4(0, 0, T(0.6), T(-0.8)),
                      V4(0, T(1e-30), 0, -1)};
  for (const V4& wxyz : cases) {
    const Q q = Q::from_wxyz(wxyz(0), wxyz(1), wxyz(2), wxyz(3));
    for (const Q& p : {q, Q(-q), Q::from_wxyz(-T(0), -wxyz(1), -wxyz(2), -wxyz(3))}) {
      EXPECT_EQ(p.canonical().wxyz(), wxyz) << p;
      // The same representative as SO3's log and axis_angle use.
      const auto r = rigid::SO3<T>::from_quaternion_unchecked(p);
      EXPECT_LE(
          rigid_test::max_abs_diff(r.log(), (rigid::pi<T>() * wxyz.template tail<3>()).eval()),
          8 * eps<T>())
          << p;
    }
  }
  // w != 0 keeps deciding alone, also with a negative first vector component.
  EXPECT_EQ(Q::from_wxyz(T(-1e-30), -1, 0, 0).canonical().wxyz(), V4(T(1e-30), 1, 0, 0));
  EXPECT_EQ(Q::from_wxyz(T(1e-30), -1, 0, 0).canonical().wxyz(), V4(T(1e-30), -1, 0, 0));
}

}  // namespace
