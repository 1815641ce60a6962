// Tests of rigid::batch: every kernel against the scalar API on random and near-singular
// inputs (N = 0, 1, 7, 1000; unaligned starts, strided Maps, in place), the size and
// validation errors, and the accuracy of the polynomials of detail/simd/trig.hpp over their
// whole domains against long double references.
//
// "ulp" below is normwise: max_i |batch_i - scalar_i| / (eps * scale) with scale the Euclidean
// norm of the scalar result (at least 1 for unit-scale outputs: quaternions, matrices, angles;
// for SE3 translations at least the norm of the input they are built from, see there). Vector
// outputs have components that cancel (a component of a rotated point can be far below |p|),
// where only the error relative to the vector's size is meaningful; it is also the accuracy
// the scalar API itself promises ("a few ulp").
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "rigid/batch.hpp"
#include "test_util.hpp"

namespace {

using rigid_test::eps;
using rigid_test::Ref;

template <class T>
class BatchTest : public ::testing::Test {};
TYPED_TEST_SUITE(BatchTest, rigid_test::Scalars);

template <class T, int K>
using Mat = Eigen::Matrix<T, K, Eigen::Dynamic>;

// Tolerances against the scalar path.
// - kTolSameUlp: kernels that evaluate the scalar's own formulas, the one function of
//   detail/formulas/ (SO3 exp, products, rotations, matrix conversions, inverse, transforms,
//   and the Euler conversions, whose scalar path uses the same fdlibm polynomials of
//   detail/simd/trig.hpp). Compiled with RIGID_TEST_BITEXACT (the rigid_tests_bitexact
//   target, -ffp-contract=off) they agree bit for bit: 0. Otherwise they can differ only by
//   FMA contraction, which the compiler chooses per context: one rounding per output
//   component each side (0.5 + 0.5 ulp), plus as much again in an intermediate product: 2.
// - kTolUlp (2 ulp in every build): normalise, which multiplies by 1 / |q| where the scalar
//   divides by |q| (one division a column instead of four): the one extra rounding.
// - kTolLibmUlp: kernels where the scalar calls libm (SO3/SE3 log: atan; SE3 exp: sin, cos)
//   and the batch a polynomial. glibc's functions are correctly rounded in practice and the
//   polynomials are within 1 ulp (the sweeps below assert it), so the angle (or sin, cos)
//   differs by up to 1 ulp, i.e. eps relative; it then passes through two roundings each
//   side (the division by |v| and the product with v: eps relative between the two sides
//   each), for at most 3 eps relative if every rounding went the same way: that derived
//   bound is the assert (each side may be within its own few ulp of the exact value, on
//   opposite sides). How close each side is to the exact value is the accuracy table's
//   business (tests/accuracy: batch::exp<SE3>, batch::log<...> rows against a 113-bit
//   reference, within the same bounds as the scalar rows).
constexpr double kTolUlp = 2.0;
#if RIGID_TEST_BITEXACT
constexpr double kTolSameUlp = 0.0;
#else
constexpr double kTolSameUlp = kTolUlp;
#endif
constexpr double kTolLibmUlp = 3.0;

/// Normwise difference of two K-vectors in ulp of `scale` (see the file comment).
template <class DA, class DB>
double ulp_diff(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b, double floor) {
  using T = typename DA::Scalar;
  const Ref scale = std::max<Ref>(b.template cast<Ref>().norm(), Ref(floor));
  const Ref d = (a.template cast<Ref>() - b.template cast<Ref>()).cwiseAbs().maxCoeff();
  if (!(scale > 0)) return double(d);
  return double(d / (Ref(eps<T>()) * scale));
}

/// As ulp_diff up to the sign of a quaternion (q and -q are the same rotation).
template <class DA, class DB>
double ulp_diff_q(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  return std::min(ulp_diff(a, b, 1.0), ulp_diff(-a, b, 1.0));
}

/// As ulp_diff for angles, each difference taken modulo 2 pi (pi and -pi are one angle), in
/// units of eps pi: the angles are sums and differences of angles up to pi (al = h + d,
/// be = 2 a - pi/2, ...), so their rounding is absolute at the scale of pi, whatever their value.
template <class DA, class DB>
double ulp_diff_angles(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  using T = typename DA::Scalar;
  Ref m = 0;
  for (int i = 0; i < a.size(); ++i) {
    const Ref d = std::remainder(Ref(a[i]) - Ref(b[i]), 2 * rigid::pi<Ref>());
    m = std::max(m, std::abs(d));
  }
  return double(m / (Ref(eps<T>()) * rigid::pi<Ref>()));
}

/// Stacks the first n of `special` and then `random(g)` up to n as the columns of a matrix.
template <class T, int K, class G, class F>
Mat<T, K> columns(int n, const std::vector<Eigen::Matrix<T, K, 1>>& special, G& g, F&& random) {
  Mat<T, K> m(K, n);
  for (int i = 0; i < n; ++i)
    m.col(i) = std::size_t(i) < special.size() ? special[std::size_t(i)] : random(g);
  return m;
}

/// n unit quaternions: first the singular ones (identity, w -> 0 and w = 0 with both signs,
/// negative w, tiny rotations with |v|^2 below and above eps, half turns about each axis),
/// then random ones (N = 1000 covers all of them; N = 1, 7 a few).
template <class T>
Mat<T, 4> quaternions(int n, unsigned seed) {
  auto g = rigid_test::make_rng(seed);
  std::vector<rigid::Vector4<T>> v;
  const T tiny[] = {T(0), T(1e-30), T(1e-9), std::sqrt(eps<T>()) / T(2),
                    std::sqrt(eps<T>()) * T(2)};
  for (T s : tiny) {
    v.push_back(rigid::Vector4<T>(s, T(0), T(0), std::sqrt(T(1) - s * s)));
    v.push_back(rigid::Vector4<T>(T(0), -s, s, -std::sqrt(T(1) - T(2) * s * s)));
    // w -> 0: a rotation near a half turn, both signs of w.
    const rigid::Vector3<T> u = rigid_test::random_unit<T>(g) * std::sqrt(T(1) - s * s);
    v.push_back(rigid::Vector4<T>(u[0], u[1], u[2], s));
    v.push_back(rigid::Vector4<T>(u[0], u[1], u[2], -s));
  }
  for (int a = 0; a < 3; ++a) {
    rigid::Vector4<T> q = rigid::Vector4<T>::Zero();
    q[a] = T(-1);
    v.push_back(q);
  }
  return columns<T, 4>(n, v, g, [](auto& gen) { return rigid::SO3<T>::random(gen).coeffs(); });
}

/// n rotation vectors: first |w| -> 0, |w| -> pi, beyond pi and at the series' bound, then
/// random ones with |w| in [0, pi].
template <class T>
Mat<T, 3> rotation_vectors(int n, unsigned seed) {
  auto g = rigid_test::make_rng(seed);
  std::vector<rigid::Vector3<T>> v;
  const double p = rigid::pi<double>();
  const double special[] = {0.0,
                            1e-30,
                            1e-12,
                            1e-8,
                            2e-4,
                            1.0,
                            p - 1e-6,
                            p - 1e-12,
                            p,
                            p + 1e-9,
                            4.0,
                            10.0,
                            1e3,
                            std::sqrt(2.4674) * 2,
                            2.0 * std::sqrt(2.4674) * (1 + 1e-7)};
  for (double s : special) v.push_back(rigid_test::random_unit<T>(g) * T(s));
  v.push_back(rigid::Vector3<T>::Zero());
  return columns<T, 3>(n, v, g, [p](auto& gen) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return rigid::Vector3<T>(rigid_test::random_unit<T>(gen) * T(p * u(gen)));
  });
}

template <class T>
Mat<T, 3> points(int n, unsigned seed) {
  auto g = rigid_test::make_rng(seed);
  Mat<T, 3> m(3, n);
  for (int i = 0; i < n; ++i) m.col(i) = rigid_test::random_vec<T, 3>(g, 10.0);
  return m;
}

template <class T>
Mat<T, 7> poses(const Mat<T, 4>& q, unsigned seed) {
  auto g = rigid_test::make_rng(seed);
  Mat<T, 7> m(7, q.cols());
  m.topRows(4) = q;
  for (Eigen::Index i = 0; i < q.cols(); ++i)
    m.col(i).template tail<3>() = rigid_test::random_vec<T, 3>(g, 5.0);
  return m;
}

/// The counts every kernel is run with: empty, one, a partial block, many blocks + a tail.
const int kCounts[] = {0, 1, 7, 1000};

/// Runs `check(n)` for each count and asserts the worst difference it returns (recorded as a
/// test property: the measured figures of the report).
template <class F>
void for_counts(const char* what, F&& check, double tol = kTolSameUlp) {
  double worst = 0;
  for (int n : kCounts) worst = std::max(worst, check(n));
  ::testing::Test::RecordProperty(what, std::to_string(worst));
  EXPECT_LE(worst, tol) << what;
}

// ---------------------------------------------------------------------------------------------
// The polynomials: exhaustive sweeps over their domains
// ---------------------------------------------------------------------------------------------

/// ulp of a long double reference value rounded to double.
double ulp_of(Ref r) {
  const double d = double(r);
  if (d == 0) return std::numeric_limits<double>::denorm_min();
  return std::nextafter(std::abs(d), std::numeric_limits<double>::infinity()) - std::abs(d);
}

TEST(BatchMath, SinCosSweep) {
  // 2 million points over the whole domain [-7, 7] (every quadrant k = -4..4 and both ends of
  // each reduction interval), plus the neighbourhoods of the multiples of pi/2, where the
  // reduction cancels most: error in ulp of the correctly rounded value.
  double worst_s = 0, worst_c = 0;
  auto check = [&](double x) {
    double s, c;
    rigid::detail::poly_sincos(x, s, c);
    const Ref rs = std::sin(Ref(x)), rc = std::cos(Ref(x));
    worst_s = std::max(worst_s, double(std::abs(Ref(s) - rs) / Ref(ulp_of(rs))));
    worst_c = std::max(worst_c, double(std::abs(Ref(c) - rc) / Ref(ulp_of(rc))));
  };
  const int n = 2000000;
  for (int i = 0; i <= n; ++i) check(-7.0 + 14.0 * i / n);
  for (int k = -4; k <= 4; ++k) {
    double x = k * rigid::pi<double>() / 2;
    for (int i = 0; i < 2000; ++i) {
      check(x);
      check(-x);
      x = std::nextafter(x, 10.0);
    }
  }
  check(0.0);
  check(-0.0);
  RecordProperty("sin_max_ulp", std::to_string(worst_s));
  RecordProperty("cos_max_ulp", std::to_string(worst_c));
  // fdlibm's kernels: < 1 ulp (the polynomial's 2^-58 plus the final rounding).
  EXPECT_LT(worst_s, 1.0);
  EXPECT_LT(worst_c, 1.0);
  double s, c;
  rigid::detail::poly_sincos(-0.0, s, c);
  EXPECT_TRUE(std::signbit(s));
}

TEST(BatchMath, Atan2Sweep) {
  // Every direction of the plane (a dense sweep of the angle, both axes, the octant
  // boundaries 7/16, 11/16, 1 of the reduction) at radii from 1e-300 to 1e300, in ulp of the
  // correctly rounded angle.
  // poly_atan2 on scalars and on VecD registers (the log and Euler kernels), each lane
  // against the reference.
  double worst = 0, worst_vec = 0;
  auto check = [&](double y, double x) {
    const Ref ref = std::atan2(Ref(y), Ref(x));
    const double r = rigid::detail::poly_atan2(y, x);
    // The first-quadrant variant (the log kernels) drops cases, not operations: bit for bit.
    if (x >= 0 && y >= 0 && !std::signbit(x) && !std::signbit(y)) {
      EXPECT_EQ(rigid::detail::poly_atan2<true>(y, x), r)
          << "atan2<true>(" << y << ", " << x << ")";
    }
    worst = std::max(worst, double(std::abs(Ref(r) - ref) / Ref(ulp_of(ref))));
#if RIGID_DETAIL_VECTOR_EXT
    // Lane i holds (y, x) scaled by 2^-i: the same angle, other exponents in each lane.
    double ys[rigid::detail::kVecLanes], xs[rigid::detail::kVecLanes], rv[rigid::detail::kVecLanes];
    for (int i = 0; i < rigid::detail::kVecLanes; ++i) {
      ys[i] = std::ldexp(y, -i);
      xs[i] = std::ldexp(x, -i);
    }
    rigid::detail::vstore(
        rv, rigid::detail::poly_atan2(rigid::detail::vload(ys), rigid::detail::vload(xs)));
    for (int i = 0; i < rigid::detail::kVecLanes; ++i) {
      const Ref ref_i = std::atan2(Ref(ys[i]), Ref(xs[i]));
      worst_vec = std::max(worst_vec, double(std::abs(Ref(rv[i]) - ref_i) / Ref(ulp_of(ref_i))));
    }
#endif
  };
  const int n = 400000;
  const double radii[] = {1e-300, 1e-20, 1.0, 3.7, 1e20, 1e299};
  for (double rad : radii) {
    for (int i = 0; i < n; ++i) {
      const double t = -rigid::pi<double>() + 2 * rigid::pi<double>() * (i + 0.5) / n;
      check(rad * std::sin(t), rad * std::cos(t));
    }
  }
  // The ratio range of one octant directly (t = y/x in [0, 1]), finer.
  for (int i = 0; i <= 1000000; ++i) check(i * 1e-6, 1.0);
  for (double b : {7.0 / 16, 11.0 / 16, 1.0}) {
    double y = b;
    for (int i = 0; i < 1000; ++i) {
      check(y, 1.0);
      check(1.0, y);
      y = std::nextafter(y, 0.0);
    }
  }
  RecordProperty("atan2_max_ulp", std::to_string(worst));
  RecordProperty("atan2_vec_max_ulp", std::to_string(worst_vec));
  // atan2: fdlibm's polynomial (< 2^-57) on the exactly reduced u, and the base angle added
  // once: the division t = mn/mx (0.5 ulp, scaled by at most 1 by atan), the division for u
  // and the final rounding give < 1.5 ulp.
  EXPECT_LT(worst, 1.5);
  EXPECT_LT(worst_vec, 1.5);
  // Zeros and signs as std::atan2, on scalars and lanes.
  auto atan2_vec = [](double y, double x) {
#if RIGID_DETAIL_VECTOR_EXT
    return rigid::detail::poly_atan2(rigid::detail::splat(y),
                                     rigid::detail::splat(x))[rigid::detail::kVecLanes - 1];
#else
    return rigid::detail::poly_atan2(y, x);
#endif
  };
  using Fn = double (*)(double, double);
  const Fn variants[] = {&rigid::detail::poly_atan2<false, double>, Fn(atan2_vec)};
  for (Fn f : variants) {
    EXPECT_EQ(f(0.0, 0.0), 0.0);
    EXPECT_TRUE(std::signbit(f(-0.0, 1.0)));
    EXPECT_EQ(f(0.0, -1.0), rigid::pi<double>());
    EXPECT_EQ(f(-0.0, -1.0), -rigid::pi<double>());
    EXPECT_EQ(f(1.0, 0.0), rigid::pi<double>() / 2);
    EXPECT_EQ(f(-1.0, -0.0), -rigid::pi<double>() / 2);
  }
}

TEST(BatchMath, UnitExpSeriesSweep) {
  // detail::unit_exp_series over its whole domain n2 = h^2 in [0, (pi/2)^2] (the SE3 exp
  // kernel uses it where the scalar SE3::exp calls libm): cos h to within 2 eps absolute
  // (relative error is meaningless where cos h -> 0; the quaternion is unit, so absolute is
  // its ulp) and sin(h)/h to within 2 ulp relative.
  double worst_c = 0, worst_s = 0;
  const int n = 1000000;
  for (int i = 0; i <= n; ++i) {
    const double h2 = 2.4674 * i / n;
    double c, s;
    rigid::detail::unit_exp_series(h2, c, s);
    const Ref h = std::sqrt(Ref(h2));
    const Ref rc = std::cos(h), rs = h > 0 ? std::sin(h) / h : Ref(1);
    worst_c = std::max(worst_c, double(std::abs(Ref(c) - rc) / Ref(eps<double>())));
    worst_s = std::max(worst_s, double(std::abs(Ref(s) - rs) / (Ref(eps<double>()) * rs)));
  }
  RecordProperty("cos_abs_eps", std::to_string(worst_c));
  RecordProperty("sinc_rel_eps", std::to_string(worst_s));
  EXPECT_LE(worst_c, 2.0);
  EXPECT_LE(worst_s, 2.0);
}

// ---------------------------------------------------------------------------------------------
// SO3
// ---------------------------------------------------------------------------------------------

TYPED_TEST(BatchTest, SO3Exp) {
  using T = TypeParam;
  for_counts("so3_exp", [](int n) {
    const Mat<T, 3> w = rotation_vectors<T>(n, 1);
    Mat<T, 4> q(4, w.cols());
    rigid::batch::exp<rigid::SO3<T>>(w, q);
    double worst = 0;
    for (Eigen::Index i = 0; i < w.cols(); ++i)
      worst = std::max(
          worst, ulp_diff(q.col(i), rigid::SO3<T>::exp(rigid::Vector3<T>(w.col(i))).coeffs(), 1.0));
    return worst;
  });
}

TYPED_TEST(BatchTest, SO3Log) {
  using T = TypeParam;
  for_counts(
      "so3_log",
      [](int n) {
        const Mat<T, 4> q = quaternions<T>(n, 2);
        Mat<T, 3> w(3, q.cols());
        rigid::batch::log<rigid::SO3<T>>(q, w);
        double worst = 0;
        for (Eigen::Index i = 0; i < q.cols(); ++i) {
          const rigid::Vector3<T> ref = Eigen::Map<const rigid::SO3<T>>(q.col(i).data()).log();
          worst = std::max(worst, ulp_diff(w.col(i), ref, 0.0));
        }
        return worst;
      },
      kTolLibmUlp);
  // At exactly pi the axis sign is the scalar's (first non-zero component positive), for
  // either stored sign.
  Mat<T, 4> half(4, 2);
  half << T(0), T(0), T(-0.6), T(0.6), T(0.8), T(-0.8), T(0), T(0);
  Mat<T, 3> w(3, 2);
  rigid::batch::log<rigid::SO3<T>>(half, w);
  EXPECT_GT(w(1, 0), T(0));
  EXPECT_GT(w(1, 1), T(0));
}

TYPED_TEST(BatchTest, SO3ComposeInverseNormalize) {
  using T = TypeParam;
  using S = rigid::SO3<T>;
  for_counts("so3_compose", [](int n) {
    const Mat<T, 4> a = quaternions<T>(n, 3), b = quaternions<T>(n, 4);
    Mat<T, 4> c(4, a.cols()), d(4, a.cols());
    rigid::batch::compose<S>(a, b, c);
    const S one = S::exp(rigid::Vector3<T>(T(0.3), T(-2), T(1)));
    rigid::batch::compose(one, b, d);
    double worst = 0;
    for (Eigen::Index i = 0; i < a.cols(); ++i) {
      const Eigen::Map<const S> x(a.col(i).data()), y(b.col(i).data());
      worst = std::max(worst, ulp_diff(c.col(i), (x * y).coeffs(), 1.0));
      worst = std::max(worst, ulp_diff(d.col(i), (one * y).coeffs(), 1.0));
    }
    return worst;
  });
  for_counts(
      "so3_inverse_normalize",
      [](int n) {
        Mat<T, 4> a = quaternions<T>(n, 5);
        Mat<T, 4> inv(4, a.cols());
        rigid::batch::inverse<S>(a, inv);
        double worst = 0;
        for (Eigen::Index i = 0; i < a.cols(); ++i)
          worst = std::max(
              worst,
              ulp_diff(inv.col(i), Eigen::Map<const S>(a.col(i).data()).inverse().coeffs(), 1.0));
        // normalize in place on scaled quaternions.
        auto g = rigid_test::make_rng(6);
        std::uniform_real_distribution<double> u(0.25, 4.0);
        for (Eigen::Index i = 0; i < a.cols(); ++i) a.col(i) *= T(u(g));
        Mat<T, 4> ref = a;
        for (Eigen::Index i = 0; i < a.cols(); ++i) Eigen::Map<S>(ref.col(i).data()).normalize();
        rigid::batch::normalize<S>(a);
        for (Eigen::Index i = 0; i < a.cols(); ++i)
          worst = std::max(worst, ulp_diff(a.col(i), ref.col(i), 1.0));
        return worst;
      },
      kTolUlp);
}

TYPED_TEST(BatchTest, SO3Rotate) {
  using T = TypeParam;
  using S = rigid::SO3<T>;
  for_counts("so3_rotate", [](int n) {
    const Mat<T, 4> q = quaternions<T>(n, 7);
    const Mat<T, 3> p = points<T>(int(q.cols()), 8);
    Mat<T, 3> o(3, q.cols()), o1(3, q.cols());
    rigid::batch::rotate<S>(q, p, o);
    const S one = S::exp(rigid::Vector3<T>(T(-1), T(0.5), T(2)));
    rigid::batch::rotate(one, p, o1);
    double worst = 0;
    for (Eigen::Index i = 0; i < q.cols(); ++i) {
      const rigid::Vector3<T> pi = p.col(i);
      worst = std::max(worst, ulp_diff(o.col(i), Eigen::Map<const S>(q.col(i).data()) * pi, 0.0));
      worst = std::max(worst, ulp_diff(o1.col(i), one * pi, 0.0));
    }
    // In place: the points overwritten by their images.
    Mat<T, 3> inplace = p;
    rigid::batch::rotate(one, inplace, inplace);
    EXPECT_EQ(inplace, o1);
    return worst;
  });
}

TYPED_TEST(BatchTest, SO3MatrixConversions) {
  using T = TypeParam;
  using S = rigid::SO3<T>;
  for_counts("so3_matrix", [](int n) {
    const Mat<T, 4> q = quaternions<T>(n, 9);
    Mat<T, 9> m(9, q.cols());
    rigid::batch::to_matrix<S>(q, m);
    Mat<T, 4> back(4, q.cols()), back_u(4, q.cols());
    rigid::batch::from_matrix<S>(m, back);
    rigid::batch::from_matrix_unchecked<S>(m, back_u);
    double worst = 0;
    for (Eigen::Index i = 0; i < q.cols(); ++i) {
      const rigid::Matrix3<T> r = Eigen::Map<const S>(q.col(i).data()).matrix();
      worst = std::max(worst,
                       ulp_diff(m.col(i), Eigen::Map<const Eigen::Matrix<T, 9, 1>>(r.data()), 1.0));
      worst = std::max(worst, ulp_diff_q(back.col(i), S::from_matrix(r).coeffs()));
      worst = std::max(worst, ulp_diff_q(back_u.col(i), S::from_matrix_unchecked(r).coeffs()));
    }
    return worst;
  });
}

// The pivot ties of the 24 cube rotations (see test_so3's FromMatrixAtPivotTies) through
// the batch factories: 27 columns, so that the register groups and the SoA tail both see them.
TYPED_TEST(BatchTest, SO3FromMatrixAtPivotTies) {
  using T = TypeParam;
  using S = rigid::SO3<T>;
  const auto cube = rigid_test::cube_rotations<T>();
  Mat<T, 9> m(9, 27);
  for (Eigen::Index i = 0; i < m.cols(); ++i)
    m.col(i) = Eigen::Map<const Eigen::Matrix<T, 9, 1>>(cube[std::size_t(i) % 24].data());
  Mat<T, 4> out(4, m.cols()), out_u(4, m.cols());
  rigid::batch::from_matrix<S>(m, out);
  rigid::batch::from_matrix_unchecked<S>(m, out_u);
  for (Eigen::Index i = 0; i < m.cols(); ++i) {
    const rigid::Matrix3<T> r = Eigen::Map<const rigid::Matrix3<T>>(m.col(i).data());
    EXPECT_LE(ulp_diff_q(out.col(i), S::from_matrix(r).coeffs()), kTolSameUlp) << i;
    EXPECT_LE(ulp_diff_q(out_u.col(i), S::from_matrix_unchecked(r).coeffs()), kTolSameUlp) << i;
  }
}

TYPED_TEST(BatchTest, SO3FromMatrixValidates) {
  using T = TypeParam;
  using S = rigid::SO3<T>;
  const Mat<T, 4> q = quaternions<T>(40, 10);
  Mat<T, 9> m(9, q.cols());
  rigid::batch::to_matrix<S>(q, m);
  Mat<T, 4> out(4, q.cols());
  // A reflection in column 21, a non-orthonormal matrix in 33, a NaN in 17: the first bad
  // column is named with the scalar factory's reason.
  Mat<T, 9> bad = m;
  bad.col(21).template segment<3>(6) *= T(-1);
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::batch::from_matrix<S>(bad, out); }, "column 21: rigid::SO3::from_matrix: det R");
  bad.col(17)(4) = std::numeric_limits<T>::quiet_NaN();
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::batch::from_matrix<S>(bad, out); },
      "column 17: rigid::SO3::from_matrix: the matrix has a non-finite");
  Mat<T, 9> skew = m;
  skew.col(33)(0) += T(0.01);
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::batch::from_matrix<S>(skew, out); },
      "column 33: rigid::SO3::from_matrix: the matrix is not orthonormal");
  // Within a loose tolerance the slightly skewed matrix passes and equals the scalar result.
  rigid::batch::from_matrix<S>(skew, out, T(0.1));
  EXPECT_LE(
      ulp_diff_q(out.col(33),
                 S::from_matrix(Eigen::Map<const rigid::Matrix3<T>>(skew.col(33).data()), T(0.1))
                     .coeffs()),
      kTolSameUlp);
}

// ---------------------------------------------------------------------------------------------
// SE3
// ---------------------------------------------------------------------------------------------

TYPED_TEST(BatchTest, SE3ExpLog) {
  using T = TypeParam;
  using P = rigid::SE3<T>;
  for_counts(
      "se3_exp",
      [](int n) {
        const Mat<T, 3> w = rotation_vectors<T>(n, 11);
        Mat<T, 6> xi(6, w.cols());
        xi.bottomRows(3) = w;
        xi.topRows(3) = points<T>(int(w.cols()), 12);
        Mat<T, 7> out(7, w.cols());
        rigid::batch::exp<P>(xi, out);
        double worst = 0;
        for (Eigen::Index i = 0; i < w.cols(); ++i) {
          const P ref = P::exp(rigid::Vector6<T>(xi.col(i)));
          worst = std::max(
              worst, ulp_diff(out.col(i).template head<4>(), ref.coeffs().template head<4>(), 1.0));
          // t = v + a w x v + b w x (w x v): both terms are at most |v| in size (a t, b t^2 <= 1),
          // so the roundings of either side are relative to |v| even where the sum cancels.
          worst = std::max(worst,
                           ulp_diff(out.col(i).template tail<3>(), ref.coeffs().template tail<3>(),
                                    double(xi.col(i).template head<3>().norm())));
        }
        return worst;
      },
      kTolLibmUlp);
  for_counts(
      "se3_log",
      [](int n) {
        const Mat<T, 7> p = poses<T>(quaternions<T>(n, 13), 14);
        Mat<T, 6> xi(6, p.cols());
        rigid::batch::log<P>(p, xi);
        double worst = 0;
        for (Eigen::Index i = 0; i < p.cols(); ++i) {
          const rigid::Vector6<T> ref = Eigen::Map<const P>(p.col(i).data()).log();
          worst =
              std::max(worst, ulp_diff(xi.col(i).template tail<3>(), ref.template tail<3>(), 0.0));
          // v = t - w x t / 2 + cinv w x (w x t): terms up to |t| (|w|/2 <= pi/2, cinv |w|^2 <= 1),
          // so the roundings are relative to |t| even where the sum cancels.
          worst = std::max(worst, ulp_diff(xi.col(i).template head<3>(), ref.template head<3>(),
                                           double(p.col(i).template tail<3>().norm())));
        }
        return worst;
      },
      kTolLibmUlp);
}

TYPED_TEST(BatchTest, SE3ComposeTransform) {
  using T = TypeParam;
  using P = rigid::SE3<T>;
  for_counts("se3_compose_transform", [](int n) {
    const Mat<T, 7> a = poses<T>(quaternions<T>(n, 15), 16),
                    b = poses<T>(quaternions<T>(n, 17), 18);
    const Mat<T, 3> pts = points<T>(int(a.cols()), 19);
    Mat<T, 7> c(7, a.cols()), d(7, a.cols());
    Mat<T, 3> o(3, a.cols()), o1(3, a.cols());
    const P one =
        P::exp((rigid::Vector6<T>() << T(1), T(-2), T(3), T(0.4), T(0.5), T(-0.6)).finished());
    rigid::batch::compose<P>(a, b, c);
    rigid::batch::compose(one, b, d);
    rigid::batch::transform<P>(a, pts, o);
    rigid::batch::transform(one, pts, o1);
    const Mat<T, 3> ref1 = one.transform_points(pts);
    double worst = 0;
    for (Eigen::Index i = 0; i < a.cols(); ++i) {
      const Eigen::Map<const P> x(a.col(i).data()), y(b.col(i).data());
      const P xy = x * y, oy = one * y;
      const rigid::Vector3<T> pi = pts.col(i);
      worst = std::max(worst,
                       ulp_diff(c.col(i).template head<4>(), xy.coeffs().template head<4>(), 1.0));
      // Translations R_a t_b + t_a and points R p + t: sums of terms of sizes |t_b|, |t_a| (|p|,
      // |t|), whose roundings (FMA contraction differs between the vectorised and the scalar
      // code) are relative to those sizes even where the sum cancels.
      const double ta = double(a.col(i).template tail<3>().norm());
      const double tb = double(b.col(i).template tail<3>().norm());
      const double t1 = double(one.translation().norm());
      const double np = double(pi.norm());
      worst = std::max(worst, ulp_diff(c.col(i).template tail<3>(), xy.coeffs().template tail<3>(),
                                       std::max(ta, tb)));
      worst = std::max(worst,
                       ulp_diff(d.col(i).template head<4>(), oy.coeffs().template head<4>(), 1.0));
      worst = std::max(worst, ulp_diff(d.col(i).template tail<3>(), oy.coeffs().template tail<3>(),
                                       std::max(t1, tb)));
      worst = std::max(worst, ulp_diff(o.col(i), x * pi, std::max(ta, np)));
      worst = std::max(worst, ulp_diff(o1.col(i), ref1.col(i), std::max(t1, np)));
    }
    return worst;
  });
}

TYPED_TEST(BatchTest, SE3VectorOfPosesStride8) {
  // A std::vector<SE3<T>> (8 scalars per pose) through as_matrix: outer stride 8, in place.
  using T = TypeParam;
  using P = rigid::SE3<T>;
  static_assert(sizeof(rigid::SO3<T>) == 4 * sizeof(T));
  static_assert(sizeof(P) == 8 * sizeof(T));
  auto g = rigid_test::make_rng(20);
  std::vector<P> v;
  for (int i = 0; i < 37; ++i) v.push_back(P::exp(rigid_test::random_vec<T, 6>(g, 2.0)));
  const std::vector<P> orig = v;
  const P one = v[3];
  rigid::batch::compose(one, rigid::batch::as_matrix(v), rigid::batch::as_matrix(v));
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_LE(ulp_diff(v[i].coeffs(), (one * orig[i]).coeffs(), 1.0), kTolSameUlp) << i;
  // Element-wise, in place as out = a and as out = b (the translation reads a's rotation,
  // which the product overwrites when out is a).
  std::vector<P> u = orig, w2 = orig;
  std::reverse(w2.begin(), w2.end());
  const std::vector<P> w2orig = w2;
  rigid::batch::compose<P>(rigid::batch::as_matrix(u), rigid::batch::as_matrix(w2),
                           rigid::batch::as_matrix(u));
  for (std::size_t i = 0; i < u.size(); ++i)
    EXPECT_LE(ulp_diff(u[i].coeffs(), (orig[i] * w2orig[i]).coeffs(), 1.0), kTolSameUlp) << i;
  u = orig;
  rigid::batch::compose<P>(rigid::batch::as_matrix(u), rigid::batch::as_matrix(w2),
                           rigid::batch::as_matrix(w2));
  for (std::size_t i = 0; i < u.size(); ++i)
    EXPECT_LE(ulp_diff(w2[i].coeffs(), (orig[i] * w2orig[i]).coeffs(), 1.0), kTolSameUlp) << i;
  std::vector<rigid::SO3<T>> r;
  for (int i = 0; i < 21; ++i) r.push_back(rigid::SO3<T>::random(g));
  Mat<T, 3> w(3, 21);
  rigid::batch::log<rigid::SO3<T>>(rigid::batch::as_matrix(r), w);
  for (int i = 0; i < 21; ++i) EXPECT_LE(ulp_diff(w.col(i), r[std::size_t(i)].log(), 0.0), kTolUlp);
  // Points transformed in place by the poses of the vector: 16 columns end exactly on a
  // register group (4 doubles, 8 floats), which stride 8 lets the register path take.
  const std::vector<P> poses16(orig.begin(), orig.begin() + 16);
  Mat<T, 3> pts(3, 16);
  for (int i = 0; i < 16; ++i) pts.col(i) = rigid_test::random_vec<T, 3>(g, 4.0);
  const Mat<T, 3> pts0 = pts;
  rigid::batch::transform<P>(rigid::batch::as_matrix(poses16), pts, pts);
  for (int i = 0; i < 16; ++i) {
    const rigid::Vector3<T> ref = poses16[std::size_t(i)] * rigid::Vector3<T>(pts0.col(i));
    const double size =
        std::max(double(poses16[std::size_t(i)].translation().norm()), double(pts0.col(i).norm()));
    EXPECT_LE(ulp_diff(pts.col(i), ref, size), kTolSameUlp) << i;
  }
}

// ---------------------------------------------------------------------------------------------
// Layout: unaligned starts, strides, in place, size errors
// ---------------------------------------------------------------------------------------------

TYPED_TEST(BatchTest, UnalignedStridedInPlace) {
  using T = TypeParam;
  using S = rigid::SO3<T>;
  const int n = 53;
  const Mat<T, 3> w = rotation_vectors<T>(n, 21).leftCols(n);
  Mat<T, 4> ref(4, n);
  rigid::batch::exp<S>(w, ref);
  // Rotation vectors at an odd offset with outer stride 5, quaternions at offset 1 stride 6.
  std::vector<T> in(std::size_t(5 * n + 1)), out(std::size_t(6 * n + 3));
  using InMap = Eigen::Map<Mat<T, 3>, Eigen::Unaligned, Eigen::OuterStride<>>;
  using OutMap = Eigen::Map<Mat<T, 4>, Eigen::Unaligned, Eigen::OuterStride<>>;
  InMap wi(in.data() + 1, 3, n, Eigen::OuterStride<>(5));
  OutMap qo(out.data() + 1, 4, n, Eigen::OuterStride<>(6));
  wi = w;
  rigid::batch::exp<S>(wi, qo);
  EXPECT_TRUE((Mat<T, 4>(qo) == ref));
  // The padding between the columns is untouched.
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(out[std::size_t(6 * i + 5)], T(0));
    EXPECT_EQ(out[std::size_t(6 * i + 6)], T(0));
  }
  // In place: inverse and normalise over the strided map.
  Mat<T, 4> inv = ref;
  rigid::batch::inverse<S>(inv, inv);
  rigid::batch::inverse<S>(qo, qo);
  EXPECT_TRUE((Mat<T, 4>(qo) == inv));
  // compose in place (out = a, out = b; n = 53: the 4-column groups and the tail): the
  // kernel reads each column before writing it, so the results equal the out-of-place ones.
  const Mat<T, 4> qb = quaternions<T>(n, 22).leftCols(n);
  const S one = S::exp(rigid::Vector3<T>(T(0.1), T(0.2), T(0.3)));
  Mat<T, 4> ab(4, n), oneb(4, n);
  rigid::batch::compose<S>(ref, qb, ab);
  rigid::batch::compose(one, qb, oneb);
  Mat<T, 4> io = ref;
  rigid::batch::compose<S>(io, qb, io);
  EXPECT_TRUE((io == ab));
  io = qb;
  rigid::batch::compose<S>(ref, io, io);
  EXPECT_TRUE((io == ab));
  io = qb;
  rigid::batch::compose(one, io, io);
  EXPECT_TRUE((io == oneb));
  // A block of columns (Ref of a Block, outer stride 4, starting mid-matrix).
  Mat<T, 3> wl(3, n);
  rigid::batch::log<S>(ref.middleCols(5, 20), wl.leftCols(20));
  for (int i = 0; i < 20; ++i)
    EXPECT_LE(ulp_diff(wl.col(i), Eigen::Map<const S>(ref.col(5 + i).data()).log(), 0.0), kTolUlp);
}

TYPED_TEST(BatchTest, SizeMismatchThrows) {
  using T = TypeParam;
  using S = rigid::SO3<T>;
  Mat<T, 3> w(3, 5), p(3, 4);
  Mat<T, 4> q(4, 4);
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::batch::exp<S>(w, q); }, "rigid::batch::exp: the arrays have 5 and 4");
  rigid_test::expect_throws_with<std::invalid_argument>([&] { rigid::batch::rotate<S>(q, w, p); },
                                                        "rigid::batch::rotate");
  Mat<T, 9> m(9, 3);
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::batch::from_matrix<rigid::EulerZXY<T>>(m, p); }, "rigid::batch::from_matrix");
}

// ---------------------------------------------------------------------------------------------
// Euler angles: all twelve sequences
// ---------------------------------------------------------------------------------------------

/// n angle triples of the sequence E: first the locks (be at the lock, 4e-16, 1e-10 and 1e-5
/// away), zeros and +-pi, then random angles (principal, and every eighth far beyond, up to
/// +-20 rad).
template <class E>
Mat<typename E::Scalar, 3> euler_angles(int n, unsigned seed) {
  using T = typename E::Scalar;
  auto g = rigid_test::make_rng(seed);
  const double p = rigid::pi<double>();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<rigid::Vector3<T>> v;
  const double locks[] = {E::is_proper ? 0.0 : p / 2, E::is_proper ? p : -p / 2};
  for (double l : locks)
    for (double d : {0.0, 1e-10, -1e-10, 4e-16, 1e-5})
      v.push_back(rigid::Vector3<T>(T(p * u(g)), T(l + d), T(p * u(g))));
  v.push_back(rigid::Vector3<T>::Zero());
  v.push_back(rigid::Vector3<T>(T(p), T(0.3), T(-p)));
  int i = 0;
  return columns<T, 3>(n, v, g, [&](auto& gen) {
    std::uniform_real_distribution<double> uu(-1.0, 1.0);
    const double be = E::is_proper ? p * (0.5 + 0.5 * uu(gen)) : 0.5 * p * uu(gen);
    const double wide = ++i % 8 == 7 ? 6.5 : 1.0;
    return rigid::Vector3<T>(T(wide * p * uu(gen)), T(be), T(wide * p * uu(gen)));
  });
}

template <class E>
double check_euler(int n) {
  using T = typename E::Scalar;
  const Mat<T, 3> a = euler_angles<E>(n, 30 + unsigned(n));
  const Eigen::Index c = a.cols();
  Mat<T, 4> q(4, c);
  Mat<T, 9> m(9, c);
  rigid::batch::to_quaternion<E>(a, q);
  rigid::batch::to_matrix<E>(a, m);
  // Back: from the (scalar) quaternions and matrices, and from random rotations.
  Mat<T, 4> qs = quaternions<T>(n, 40);
  Mat<T, 4> qin(4, c + qs.cols());
  Mat<T, 9> min(9, c + qs.cols());
  Mat<T, 3> from_q(3, qin.cols()), from_m(3, qin.cols()), from_mu(3, qin.cols());
  double worst = 0;
  for (Eigen::Index i = 0; i < c; ++i) {
    const E e(a(0, i), a(1, i), a(2, i));
    const rigid::Vector4<T> rq = e.to_quaternion().xyzw();
    const rigid::Matrix3<T> rm = e.matrix();
    worst = std::max(worst, ulp_diff(q.col(i), rq, 1.0));
    worst = std::max(worst,
                     ulp_diff(m.col(i), Eigen::Map<const Eigen::Matrix<T, 9, 1>>(rm.data()), 1.0));
    qin.col(i) = rq;
    min.col(i) = Eigen::Map<const Eigen::Matrix<T, 9, 1>>(rm.data());
  }
  for (Eigen::Index i = 0; i < qs.cols(); ++i) {
    qin.col(c + i) = qs.col(i) * T(i % 3 == 0 ? 3.0 : 1.0);  // some not unit
    const rigid::Matrix3<T> r = Eigen::Map<const rigid::SO3<T>>(qs.col(i).data()).matrix();
    min.col(c + i) = Eigen::Map<const Eigen::Matrix<T, 9, 1>>(r.data());
  }
  rigid::batch::from_quaternion<E>(qin, from_q);
  rigid::batch::from_matrix<E>(min, from_m);
  rigid::batch::from_matrix_unchecked<E>(min, from_mu);
  for (Eigen::Index i = 0; i < qin.cols(); ++i) {
    const rigid::Quaternion<T> qi =
        rigid::Quaternion<T>::from_xyzw(qin(0, i), qin(1, i), qin(2, i), qin(3, i));
    const rigid::Matrix3<T> ri = Eigen::Map<const rigid::Matrix3<T>>(min.col(i).data());
    worst = std::max(worst, ulp_diff_angles(from_q.col(i), E::from_quaternion(qi).angles()));
    worst = std::max(worst, ulp_diff_angles(from_m.col(i), E::from_matrix(ri).angles()));
    worst = std::max(worst, ulp_diff_angles(from_mu.col(i), E::from_matrix_unchecked(ri).angles()));
  }
  return worst;
}

template <class T, class... E>
void check_sequences() {
  (for_counts(E::name(), [](int n) { return check_euler<E>(n); }), ...);
}

TYPED_TEST(BatchTest, EulerAllSequences) {
  using T = TypeParam;
  check_sequences<T, rigid::EulerXYZ<T>, rigid::EulerXZY<T>, rigid::EulerYXZ<T>, rigid::EulerYZX<T>,
                  rigid::EulerZXY<T>, rigid::EulerZYX<T>, rigid::EulerXYX<T>, rigid::EulerXZX<T>,
                  rigid::EulerYXY<T>, rigid::EulerYZY<T>, rigid::EulerZXZ<T>, rigid::EulerZYZ<T>>();
}

TYPED_TEST(BatchTest, EulerFromQuaternionValidates) {
  using T = TypeParam;
  using E = rigid::EulerZXY<T>;
  Mat<T, 4> q = quaternions<T>(30, 50);
  Mat<T, 3> a(3, q.cols());
  q.col(19).setZero();
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::batch::from_quaternion<E>(q, a); },
      "rigid::batch::from_quaternion: column 19: rigid::EulerZXY::from_quaternion: expected a "
      "non-zero finite");
  // Non-finite angles give NaN rather than throwing (the kernels are noexcept).
  Mat<T, 3> e = Mat<T, 3>::Zero(3, 2);
  e(1, 1) = std::numeric_limits<T>::infinity();
  Mat<T, 4> out(4, 2);
  rigid::batch::to_quaternion<E>(e, out);
  EXPECT_EQ(out.col(0), rigid::Vector4<T>(0, 0, 0, 1));
  EXPECT_TRUE(out.col(1).hasNaN());
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// SO2 and SE2
// ---------------------------------------------------------------------------------------------

namespace {

/// n angles: first 0, +-1e-300 (0 in float), +-1e-9, +-pi, a hair short of pi either way,
/// beyond 2 pi and beyond the polynomial's domain (1e6: the scalar path), then random in
/// [-20, 20].
template <class T>
Mat<T, 1> planar_angles(int n, unsigned seed) {
  auto g = rigid_test::make_rng(seed);
  const double pi = 3.141592653589793;
  const double special[] = {0,   1e-300,    -1e-300,      1e-9, -1e-9, pi,
                            -pi, pi - 1e-7, -(pi - 1e-7), 7.0,  -9.5,  1e6};
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  Mat<T, 1> m(1, n);
  for (int i = 0; i < n; ++i)
    m(0, i) = T(std::size_t(i) < std::size(special) ? special[std::size_t(i)] : u(g));
  return m;
}

/// n unit complex numbers: the half turn stored with +0 and -0, then exp of planar_angles.
template <class T>
Mat<T, 2> unit_complex(int n, unsigned seed) {
  const Mat<T, 1> t = planar_angles<T>(n, seed);
  Mat<T, 2> m(2, n);
  for (int i = 0; i < n; ++i) m.col(i) = rigid::SO2<T>::exp(t(0, i)).coeffs();
  if (n > 1) m.col(0) << T(-1), T(0);
  if (n > 2) m.col(1) << T(-1), T(-0.0);
  return m;
}

template <class T>
Mat<T, 4> planar_poses(int n, unsigned seed) {
  auto g = rigid_test::make_rng(seed + 1);
  Mat<T, 4> m(4, n);
  m.topRows(2) = unit_complex<T>(n, seed);
  for (int i = 0; i < n; ++i) m.col(i).template tail<2>() = rigid_test::random_vec<T, 2>(g, 5.0);
  return m;
}

// The register levels (rigid::batch::Isa): what this build and CPU support, the level the
// environment chooses (RIGID_BATCH_ISA, read under dispatch; an invalid value leaves the
// kernels at baseline and makes active_isa throw), and set_isa at every level, each of which
// must give the scalar API's results. CTest runs this file's tests once at the default level
// and, where the build dispatches, once more with RIGID_BATCH_ISA=baseline, and this test with
// a value that names no level.
TEST(BatchIsa, LevelsAgreeWithTheScalarApi) {
  using rigid::batch::Isa;
  const Isa best = rigid::batch::supported_isa();
#if defined(__AVX__)
  EXPECT_EQ(best, Isa::avx);
#elif RIGID_DETAIL_DISPATCH
  __builtin_cpu_init();
  EXPECT_EQ(best == Isa::avx, __builtin_cpu_supports("avx") != 0);
#else
  EXPECT_EQ(best, Isa::baseline);
#endif
  const std::string env = std::getenv("RIGID_BATCH_ISA") ? std::getenv("RIGID_BATCH_ISA") : "";
  const bool env_valid = env.empty() || env == "baseline" || (env == "avx" && best == Isa::avx);
  const Isa start = RIGID_DETAIL_DISPATCH && env == "baseline" ? Isa::baseline : best;
  if (RIGID_DETAIL_DISPATCH && !env_valid) {
    rigid_test::expect_throws_with<std::invalid_argument>(
        [] { rigid::batch::active_isa(); },
        "rigid::batch::active_isa: RIGID_BATCH_ISA=" + env + ": expected baseline");
    // The kernels run at baseline meanwhile, and give the scalar's results.
    EXPECT_EQ(rigid::detail::isa_active(), rigid::detail::kIsaBaseline);
    const Mat<double, 4> q = quaternions<double>(9, 13);
    Mat<double, 4> qi(4, 9);
    rigid::batch::inverse<rigid::SO3<double>>(q, qi);
    for (Eigen::Index i = 0; i < q.cols(); ++i)
      EXPECT_EQ(qi.col(i),
                Eigen::Map<const rigid::SO3<double>>(q.col(i).data()).inverse().coeffs());
  } else {
    EXPECT_EQ(rigid::batch::active_isa(), start);
  }

  using S = rigid::SO3<double>;
  const Mat<double, 4> a = quaternions<double>(53, 11), b = quaternions<double>(53, 12);
  for (Isa isa : {Isa::baseline, Isa::avx}) {
    if (isa > best || (!RIGID_DETAIL_DISPATCH && isa != best)) {
      rigid_test::expect_throws_with<std::invalid_argument>(
          [&] { rigid::batch::set_isa(isa); }, std::string("rigid::batch::set_isa: ") +
                                                   (isa == Isa::avx ? "avx" : "baseline") +
                                                   " requested");
      continue;
    }
    rigid::batch::set_isa(isa);
    EXPECT_EQ(rigid::batch::active_isa(), isa);
    Mat<double, 4> c(4, a.cols()), d(4, a.cols());
    Mat<double, 9> m(9, a.cols());
    rigid::batch::compose<S>(a, b, c);
    rigid::batch::to_matrix<S>(a, m);
    rigid::batch::from_matrix<S>(m, d);
    for (Eigen::Index i = 0; i < a.cols(); ++i) {
      const Eigen::Map<const S> x(a.col(i).data()), y(b.col(i).data());
      EXPECT_LE(ulp_diff(c.col(i), (x * y).coeffs(), 1.0), kTolSameUlp) << i;
      const rigid::Matrix3<double> r = x.matrix();
      EXPECT_LE(ulp_diff(m.col(i), Eigen::Map<const Eigen::Matrix<double, 9, 1>>(r.data()), 1.0),
                kTolSameUlp)
          << i;
      EXPECT_LE(ulp_diff(d.col(i), S::from_matrix(r).coeffs(), 1.0), kTolSameUlp) << i;
    }
  }
  rigid::batch::set_isa(start);
  rigid_test::expect_throws_with<std::invalid_argument>(
      [] { rigid::batch::set_isa(static_cast<Isa>(7)); },
      "rigid::batch::set_isa: unknown instruction-set level 7");
}

}  // namespace

TYPED_TEST(BatchTest, SO2ExpLogComposeTransform) {
  using T = TypeParam;
  using R = rigid::SO2<T>;
  // exp and log: the polynomials' sin, cos and atan2 against libm's (kTolLibmUlp; the angle
  // relative to itself, so that tiny angles keep their relative accuracy).
  for_counts(
      "so2_exp_log",
      [](int n) {
        const Mat<T, 1> t = planar_angles<T>(n, 31);
        Mat<T, 2> z(2, n);
        rigid::batch::exp<R>(t, z);
        const Mat<T, 2> zs = unit_complex<T>(n, 32);
        Mat<T, 1> l(1, n);
        rigid::batch::log<R>(zs, l);
        double worst = 0;
        for (int i = 0; i < n; ++i) {
          worst = std::max(worst, ulp_diff(z.col(i), R::exp(t(0, i)).coeffs(), 1.0));
          const T ref = Eigen::Map<const R>(zs.col(i).data()).log();
          worst = std::max(worst, ulp_diff(l.col(i), Eigen::Matrix<T, 1, 1>(ref), 0.0));
        }
        return worst;
      },
      kTolLibmUlp);
  // compose and transform: the scalar's own formulas.
  for_counts("so2_compose_transform", [](int n) {
    const Mat<T, 2> a = unit_complex<T>(n, 33), b = unit_complex<T>(n, 34);
    const Mat<T, 3> p3 = points<T>(n, 35);
    const Mat<T, 2> pts = p3.topRows(2);
    const R one = R::exp(T(0.7));
    Mat<T, 2> c(2, n), o(2, n);
    rigid::batch::compose<R>(a, b, c);
    rigid::batch::transform(one, pts, o);
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Map<const R> x(a.col(i).data()), y(b.col(i).data());
      worst = std::max(worst, ulp_diff(c.col(i), (x * y).coeffs(), 1.0));
      const rigid::Vector2<T> pi = pts.col(i);
      worst = std::max(worst, ulp_diff(o.col(i), one * pi, double(pi.norm())));
    }
    return worst;
  });
  // In place, and a 1xN row of angles that is a block of a larger matrix.
  Mat<T, 2> z = unit_complex<T>(50, 36);
  const Mat<T, 2> z0 = z;
  rigid::batch::compose<R>(z, z0, z);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Map<const R> x(z0.col(i).data());
    EXPECT_LE(ulp_diff(z.col(i), (x * x).coeffs(), 1.0), kTolSameUlp) << i;
  }
  Mat<T, 3> wide = points<T>(50, 37);
  Mat<T, 2> zw(2, 50);
  rigid::batch::exp<R>(wide.row(1), zw);
  for (int i = 0; i < 50; ++i)
    EXPECT_LE(ulp_diff(zw.col(i), R::exp(wide(1, i)).coeffs(), 1.0), kTolLibmUlp) << i;
  std::vector<R> v(9, R::exp(T(0.25)));
  rigid::batch::compose<R>(rigid::batch::as_matrix(v), rigid::batch::as_matrix(v),
                           rigid::batch::as_matrix(v));
  EXPECT_LE(ulp_diff(v[8].coeffs(), R::exp(T(0.5)).coeffs(), 1.0), 4.0);
  Mat<T, 1> bad(1, 3);
  Mat<T, 2> out(2, 4);
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::batch::exp<R>(bad, out); }, "rigid::batch::exp: the arrays have 3 and 4");
}

TYPED_TEST(BatchTest, SE2ExpLogComposeTransform) {
  using T = TypeParam;
  using P = rigid::SE2<T>;
  for_counts(
      "se2_exp_log",
      [](int n) {
        const Mat<T, 1> w = planar_angles<T>(n, 41);
        Mat<T, 3> xi(3, n);
        xi.row(2) = w;
        xi.topRows(2) = points<T>(n, 42).topRows(2);
        Mat<T, 4> e(4, n);
        rigid::batch::exp<P>(xi, e);
        const Mat<T, 4> p = planar_poses<T>(n, 43);
        Mat<T, 3> l(3, n);
        rigid::batch::log<P>(p, l);
        double worst = 0;
        for (int i = 0; i < n; ++i) {
          const P ref = P::exp(rigid::Vector3<T>(xi.col(i)));
          worst = std::max(
              worst, ulp_diff(e.col(i).template head<2>(), ref.coeffs().template head<2>(), 1.0));
          // t = V v: both terms of each component are at most |v| (|a|, |b| <= 1), so the
          // roundings are relative to |v| where the sum cancels.
          worst =
              std::max(worst, ulp_diff(e.col(i).template tail<2>(), ref.coeffs().template tail<2>(),
                                       double(xi.col(i).template head<2>().norm())));
          const rigid::Vector3<T> lr = Eigen::Map<const P>(p.col(i).data()).log();
          worst = std::max(worst, ulp_diff(l.row(2).col(i), lr.template tail<1>(), 0.0));
          // v = V^-1 t: terms up to (pi/2) |t|.
          worst = std::max(worst, ulp_diff(l.col(i).template head<2>(), lr.template head<2>(),
                                           double(p.col(i).template tail<2>().norm())));
        }
        return worst;
      },
      kTolLibmUlp);
  for_counts("se2_compose_transform", [](int n) {
    const Mat<T, 4> a = planar_poses<T>(n, 44), b = planar_poses<T>(n, 45);
    const Mat<T, 2> pts = points<T>(n, 46).topRows(2);
    const P one = P::exp(rigid::Vector3<T>(T(1), T(-2), T(0.4)));
    Mat<T, 4> c(4, n);
    Mat<T, 2> o(2, n);
    rigid::batch::compose<P>(a, b, c);
    rigid::batch::transform(one, pts, o);
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Map<const P> x(a.col(i).data()), y(b.col(i).data());
      const P xy = x * y;
      worst = std::max(worst,
                       ulp_diff(c.col(i).template head<2>(), xy.coeffs().template head<2>(), 1.0));
      const double ta = double(a.col(i).template tail<2>().norm());
      const double tb = double(b.col(i).template tail<2>().norm());
      worst = std::max(worst, ulp_diff(c.col(i).template tail<2>(), xy.coeffs().template tail<2>(),
                                       std::max(ta, tb)));
      const rigid::Vector2<T> pi = pts.col(i);
      worst =
          std::max(worst, ulp_diff(o.col(i), one * pi,
                                   std::max(double(one.translation().norm()), double(pi.norm()))));
    }
    return worst;
  });
  // A std::vector<SE2> in place.
  std::vector<P> v(19, P::exp(rigid::Vector3<T>(T(0.5), T(0.25), T(0.125))));
  const P v0 = v[0];
  rigid::batch::compose<P>(rigid::batch::as_matrix(v), rigid::batch::as_matrix(v),
                           rigid::batch::as_matrix(v));
  EXPECT_LE(ulp_diff(v[18].coeffs(), (v0 * v0).coeffs(), 1.0), kTolSameUlp);
  Mat<T, 3> bad(3, 3);
  Mat<T, 4> out(4, 2);
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::batch::exp<P>(bad, out); }, "rigid::batch::exp: the arrays have 3 and 2");
}
