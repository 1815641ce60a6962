// Tests of rigid::SO3: group axioms, exp/log, the lecture notes' rules, Jacobians,
// accuracy against a long double reference, Maps, factories and their errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rigid/so3.hpp"
#include "test_util.hpp"

template class rigid::SO3<float>;
template class rigid::SO3<double>;
template class rigid::SO3<long double>;
template class Eigen::Map<rigid::SO3<double>>;
template class Eigen::Map<const rigid::SO3<double>>;
template class Eigen::Map<rigid::SO3<float>>;
template class Eigen::Map<const rigid::SO3<float>>;

namespace {

using rigid_test::eps;
using rigid_test::Ref;

template <class T>
class SO3Test : public ::testing::Test {};
TYPED_TEST_SUITE(SO3Test, rigid_test::Scalars);

template <class T>
using V3 = rigid::Vector3<T>;
template <class T>
using M3 = rigid::Matrix3<T>;

/// Rodrigues' formula evaluated directly in long double: the independent reference of exp.
template <class T>
M3<Ref> rodrigues_ref(const V3<T>& w) {
  const V3<Ref> wr = w.template cast<Ref>();
  const Ref t = wr.norm();
  const M3<Ref> k = rigid::hat(wr);
  if (t == 0) return M3<Ref>::Identity();
  return M3<Ref>::Identity() + (std::sin(t) / t) * k + ((1 - std::cos(t)) / (t * t)) * (k * k);
}

template <class T>
bool is_rotation(const M3<T>& r, T tol) {
  return (r.transpose() * r - M3<T>::Identity()).cwiseAbs().maxCoeff() <= tol &&
         std::abs(r.determinant() - T(1)) <= tol;
}

TYPED_TEST(SO3Test, HatVee) {
  using T = TypeParam;
  auto g = rigid_test::make_rng();
  for (int n = 0; n < 50; ++n) {
    const V3<T> a = rigid_test::random_vec<T, 3>(g), b = rigid_test::random_vec<T, 3>(g);
    EXPECT_LE(rigid_test::max_abs_diff(rigid::hat(a) * b, a.cross(b)), 4 * eps<T>());
    EXPECT_EQ(rigid::vee(rigid::hat(a)), a);
    EXPECT_EQ(rigid::hat(a).transpose(), -rigid::hat(a));
    // vee takes the skew-symmetric part: a symmetric addition is ignored.
    const M3<T> s = M3<T>::Random() + M3<T>::Random().transpose();
    const M3<T> sym = s + s.transpose();
    EXPECT_LE(rigid_test::max_abs_diff(rigid::vee(rigid::hat(a) + sym), a), 8 * eps<T>());
    // [a, b] = vee(hat a hat b - hat b hat a) = a x b.
    const M3<T> br = rigid::hat(a) * rigid::hat(b) - rigid::hat(b) * rigid::hat(a);
    EXPECT_LE(rigid_test::max_abs_diff(rigid::lie_bracket(a, b), rigid::vee(br)), 8 * eps<T>());
  }
  M3<T> expected;
  expected << 0, -3, 2, 3, 0, -1, -2, 1, 0;
  EXPECT_EQ(rigid::hat(V3<T>(1, 2, 3)), expected);
}

TYPED_TEST(SO3Test, GroupAxioms) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(2);
  const T tol = 16 * eps<T>();
  for (int n = 0; n < 100; ++n) {
    const R a = R::random(g), b = R::random(g), c = R::random(g);
    EXPECT_TRUE(is_rotation<T>((a * b).matrix(), tol));
    EXPECT_TRUE(((a * b) * c).is_approx(a * (b * c), tol));
    EXPECT_TRUE((a * a.inverse()).is_approx(R::identity(), tol));
    EXPECT_TRUE((a.inverse() * a).is_approx(R(), tol));
    EXPECT_TRUE((a * R::identity()).is_approx(a, tol));
    // The matrix of a product is the product of the matrices, and R^-1 = R^T.
    EXPECT_LE(rigid_test::max_abs_diff((a * b).matrix(), a.matrix() * b.matrix()), tol);
    EXPECT_LE(rigid_test::max_abs_diff(a.inverse().matrix(), a.matrix().transpose()), tol);
    // Rotating a vector is the matrix product.
    const V3<T> p = rigid_test::random_vec<T, 3>(g);
    EXPECT_LE(rigid_test::max_abs_diff(a * p, a.matrix() * p), tol);
    R d = a;
    d *= b;
    EXPECT_EQ(d.coeffs(), (a * b).coeffs());
  }
}

TYPED_TEST(SO3Test, ElementaryRotationsMatchTheNotes) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  for (T t : {T(-2.5), T(-0.3), T(0), T(0.7), T(3.0)}) {
    const T c = std::cos(t), s = std::sin(t);
    M3<T> rx, ry, rz;
    rx << 1, 0, 0, 0, c, -s, 0, s, c;
    ry << c, 0, s, 0, 1, 0, -s, 0, c;
    rz << c, -s, 0, s, c, 0, 0, 0, 1;
    EXPECT_LE(rigid_test::max_abs_diff(R::rot_x(t).matrix(), rx), 4 * eps<T>());
    EXPECT_LE(rigid_test::max_abs_diff(R::rot_y(t).matrix(), ry), 4 * eps<T>());
    EXPECT_LE(rigid_test::max_abs_diff(R::rot_z(t).matrix(), rz), 4 * eps<T>());
    // Each is the exponential of t times its axis.
    EXPECT_TRUE(R::rot_y(t).is_approx(R::exp(V3<T>(0, t, 0)), 4 * eps<T>()));
  }
}

TYPED_TEST(SO3Test, WorkedDisplacementExample) {
  using T = TypeParam;
  // The notes: R = Rot(x, pi/4), d = (1, -3, 1): R (1, 2, 1) + d = (2, -2.29289, 3.12132).
  const auto r = rigid::SO3<T>::rot_x(rigid::pi<T>() / 4);
  const V3<T> q = r * V3<T>(1, 2, 1) + V3<T>(1, -3, 1);
  const T h = std::sqrt(T(2)) / 2;
  EXPECT_NEAR(q.x(), T(2), 4 * eps<T>());
  EXPECT_NEAR(q.y(), h - T(3), 8 * eps<T>());
  EXPECT_NEAR(q.z(), T(3) * h + T(1), 8 * eps<T>());
  EXPECT_NEAR(q.y(), T(-2.29289), T(1e-5));
  EXPECT_NEAR(q.z(), T(3.12132), T(1e-5));
  // And back: R^T (q - d) = (1, 2, 1).
  const V3<T> p = r.inverse() * (q - V3<T>(1, -3, 1));
  EXPECT_LE(rigid_test::max_abs_diff(p, V3<T>(1, 2, 1)), 8 * eps<T>());
}

TYPED_TEST(SO3Test, ExpLogRoundTrip) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(5);
  for (int n = 0; n < 200; ++n) {
    const R r = R::random(g);
    EXPECT_TRUE(R::exp(r.log()).is_approx(r, 8 * eps<T>()));
    EXPECT_LE(r.log().norm(), rigid::pi<T>() * (1 + eps<T>()));
    const V3<T> w =
        rigid_test::random_unit<T>(g) * T(std::uniform_real_distribution<double>(0.0, 3.1)(g));
    EXPECT_LE(rigid_test::rel_err(R::exp(w).log(), w), 4 * eps<T>());
    // exp is Rodrigues' formula.
    EXPECT_LE(rigid_test::max_abs_diff(R::exp(w).matrix(), rodrigues_ref(w)), 8 * eps<T>());
  }
  // exp of a vector longer than pi wraps to the principal logarithm.
  const V3<T> u = V3<T>(0, T(0.6), T(0.8));
  const V3<T> l = R::exp(u * T(4)).log();
  EXPECT_LE(rigid_test::max_abs_diff(l, -u * (2 * rigid::pi<T>() - T(4))), 16 * eps<T>());
}

TYPED_TEST(SO3Test, AdjointIdentities) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(8);
  for (int n = 0; n < 50; ++n) {
    const R r = R::random(g);
    const V3<T> w = rigid_test::random_vec<T, 3>(g);
    const M3<T> m = r.matrix();
    // R hat(w) R^T = hat(R w), and R exp(w) R^-1 = exp(Ad_R w).
    EXPECT_LE(rigid_test::max_abs_diff(m * rigid::hat(w) * m.transpose(), rigid::hat(V3<T>(r * w))),
              16 * eps<T>());
    EXPECT_TRUE((r * R::exp(w) * r.inverse()).is_approx(R::exp(r.adjoint() * w), 32 * eps<T>()));
    EXPECT_EQ(r.adjoint(), m);
  }
}

TYPED_TEST(SO3Test, AngleAxisRulesOfTheNotes) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(9);
  for (int n = 0; n < 100; ++n) {
    const R r = R::random(g);
    const M3<T> m = r.matrix();
    const auto aa = r.axis_angle();
    // cos(angle) = (tr R - 1)/2 and hat(u) = (R - R^T)/(2 sin angle), away from 0 and pi.
    EXPECT_NEAR(std::cos(aa.angle), (m.trace() - 1) / 2, 16 * eps<T>());
    if (std::sin(aa.angle) > T(0.1)) {
      EXPECT_LE(rigid_test::max_abs_diff(rigid::hat(aa.axis),
                                         (m - m.transpose()) / (2 * std::sin(aa.angle))),
                64 * eps<T>());
    }
    EXPECT_NEAR(aa.axis.norm(), T(1), 4 * eps<T>());
    EXPECT_NEAR(aa.angle, r.angle(), 4 * eps<T>());
    EXPECT_TRUE(R::from_axis_angle(aa.axis, aa.angle).is_approx(r, 8 * eps<T>()));
  }
  // At angle 0 any axis is a solution; ours is x. At pi, u and -u are; ours has its first
  // non-zero component positive, whichever quaternion sign is stored.
  EXPECT_EQ(R::identity().axis_angle().axis, V3<T>::UnitX());
  EXPECT_EQ(R::identity().axis_angle().angle, T(0));
  EXPECT_EQ(R::identity().log(), V3<T>::Zero());
  const V3<T> u = V3<T>(-2, 1, 2) / T(3);
  const R half = R::from_quaternion(rigid::Quaternion<T>::from_wxyz(0, u(0), u(1), u(2)));
  const R half_neg = R::from_quaternion(rigid::Quaternion<T>::from_wxyz(0, -u(0), -u(1), -u(2)));
  EXPECT_LE(rigid_test::max_abs_diff(half.axis_angle().axis, V3<T>(-u)), 2 * eps<T>());
  EXPECT_LE(rigid_test::max_abs_diff(half_neg.axis_angle().axis, V3<T>(-u)), 2 * eps<T>());
  EXPECT_EQ(half.log(), half_neg.log());
  EXPECT_NEAR(half.log().norm(), rigid::pi<T>(), 4 * eps<T>());
  EXPECT_TRUE(R::exp(half.log()).is_approx(R::exp(-half.log()), 8 * eps<T>()));
  const R half_y = R::from_quaternion(rigid::Quaternion<T>::from_wxyz(0, 0, -1, 0));
  EXPECT_EQ(half_y.axis_angle().axis, V3<T>::UnitY());
}

TYPED_TEST(SO3Test, DistanceAndInterpolation) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(10);
  for (int n = 0; n < 100; ++n) {
    const R a = R::random(g), b = R::random(g);
    const T d = rigid::distance(a, b);
    // distance = arccos((tr(R2 R1^T) - 1)/2), the notes' formula, where arccos is well
    // conditioned (away from 0 and pi).
    const T c = ((b.matrix() * a.matrix().transpose()).trace() - 1) / 2;
    if (std::abs(c) < T(0.9)) {
      EXPECT_NEAR(d, std::acos(c), 64 * eps<T>());
    }
    EXPECT_NEAR(d, (a.inverse() * b).log().norm(), 8 * eps<T>());
    EXPECT_NEAR(rigid::distance(b, a), d, 8 * eps<T>());
    // interpolate: endpoints, and the geodesic midpoint halves the distance.
    EXPECT_TRUE(rigid::interpolate(a, b, T(0)).is_approx(a, 8 * eps<T>()));
    EXPECT_TRUE(rigid::interpolate(a, b, T(1)).is_approx(b, 32 * eps<T>()));
    const R m = rigid::interpolate(a, b, T(0.5));
    EXPECT_NEAR(rigid::distance(a, m), d / 2, 32 * eps<T>());
    EXPECT_NEAR(rigid::distance(m, b), d / 2, 32 * eps<T>());
    // It agrees with the quaternion slerp.
    const R s = R::from_quaternion(slerp(a.quaternion(), b.quaternion(), T(0.3)));
    EXPECT_TRUE(rigid::interpolate(a, b, T(0.3)).is_approx(s, 32 * eps<T>()));
  }
}

TYPED_TEST(SO3Test, JacobiansAgainstNumericalDifferentiation) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  using RR = rigid::SO3<Ref>;
  auto g = rigid_test::make_rng(12);
  std::vector<V3<T>> points;
  for (T t : {T(0), T(1e-10), T(1e-6), T(1e-3), T(0.5), T(1), T(2), T(3), T(3.14)})
    points.push_back(rigid_test::random_unit<T>(g) * t);
  for (int n = 0; n < 20; ++n) points.push_back(rigid_test::random_vec<T, 3>(g, 1.8));
  const Ref h = rigid_test::ref_step();
  // The reference derivative is taken in long double (error ~ eps_ld^(2/3) = 2e-13, so 1e-11
  // covers it 50 times), and the analytic Jacobians are held to their own rounding on top:
  // 64 eps of T relative to |J| ~ 1.
  const T tol = 64 * eps<T>() + T(1e-11);
  for (const V3<T>& w : points) {
    const V3<Ref> wr = w.template cast<Ref>();
    const RR x = RR::exp(wr);
    // J_r: exp(w + d) = exp(w) exp(J_r d);  J_l: exp(w + d) = exp(J_l d) exp(w).
    const auto jr_num = rigid_test::numeric_jacobian<3, 3>(
        [&](const V3<Ref>& v) { return V3<Ref>((x.inverse() * RR::exp(v)).log()); }, wr, h);
    const auto jl_num = rigid_test::numeric_jacobian<3, 3>(
        [&](const V3<Ref>& v) { return V3<Ref>((RR::exp(v) * x.inverse()).log()); }, wr, h);
    const M3<T> jr = R::right_jacobian(w), jl = R::left_jacobian(w);
    EXPECT_LE(rigid_test::max_abs_diff(jr, jr_num), tol) << "|w| = " << w.norm();
    EXPECT_LE(rigid_test::max_abs_diff(jl, jl_num), tol) << "|w| = " << w.norm();
    // Inverses and identities: J_r J_r^-1 = I, J_l = R J_r (= Ad J_r), J_l(w) = J_r(-w).
    EXPECT_LE(rigid_test::max_abs_diff(jr * R::right_jacobian_inverse(w), M3<T>::Identity()),
              64 * eps<T>());
    EXPECT_LE(rigid_test::max_abs_diff(jl * R::left_jacobian_inverse(w), M3<T>::Identity()),
              64 * eps<T>());
    EXPECT_LE(rigid_test::max_abs_diff(jl, R::exp(w).matrix() * jr), 32 * eps<T>());
    EXPECT_LE(rigid_test::max_abs_diff(jl, R::right_jacobian(V3<T>(-w))), 0);
  }
  // Finite at exactly 0 and pi, where closed forms divide by sin.
  const V3<T> at_pi = V3<T>(0, 0, rigid::pi<T>());
  EXPECT_TRUE(R::left_jacobian_inverse(at_pi).allFinite());
  EXPECT_TRUE(R::right_jacobian(at_pi).allFinite());
  EXPECT_EQ(R::left_jacobian(V3<T>::Zero()), M3<T>::Identity());
  EXPECT_EQ(R::left_jacobian_inverse(V3<T>::Zero()), M3<T>::Identity());
}

// Accuracy against long double, over |w| from 0 through tiny and moderate to pi, random axes.
TYPED_TEST(SO3Test, AccuracyAgainstLongDouble) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  using RR = rigid::SO3<Ref>;
  const Ref pi_ref = 3.141592653589793238462643383279502884L;
  std::vector<Ref> mags = {
      0, 1e-300L, 1e-20L,         1e-10L,         1e-8L,          1e-5L,           1e-3L, 0.1L,
      1, 3,       pi_ref - 1e-3L, pi_ref - 1e-6L, pi_ref - 1e-9L, pi_ref - 1e-12L, pi_ref};
  auto g = rigid_test::make_rng(13);
  Ref worst_log = 0, worst_matrix_log = 0, worst_exp = 0;
  for (Ref mag : mags) {
    for (int n = 0; n < 40; ++n) {
      const V3<T> w = (rigid_test::random_unit<Ref>(g) * mag).template cast<T>();
      if (mag != 0 && w.norm() == 0) continue;  // 1e-300 underflows in float
      const Ref wn = w.template cast<Ref>().norm();
      const R x = R::exp(w);
      // log(exp(w)) against w itself; at |w| >= pi the sign of the axis is free.
      const V3<T> l = x.log();
      Ref e = rigid_test::rel_err(l, w);
      if (wn > pi_ref - 1e-6L) e = std::min(e, rigid_test::rel_err(V3<T>(-l), w));
      worst_log = std::max(worst_log, e);
      EXPECT_LE(e, 4 * eps<T>()) << "log(exp(w)), |w| = " << double(mag);
      // exp(w).matrix() against Rodrigues' formula in long double.
      const Ref em = rigid_test::max_abs_diff(x.matrix(), rodrigues_ref(w));
      worst_exp = std::max(worst_exp, em);
      EXPECT_LE(em, 8 * eps<T>()) << "exp(w).matrix(), |w| = " << double(mag);
      // from_matrix(R).log() against the long double log of the same (rounded) matrix.
      const M3<T> m = x.matrix();
      RR ref = RR::from_matrix_unchecked(m.template cast<Ref>());
      ref.normalize();
      const V3<Ref> lref = ref.log();
      const V3<T> lm = R::from_matrix(m).log();
      Ref em2 = rigid_test::rel_err(lm, lref);
      if (wn > pi_ref - 1e-6L) em2 = std::min(em2, rigid_test::rel_err(V3<T>(-lm), lref));
      worst_matrix_log = std::max(worst_matrix_log, em2);
      EXPECT_LE(em2, 4 * eps<T>()) << "from_matrix(R).log(), |w| = " << double(mag);
    }
  }
  this->RecordProperty("worst_log_rel_err_in_eps", std::to_string(double(worst_log / eps<T>())));
  this->RecordProperty("worst_matrix_log_rel_err_in_eps",
                       std::to_string(double(worst_matrix_log / eps<T>())));
  this->RecordProperty("worst_exp_matrix_abs_err_in_eps",
                       std::to_string(double(worst_exp / eps<T>())));
}

TYPED_TEST(SO3Test, FromTwoVectors) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(14);
  for (int n = 0; n < 100; ++n) {
    const V3<T> a = rigid_test::random_vec<T, 3>(g, 5), b = rigid_test::random_vec<T, 3>(g, 5);
    const R r = R::from_two_vectors(a, b);
    EXPECT_LE(rigid_test::max_abs_diff(r * a.normalized(), b.normalized()), 32 * eps<T>());
    // Minimal: the axis is perpendicular to both, the angle is the angle between them.
    const auto aa = r.axis_angle();
    EXPECT_NEAR(aa.angle, std::atan2(a.cross(b).norm(), a.dot(b)), 32 * eps<T>());
    EXPECT_NEAR(aa.axis.dot(a.normalized()), T(0), 32 * eps<T>());
  }
  // Parallel gives the identity; antiparallel gives a half turn about a perpendicular axis.
  const V3<T> a(1, 2, 3);
  EXPECT_TRUE(R::from_two_vectors(a, T(2) * a).is_approx(R::identity(), 4 * eps<T>()));
  for (const V3<T>& v : {V3<T>(1, 2, 3), V3<T>(0, 0, 1), V3<T>(-1, 0, 0), V3<T>(0, 1, T(1e-9))}) {
    const R r = R::from_two_vectors(v, V3<T>(-v));
    EXPECT_LE(rigid_test::max_abs_diff(r * v.normalized(), V3<T>(-v.normalized())), 8 * eps<T>());
    EXPECT_NEAR(r.angle(), rigid::pi<T>(), 8 * eps<T>());
  }
  rigid_test::expect_throws_with<std::invalid_argument>(
      [] { R::from_two_vectors(V3<T>::Zero(), V3<T>::UnitX()); }, "zero");
}

TYPED_TEST(SO3Test, RandomIsUniform) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(15);
  const int n = 20000;
  std::vector<double> angles;
  M3<double> mean = M3<double>::Zero();
  for (int i = 0; i < n; ++i) {
    const R r = R::random(g);
    angles.push_back(double(r.angle()));
    mean += r.matrix().template cast<double>() / n;
  }
  // Haar measure: the angle has CDF (t - sin t)/pi on [0, pi]. Kolmogorov-Smirnov at
  // alpha = 0.001: D < 1.95/sqrt(n). A uniform draw of Euler angles or of axis and angle
  // would fail this.
  std::sort(angles.begin(), angles.end());
  double dmax = 0;
  for (int i = 0; i < n; ++i) {
    const double a = angles[std::size_t(i)];
    const double f = (a - std::sin(a)) / rigid::pi<double>();
    dmax = std::max({dmax, std::abs(f - double(i) / n), std::abs(f - double(i + 1) / n)});
  }
  EXPECT_LT(dmax, 1.95 / std::sqrt(double(n)));
  // E[R] = 0 under the Haar measure; each entry has standard deviation 1/sqrt(3): 5 sigma.
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 5.0 / std::sqrt(3.0 * n));
}

TYPED_TEST(SO3Test, CompositionDrift) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(16);
  std::vector<R> pool;
  for (int i = 0; i < 64; ++i) pool.push_back(R::random(g));
  const int n = 1000000;
  R acc;
  T worst = 0;
  for (int i = 0; i < n; ++i) {
    acc *= pool[std::size_t((i * 37 + i / 64) % 64)];
    worst = std::max(worst, std::abs(acc.coeffs().norm() - T(1)));
  }
  // Each product's Newton step maps |q| = 1 + d to 1 + O(d^2), so rounding errors do not
  // accumulate: the bound is a constant, not a function of n. (A plain product chain over
  // this pool drifts by ~1e5 eps in float and ~2e5 eps in double: the pool's own norm
  // errors add up linearly.)
  EXPECT_LE(worst, 4 * eps<T>());
  this->RecordProperty("drift_in_eps", std::to_string(double(worst / eps<T>())));
  // normalize() repairs a quaternion written through data() with a wrong norm.
  acc.data()[3] *= T(1.5);
  acc.normalize();
  EXPECT_LE(std::abs(acc.coeffs().norm() - T(1)), 2 * eps<T>());
}

// The product's Newton factor is written 1.5 - 0.5 n2 (one multiply-add) and documented as
// (3 - n2)/2: halving is exact, so both round the same real number once. Every n2 within
// 2^12 ulp of 1, and a spread of others.
TYPED_TEST(SO3Test, NewtonFactorIsTheHalvedDifferenceBitForBit) {
  using T = TypeParam;
  std::vector<T> n2s = {T(0), T(0.25), T(1.5), T(2.75), T(3), T(7), T(1e6), -T(1)};
  T up = T(1), down = T(1);
  for (int i = 0; i < 4096; ++i) {
    n2s.push_back(up);
    n2s.push_back(down);
    up = std::nextafter(up, T(2));
    down = std::nextafter(down, T(0));
  }
  for (const T n2 : n2s) {
    volatile T three = T(3);  // the reference is (3 - n2) / 2 as written, not folded
    const T expected = (three - n2) / T(2);
    T k;
    rigid::detail::unit_norm_correction(n2, k);
    EXPECT_EQ(k, expected) << n2;
  }
}

TYPED_TEST(SO3Test, MapEditsTheMemoryItWraps) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  T buf[8] = {0, 0, 0, 1, 0, 0, 0, 1};
  Eigen::Map<R> m0(buf), m1(buf + 4);
  m0 = R::rot_z(T(0.5));
  EXPECT_EQ(buf[2], std::sin(T(0.25)));
  EXPECT_EQ(buf[3], std::cos(T(0.25)));
  m1 = R::rot_x(T(0.3));
  m0 *= m1;
  const R expected = R::rot_z(T(0.5)) * R::rot_x(T(0.3));
  for (int i = 0; i < 4; ++i) EXPECT_EQ(buf[i], expected.coeffs()[i]);
  EXPECT_EQ(m0.data(), buf);
  const Eigen::Map<const R> c(buf + 4);
  EXPECT_TRUE(c.is_approx(R::rot_x(T(0.3)), 0));
  EXPECT_EQ(c.log(), R::rot_x(T(0.3)).log());
  const R copy = c;  // a Map converts to a plain SO3 (copies)
  buf[4] = T(1);
  buf[7] = T(0);
  EXPECT_EQ(copy.coeffs()[0], std::sin(T(0.15)));
  EXPECT_TRUE(c.is_approx(R::rot_x(rigid::pi<T>()), 2 * eps<T>()));
  m1.data()[0] = T(0);
  m1.data()[3] = T(1);
  EXPECT_TRUE(c.is_approx(R::identity(), 0));
}

TYPED_TEST(SO3Test, CastAndIsApprox) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  const R r = R::exp(V3<T>(T(0.1), T(-0.2), T(0.3)));
  const rigid::SO3<double> d = r.template cast<double>();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d.coeffs()[i], double(r.coeffs()[i]));
  // -q is the same rotation.
  const R neg = R::from_quaternion_unchecked(-r.quaternion());
  EXPECT_TRUE(r.is_approx(neg, 0));
  EXPECT_FALSE(r.is_approx(R::exp(V3<T>(T(0.1), T(-0.2), T(0.3001))), T(1e-6)));
  EXPECT_TRUE(r.is_approx(R::exp(V3<T>(T(0.1), T(-0.2), T(0.3) + 8 * eps<T>())), 16 * eps<T>()));
}

TYPED_TEST(SO3Test, FactoriesValidateTheirInput) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  const M3<T> r = R::exp(V3<T>(T(0.3), T(0.2), T(-0.1))).matrix();
  M3<T> reflection = r;
  reflection.col(2) = -reflection.col(2);
  rigid_test::expect_throws_with<std::invalid_argument>([&] { R::from_matrix(reflection); },
                                                        "reflection");
  rigid_test::expect_throws_with<std::invalid_argument>([&] { R::from_matrix(M3<T>(2 * r)); },
                                                        "not orthonormal");
  M3<T> nan = r;
  nan(1, 2) = std::numeric_limits<T>::quiet_NaN();
  rigid_test::expect_throws_with<std::invalid_argument>([&] { R::from_matrix(nan); }, "non-finite");
  using Q = rigid::Quaternion<T>;
  rigid_test::expect_throws_with<std::invalid_argument>([] { R::from_quaternion(Q::real(0)); },
                                                        "non-zero finite");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [] { R::from_quaternion(Q::from_wxyz(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0)); },
      "non-zero finite");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [] { R::from_axis_angle(V3<T>::Zero(), T(1)); }, "axis is zero");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [] { R::from_axis_angle(V3<T>::UnitX(), std::numeric_limits<T>::infinity()); },
      "angle is not finite");
  // A valid rotation passes, perturbed within the tolerance too, and gives the same rotation.
  EXPECT_TRUE(R::from_matrix(r).is_approx(R::exp(V3<T>(T(0.3), T(0.2), T(-0.1))), 8 * eps<T>()));
  const M3<T> perturbed = r + M3<T>::Constant(rigid::default_tolerance<T>() / 10);
  EXPECT_TRUE(
      R::from_matrix(perturbed).is_approx(R::from_matrix(r), rigid::default_tolerance<T>()));
}

// Shepperd's pivot at its ties: each of the 24 cube rotations (exact entries) comes back as
// a unit quaternion whose matrix is the input to rounding, by both factories.
TYPED_TEST(SO3Test, FromMatrixAtPivotTies) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  const auto cube = rigid_test::cube_rotations<T>();
  ASSERT_EQ(cube.size(), 24u);
  for (const M3<T>& m : cube) {
    for (const R& r : {R::from_matrix(m), R::from_matrix_unchecked(m)}) {
      EXPECT_LE(std::abs(r.coeffs().norm() - T(1)), 2 * eps<T>()) << m;
      EXPECT_LE((r.matrix() - m).cwiseAbs().maxCoeff(), 4 * eps<T>()) << m;
    }
  }
}

TYPED_TEST(SO3Test, TryFactoriesAgreeWithTheThrowingOnes) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  using Q = rigid::Quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const M3<T> r = R::exp(V3<T>(T(0.3), T(0.2), T(-0.1))).matrix();
  M3<T> reflection = r;
  reflection.col(2) = -reflection.col(2);
  M3<T> with_nan = r;
  with_nan(2, 0) = nan;
  // Adding c to every entry moves R^T R off I by about 2 c |R^T 1| ~ 1e-2 here: outside the
  // default tolerance (float 3.5e-4, double 1.5e-8), inside tol = 0.1.
  const M3<T> off = r + M3<T>::Constant(T(1e-3));
  for (const M3<T>& m : {r, reflection, with_nan, M3<T>(T(2) * r), M3<T>(M3<T>::Zero()), off}) {
    bool threw = false;
    R thrown;
    try {
      thrown = R::from_matrix(m);
    } catch (const std::invalid_argument&) {
      threw = true;
    }
    const auto tried = R::try_from_matrix(m);
    ASSERT_EQ(tried.has_value(), !threw) << m;
    // Same validation, same conversion: bitwise the same rotation.
    if (tried) {
      EXPECT_EQ(tried->coeffs(), thrown.coeffs());
    }
  }
  EXPECT_TRUE(R::try_from_matrix(r).has_value());
  EXPECT_FALSE(R::try_from_matrix(reflection).has_value());
  EXPECT_FALSE(R::try_from_matrix(off).has_value());
  EXPECT_TRUE(R::try_from_matrix(off, T(0.1)).has_value());

  // Quaternions: any non-zero finite q is normalised, including ones whose norm overflows
  // (two components at max: |q| = sqrt(2) max) or is subnormal.
  const T big = std::numeric_limits<T>::max();
  const T tiny = std::numeric_limits<T>::denorm_min();
  for (const Q& q :
       {Q::from_wxyz(2, 0, 0, 0), Q::from_wxyz(big, big, 0, 0), Q::from_wxyz(0, 0, tiny, 0),
        Q::from_wxyz(0, 0, 0, 0), Q::from_wxyz(nan, 0, 0, 0), Q::from_wxyz(1, inf, 0, 0)}) {
    bool threw = false;
    R thrown;
    try {
      thrown = R::from_quaternion(q);
    } catch (const std::invalid_argument&) {
      threw = true;
    }
    const auto tried = R::try_from_quaternion(q);
    ASSERT_EQ(tried.has_value(), !threw) << q;
    if (tried) {
      EXPECT_EQ(tried->coeffs(), thrown.coeffs());
    }
  }
  // (big, big, 0, 0) / |.| = (1, 1, 0, 0) / sqrt(2); the subnormal z gives (0, 0, 1, 0).
  const auto half_turn = R::try_from_quaternion(Q::from_wxyz(big, big, 0, 0));
  ASSERT_TRUE(half_turn.has_value());
  EXPECT_NEAR(half_turn->coeffs()[0], std::sqrt(T(0.5)), 2 * eps<T>());
  EXPECT_NEAR(half_turn->coeffs()[3], std::sqrt(T(0.5)), 2 * eps<T>());
  const auto z_turn = R::try_from_quaternion(Q::from_wxyz(0, 0, 0, tiny));
  ASSERT_TRUE(z_turn.has_value());
  EXPECT_EQ(z_turn->coeffs(), rigid::Vector4<T>(0, 0, 1, 0));
  EXPECT_FALSE(R::try_from_quaternion(Q::from_wxyz(0, 0, 0, 0)).has_value());
  EXPECT_FALSE(R::try_from_quaternion(Q::from_wxyz(0, nan, 0, 0)).has_value());
  // Found by fuzzing: q = (w, x) = (-1, 1208) denorm_min has a norm that rounds at the
  // subnormal spacing (1208.0004 -> 1208 units), which left the result 3e-7 off unit. The
  // expected value is q / |q| in long double; one division by the largest component and one
  // normalisation: 4 eps.
  const T dm = std::numeric_limits<T>::denorm_min();
  const R sub = R::from_quaternion(Q::from_wxyz(-dm, T(1208) * dm, 0, 0));
  const long double n = std::sqrt(1208.0L * 1208.0L + 1.0L);
  EXPECT_NEAR(double(sub.coeffs()[0]), double(1208.0L / n), 4 * eps<T>());
  EXPECT_NEAR(double(sub.coeffs()[3]), double(-1.0L / n), 4 * eps<T>());
  EXPECT_LE(std::abs(sub.coeffs().template cast<long double>().norm() - 1.0L), 4 * eps<T>());
}

TYPED_TEST(SO3Test, ProjectGivesTheNearestRotation) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(17);
  for (int n = 0; n < 30; ++n) {
    const M3<T> m =
        M3<T>(R::random(g).matrix()) + rigid_test::random_vec<T, 9>(g, 0.3).reshaped(3, 3);
    const R p = R::project(m);
    EXPECT_TRUE(is_rotation<T>(p.matrix(), 16 * eps<T>()));
    // Locally optimal in the Frobenius norm: no small rotation of p comes closer to m.
    const T d0 = (m - p.matrix()).norm();
    for (int k = 0; k < 20; ++k) {
      const R q = p * R::exp(rigid_test::random_vec<T, 3>(g, 1e-2));
      EXPECT_GE((m - q.matrix()).norm(), d0 - 16 * eps<T>() * m.norm());
    }
  }
  // A scaled rotation projects to the rotation itself.
  const R r = R::exp(V3<T>(T(0.4), T(-0.1), T(1.1)));
  EXPECT_TRUE(R::project(M3<T>(3 * r.matrix())).is_approx(r, 16 * eps<T>()));
  rigid_test::expect_throws_with<std::invalid_argument>(
      [] { R::project(M3<T>(V3<T>(1, 1, 0).asDiagonal())); }, "rank-deficient");
  M3<T> inf = M3<T>::Identity();
  inf(0, 0) = std::numeric_limits<T>::infinity();
  rigid_test::expect_throws_with<std::invalid_argument>([&] { R::project(inf); }, "non-finite");
}

}  // namespace

// Inputs at the ends of the floating-point range still give valid rotations: no overflow in
// |w|^2, in sin/|axis| or in 1/|v|.
TYPED_TEST(SO3Test, ExtremeMagnitudes) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  const T huge = std::numeric_limits<T>::max() / T(4);
  const T sub = std::numeric_limits<T>::denorm_min() * T(64);
  // exp of a huge rotation vector: |w|^2 overflows; the result is a unit quaternion about w.
  const R big = R::exp(V3<T>(huge, 0, 0));
  EXPECT_TRUE(big.coeffs().allFinite());
  EXPECT_NEAR(big.coeffs().norm(), T(1), 4 * eps<T>());
  EXPECT_EQ(big.coeffs()[1], T(0));
  EXPECT_EQ(big.coeffs()[2], T(0));
  // A subnormal axis is still a direction.
  const R a = R::from_axis_angle(V3<T>(0, sub, 0), T(0.5));
  EXPECT_TRUE(a.is_approx(R::rot_y(T(0.5)), 4 * eps<T>()));
  // A subnormal rotation angle keeps its axis.
  const R tiny = R::from_quaternion_unchecked(rigid::Quaternion<T>::from_wxyz(1, 0, 0, -sub));
  const auto aa = tiny.axis_angle();
  EXPECT_EQ(aa.axis, V3<T>(0, 0, -1));
  EXPECT_EQ(aa.angle, T(2) * sub);
  EXPECT_EQ(tiny.log(), V3<T>(0, 0, T(-2) * sub));
}

// from_two_vectors at the angles pi - d, d from 1e-1 to 1e-16 and exactly antiparallel: the
// rotation carries a onto b to a few ulp and is minimal (its axis is perpendicular to both,
// its angle is the angle between them), measured in long double on the rounded inputs.
TYPED_TEST(SO3Test, FromTwoVectorsNearAntiparallel) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = rigid_test::make_rng(31);
  std::uniform_real_distribution<double> scale(0.25, 4.0);
  Ref worst_map = 0, worst_axis = 0, worst_angle = 0;
  std::vector<Ref> ds;
  for (int k = 1; k <= 16; ++k) ds.push_back(std::pow(Ref(10), Ref(-k)));
  ds.push_back(0);
  for (const Ref d : ds) {
    for (int n = 0; n < 20; ++n) {
      const V3<Ref> ar = rigid_test::random_unit<Ref>(g);
      // u: a unit vector perpendicular to a; b = a rotated about u by pi - d.
      const V3<Ref> u = ar.cross(rigid_test::random_unit<Ref>(g)).normalized();
      const Ref th = rigid::pi<Ref>() - d;
      const V3<Ref> br = std::cos(th) * ar + std::sin(th) * u.cross(ar);
      const V3<T> a = (Ref(scale(g)) * ar).template cast<T>();
      const V3<T> b = d == 0 ? V3<T>(-a) : V3<T>((Ref(scale(g)) * br).template cast<T>());
      const R r = R::from_two_vectors(a, b);
      const V3<Ref> ah = a.template cast<Ref>().normalized(),
                    bh = b.template cast<Ref>().normalized();
      const rigid::SO3<Ref> rr =
          rigid::SO3<Ref>::from_quaternion_unchecked(rigid::Quaternion<Ref>::from_xyzw(
              Ref(r.coeffs()[0]), Ref(r.coeffs()[1]), Ref(r.coeffs()[2]), Ref(r.coeffs()[3])));
      const Ref map_err = (rr * ah - bh).norm();
      const auto aa = rr.axis_angle();
      const Ref axis_err = std::max(std::abs(aa.axis.dot(ah)), std::abs(aa.axis.dot(bh)));
      const Ref angle_err = std::abs(aa.angle - std::atan2(ah.cross(bh).norm(), ah.dot(bh)));
      worst_map = std::max(worst_map, map_err);
      worst_axis = std::max(worst_axis, axis_err);
      worst_angle = std::max(worst_angle, angle_err);
      EXPECT_LE(map_err, 8 * eps<T>())
          << "d = " << double(d) << ", a = " << a.transpose() << ", b = " << b.transpose();
      EXPECT_LE(axis_err, 4 * eps<T>()) << "d = " << double(d);
      EXPECT_LE(angle_err, 4 * eps<T>()) << "d = " << double(d);
    }
  }
  this->RecordProperty("worst_map_err_in_eps", std::to_string(double(worst_map / eps<T>())));
  this->RecordProperty("worst_axis_err_in_eps", std::to_string(double(worst_axis / eps<T>())));
  this->RecordProperty("worst_angle_err_in_eps", std::to_string(double(worst_angle / eps<T>())));
}

// Modified Rodrigues parameters and powers against SciPy 1.10 (tests/data/so3_scipy.csv, made
// by tests/data/make_scipy_vectors.py): as_mrp (the set with |p| <= 1) and r**t as
// from_rotvec(t * as_rotvec()). Integer powers are also the repeated product, and
// is_approx_angle measures the angle between the rotations.
TYPED_TEST(SO3Test, MrpPowAndAngleToleranceMatchScipy) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  const auto rows = rigid_test::read_csv(std::string(RIGID_TEST_DATA_DIR) + "/so3_scipy.csv");
  ASSERT_FALSE(rows.empty());
  int mrp_rows = 0, pow_rows = 0;
  for (const auto& row : rows) {
    const std::string& kind = row.key;
    const auto& v = row.values;
    ASSERT_EQ(v.size(), 9u) << kind;
    SCOPED_TRACE(kind + " at row " + std::to_string(mrp_rows + pow_rows + 1));
    const R r =
        R::from_quaternion(rigid::Quaternion<T>::from_xyzw(T(v[0]), T(v[1]), T(v[2]), T(v[3])));
    if (kind == "mrp") {
      ++mrp_rows;
      const V3<T> p = V3<T>(T(v[5]), T(v[6]), T(v[7]));
      EXPECT_LE(rigid_test::max_abs_diff(r.mrp(), p), 4 * eps<T>());
      EXPECT_LE(r.mrp().norm(), T(1) + 2 * eps<T>());
      EXPECT_TRUE(R::from_mrp(p).is_approx(r, 4 * eps<T>()));
      // The shadow set -p / |p|^2 is the same rotation.
      if (p.norm() > T(1e-3)) {
        EXPECT_TRUE(R::from_mrp(V3<T>(-p / p.squaredNorm())).is_approx(r, 8 * eps<T>()));
      }
    } else {
      ++pow_rows;
      const T t = T(v[4]);
      const R expected =
          R::from_quaternion(rigid::Quaternion<T>::from_xyzw(T(v[5]), T(v[6]), T(v[7]), T(v[8])));
      EXPECT_LE(distance(r.pow(t), expected), 8 * (1 + std::abs(t)) * eps<T>());
    }
  }
  EXPECT_EQ(mrp_rows, 19);
  EXPECT_GT(pow_rows, 100);
  // Integer powers: the repeated product to rounding; R^0 the identity, R^-1 the inverse.
  auto g = rigid_test::make_rng(32);
  for (int n = 0; n < 20; ++n) {
    const R r = R::exp(rigid_test::random_vec<T, 3>(g, 1.0));
    R prod;
    for (int k = 1; k <= 5; ++k) {
      prod = prod * r;
      EXPECT_LE(distance(r.pow(T(k)), prod), T(8 * k) * eps<T>()) << k;
      EXPECT_LE(distance(r.pow(T(-k)), prod.inverse()), T(8 * k) * eps<T>()) << k;
    }
    EXPECT_LE(distance(r.pow(T(0)), R()), 0);
    // is_approx_angle: the angle between the rotations against the tolerance.
    const V3<T> u = rigid_test::random_unit<T>(g);
    const R near = r * R::from_axis_angle(u, T(1e-3));
    EXPECT_TRUE(r.is_approx_angle(near, T(1.01e-3)));
    EXPECT_FALSE(r.is_approx_angle(near, T(0.99e-3)));
    EXPECT_TRUE(r.is_approx_angle(r, 4 * eps<T>()));  // r^-1 r is the identity to rounding
  }
  rigid_test::expect_throws_with<std::invalid_argument>(
      [] { R::from_mrp(V3<T>(std::numeric_limits<T>::infinity(), 0, 0)); }, "not finite");
}
