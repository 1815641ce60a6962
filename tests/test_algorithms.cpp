// Tests of rigid/average.hpp and rigid/align.hpp.
//
// Expected values come from SciPy 1.10 (tests/data/mean_scipy.csv and
// align_vectors_scipy.csv, written by tests/data/gen_algorithms_scipy.py), from Eigen's own
// umeyama on the same inputs, and from the mathematics: invariances of the means, the
// stationarity condition sum w_i log(mu^-1 X_i) = 0 of the Karcher mean evaluated in long
// double, symmetric sets whose mean is known, noiseless point sets built in long double.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rigid/rigid.hpp"
#include "test_util.hpp"

namespace {

using rigid_test::eps;
using rigid_test::expect_throws_with;
using rigid_test::make_rng;
using LD = long double;

// ---------------------------------------------------------------------------------------------
// Reference data: rows `case,role,v0..v8`.
// ---------------------------------------------------------------------------------------------
struct Row {
  std::string role;
  std::vector<double> v;
};
using Cases = std::map<int, std::vector<Row>>;

Cases load_cases(const std::string& file) {
  Cases cases;
  std::ifstream in(std::string(RIGID_TEST_DATA_DIR) + "/" + file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    const int id = std::stoi(cell);
    Row row;
    std::getline(ss, row.role, ',');
    while (std::getline(ss, cell, ','))
      if (!cell.empty()) row.v.push_back(std::stod(cell));
    cases[id].push_back(row);
  }
  return cases;
}

template <class T>
rigid::SO3<T> so3_xyzw(const std::vector<double>& v) {
  return rigid::SO3<T>::from_quaternion(
      rigid::Quaternion<T>::from_xyzw(T(v[0]), T(v[1]), T(v[2]), T(v[3])));
}

/// Angle between two rotations in long double.
template <class T>
LD angle_between(const rigid::SO3<T>& a, const rigid::SO3<T>& b) {
  return rigid::distance(a.template cast<LD>(), b.template cast<LD>());
}

/// sum w_i log(mu^-1 X_i) in long double: zero at the Karcher mean.
template <class G>
auto karcher_gradient(const std::vector<G>& x, const std::vector<typename G::Scalar>& w,
                      const G& mu) {
  using GL = decltype(mu.template cast<LD>());
  typename GL::Tangent g = GL::Tangent::Zero();
  const GL mi = mu.template cast<LD>().inverse();
  for (std::size_t i = 0; i < x.size(); ++i)
    g += (w.empty() ? LD(1) : LD(w[i])) * (mi * x[i].template cast<LD>()).log();
  return g;
}

template <class T>
class AlgoTest : public ::testing::Test {};
TYPED_TEST_SUITE(AlgoTest, rigid_test::Scalars);

// ---------------------------------------------------------------------------------------------
// Chordal mean.
// ---------------------------------------------------------------------------------------------

// SciPy's Rotation.mean on 36 sets (1 to 40 rotations, spreads up to 2.5 rad, weighted or
// not, random quaternion signs). The eigenvector is determined to eps * lambda_max / gap;
// the sets are well separated, so 1e-12 rad in double and 1e-5 in float (inputs rounded).
TYPED_TEST(AlgoTest, ChordalMeanMatchesScipy) {
  using T = TypeParam;
  const Cases cases = load_cases("mean_scipy.csv");
  ASSERT_EQ(cases.size(), 36U);
  for (const auto& [id, rows] : cases) {
    std::vector<rigid::SO3<T>> r;
    std::vector<T> w;
    rigid::SO3<T> expected;
    for (const Row& row : rows) {
      if (row.role == "in") {
        r.push_back(so3_xyzw<T>(row.v));
        w.push_back(T(row.v[4]));
      } else {
        expected = so3_xyzw<T>(row.v);
      }
    }
    const rigid::SO3<T> m = rigid::mean(r, w);
    const LD tol = std::is_same_v<T, float> ? 1e-5L : 1e-12L;
    EXPECT_LT(angle_between(m, expected), tol) << "case " << id;
    EXPECT_GE(m.coeffs()(3), T(0));
    // The batch 4 x N layout gives the same mean.
    Eigen::Matrix<T, 4, Eigen::Dynamic> q(4, static_cast<Eigen::Index>(r.size()));
    for (std::size_t i = 0; i < r.size(); ++i) q.col(static_cast<Eigen::Index>(i)) = r[i].coeffs();
    EXPECT_LT(angle_between(rigid::mean(q, w), expected), tol) << "case " << id;
  }
}

// The mean of one rotation, of X and X, and of k copies is X; sign flips change nothing; the
// chordal mean is bi-invariant: mean(A X_i B) = A mean(X_i) B.
TYPED_TEST(AlgoTest, ChordalMeanIdentities) {
  using T = TypeParam;
  auto g = make_rng(3);
  for (int n = 0; n < 50; ++n) {
    const auto x = rigid::SO3<T>::random(g);
    EXPECT_LT(angle_between(rigid::mean(std::vector<rigid::SO3<T>>{x}), x), 8 * eps<T>());
    EXPECT_LT(angle_between(rigid::mean(std::vector<rigid::SO3<T>>{x, x, x}), x), 8 * eps<T>());

    std::vector<rigid::SO3<T>> set;
    std::vector<T> w;
    Eigen::Matrix<T, 4, Eigen::Dynamic> q(4, 7), q_flipped(4, 7);
    for (int i = 0; i < 7; ++i) {
      set.push_back(x * rigid::SO3<T>::exp(rigid_test::random_vec<T, 3>(g, 0.8)));
      w.push_back(T(0.5 + i));
      q.col(i) = set.back().coeffs();
      q_flipped.col(i) = (i % 2 ? T(-1) : T(1)) * set.back().coeffs();
    }
    const auto m = rigid::mean(set, w);
    // K = sum w q q^T is the same matrix whatever the signs: the same eigenvector, exactly.
    EXPECT_EQ(rigid::mean(q_flipped, w).coeffs(), rigid::mean(q, w).coeffs());
    const auto a = rigid::SO3<T>::random(g);
    const auto b = rigid::SO3<T>::random(g);
    std::vector<rigid::SO3<T>> moved;
    for (const auto& s : set) moved.push_back(a * s * b);
    EXPECT_LT(angle_between(rigid::mean(moved, w), a * m * b), 64 * eps<T>());
  }
}

// Ill-posed input names its problem; the try_ forms return nothing.
TYPED_TEST(AlgoTest, ChordalMeanRejectsIllPosedInput) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  const std::vector<R> none;
  const std::vector<R> two{R::identity(), R::rot_z(T(0.3))};
  expect_throws_with<std::invalid_argument>([&] { rigid::mean(none); }, "at least one");
  expect_throws_with<std::invalid_argument>([&] { rigid::mean(two, {T(0), T(0)}); }, "all zero");
  expect_throws_with<std::invalid_argument>(
      [&] {
        rigid::mean(two, {T(1), T(-1)});
      },
      "non-negative");
  expect_throws_with<std::invalid_argument>([&] { rigid::mean(two, {T(1)}); }, "one per element");
  // Two rotations half a turn apart (orthogonal quaternions) and the four half turns of the
  // Klein group: the largest eigenvalue of K is double.
  const std::vector<R> antipodal{R::identity(), R::rot_x(rigid::pi<T>())};
  expect_throws_with<std::domain_error>([&] { rigid::mean(antipodal); }, "not unique");
  const std::vector<R> klein{R::identity(), R::rot_x(rigid::pi<T>()), R::rot_y(rigid::pi<T>()),
                             R::rot_z(rigid::pi<T>())};
  expect_throws_with<std::domain_error>([&] { rigid::mean(klein); }, "not unique");
  expect_throws_with<std::domain_error>([&] { rigid::karcher_mean(antipodal); }, "not unique");
  Eigen::Matrix<T, 4, 2> q;
  q.setZero();
  q(3, 0) = T(1);
  expect_throws_with<std::invalid_argument>([&] { rigid::mean(q); }, "non-zero finite");
  EXPECT_FALSE(rigid::try_mean(none).has_value());
  EXPECT_FALSE(rigid::try_mean(antipodal).has_value());
  EXPECT_FALSE(rigid::try_mean(q).has_value());
  EXPECT_FALSE(rigid::try_karcher_mean(klein).has_value());
  EXPECT_TRUE(rigid::try_mean(two).has_value());
  // An unequal weighting of the antipodal pair has a unique mean: the heavier rotation.
  EXPECT_LT(angle_between(rigid::mean(antipodal, {T(1), T(2)}), antipodal[1]), 8 * eps<T>());
}

// ---------------------------------------------------------------------------------------------
// Karcher mean.
// ---------------------------------------------------------------------------------------------

/// sum w_i distance(mu, X_i)^2 in long double: the cost the Karcher mean minimises.
template <class T>
LD karcher_cost(const std::vector<rigid::SO3<T>>& x, const rigid::SO3<LD>& mu) {
  LD c = 0;
  for (const auto& xi : x) c += std::pow(rigid::distance(mu, xi.template cast<LD>()), 2);
  return c;
}

// Sets symmetric about C (C exp(v_k) and C exp(-v_k), weighted, angles up to 1.5 rad inside
// the ball where the mean is unique) have the mean C. Sets spread up to 3 rad from C in
// random directions: the result is a stationary point (the gradient vanishes to rounding) and
// a minimum (every step of 1e-3 rad away raises the cost).
TYPED_TEST(AlgoTest, KarcherMeanSo3ConvergesFromSpreadInputs) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = make_rng(5);
  std::uniform_real_distribution<double> angle(0.0, 3.0);
  for (int n = 0; n < 30; ++n) {
    const R c = R::random(g);
    std::vector<R> set;
    std::vector<T> w;
    for (int k = 0; k < 4; ++k) {
      const rigid::Vector3<T> v = rigid_test::random_unit<T>(g) * T(0.3 + 0.3 * k + 0.3);
      set.push_back(c * R::exp(v));
      set.push_back(c * R::exp(-v));
      w.push_back(T(1 + k));
      w.push_back(T(1 + k));
    }
    const auto r = rigid::karcher_mean(set, w);
    EXPECT_LT(angle_between(r.mean, c), 64 * eps<T>()) << "set " << n;
    EXPECT_GE(r.iterations, 1);
    EXPECT_LE(r.iterations, 50);
    EXPECT_LE(r.last_step, rigid::default_tolerance<T>());

    std::vector<R> spread;
    for (int k = 0; k < 12; ++k)
      spread.push_back(c * R::exp(rigid_test::random_unit<T>(g) * T(angle(g))));
    const auto s = rigid::karcher_mean(spread);
    EXPECT_LT(karcher_gradient(spread, {}, s.mean).norm(), 64 * 12 * eps<T>()) << "set " << n;
    const auto mu = s.mean.template cast<LD>();
    const LD cost = karcher_cost(spread, mu);
    for (int k = 0; k < 6; ++k) {
      const rigid::Vector3<LD> d = rigid::Vector3<LD>::Unit(k / 2) * (k % 2 ? LD(-1e-3) : LD(1e-3));
      EXPECT_GT(karcher_cost(spread, mu * rigid::SO3<LD>::exp(d)), cost) << "set " << n;
    }
    // The batch layout gives the same mean.
    Eigen::Matrix<T, 4, Eigen::Dynamic> q(4, 12);
    for (int k = 0; k < 12; ++k) q.col(k) = spread[static_cast<std::size_t>(k)].coeffs();
    EXPECT_LT(angle_between(rigid::karcher_mean(q).mean, s.mean), 16 * eps<T>());
  }
}

// Two rotations: the geodesic midpoint R1 exp(log(R1^-1 R2) / 2); weights 1 and 3: the point
// a quarter of the way from R2 back to R1. One element: itself. Bi-invariance.
TYPED_TEST(AlgoTest, KarcherMeanSo3Identities) {
  using T = TypeParam;
  using R = rigid::SO3<T>;
  auto g = make_rng(6);
  for (int n = 0; n < 50; ++n) {
    const R r1 = R::random(g);
    const R r2 = r1 * R::exp(rigid_test::random_unit<T>(g) * T(0.1 + 2.9 * n / 50.0));
    const auto d = (r1.inverse() * r2).log();
    EXPECT_LT(
        angle_between(rigid::karcher_mean(std::vector<R>{r1, r2}).mean, r1 * R::exp(d / T(2))),
        32 * eps<T>());
    EXPECT_LT(angle_between(rigid::karcher_mean(std::vector<R>{r1, r2}, {T(1), T(3)}).mean,
                            r1 * R::exp(d * T(0.75))),
              32 * eps<T>());
    EXPECT_LT(angle_between(rigid::karcher_mean(std::vector<R>{r1}).mean, r1), 8 * eps<T>());
    const R a = R::random(g), b = R::random(g);
    std::vector<R> set, moved;
    for (int k = 0; k < 5; ++k) {
      set.push_back(r1 * R::exp(rigid_test::random_vec<T, 3>(g, 1.0)));
      moved.push_back(a * set.back() * b);
    }
    EXPECT_LT(angle_between(rigid::karcher_mean(moved).mean, a * rigid::karcher_mean(set).mean * b),
              64 * eps<T>());
  }
}

// SE3: bi-invariance, the stationarity condition, a symmetric set, the iteration limit.
TYPED_TEST(AlgoTest, KarcherMeanSe3) {
  using T = TypeParam;
  using P = rigid::SE3<T>;
  auto g = make_rng(7);
  for (int n = 0; n < 30; ++n) {
    const P c = P::random(g, T(3));
    std::vector<P> set, sym, moved;
    std::vector<T> w;
    const P a = P::random(g, T(2)), b = P::random(g, T(2));
    for (int k = 0; k < 6; ++k) {
      const rigid::Vector6<T> xi = rigid_test::random_vec<T, 6>(g, 1.0);
      set.push_back(c * P::exp(xi));
      moved.push_back(a * set.back() * b);
      w.push_back(T(0.5 + k));
      sym.push_back(c * P::exp(xi * T(0.7)));
      sym.push_back(c * P::exp(-xi * T(0.7)));
    }
    const auto m = rigid::karcher_mean(set, w);
    const LD tol = 512 * eps<T>();
    EXPECT_LT(karcher_gradient(set, w, m.mean).norm(), tol);
    const auto mm = rigid::karcher_mean(moved, w);
    EXPECT_LT(((a * m.mean * b).inverse() * mm.mean).log().norm(), tol);
    const auto s = rigid::karcher_mean(sym);
    EXPECT_LT((c.inverse() * s.mean).log().norm(), tol);
    rigid::KarcherOptions<T> one;
    one.max_iterations = 1;
    one.tolerance = T(0);
    expect_throws_with<std::domain_error>([&] { rigid::karcher_mean(sym, {}, one); },
                                          "did not converge");
    EXPECT_FALSE(rigid::try_karcher_mean(sym, {}, one).has_value());
  }
}

// ---------------------------------------------------------------------------------------------
// align_vectors against SciPy.
// ---------------------------------------------------------------------------------------------

// 30 problems (2 to 50 vectors, noise 0 to 0.3, weighted or not). The rotation to 1e-12 rad;
// rssd: SciPy computes it as sqrt(sum w (|a|^2 + |b|^2) - 2 sum s), whose square carries an
// absolute error of eps times that sum, so the squares agree to 1e-13 of it; the
// sensitivity (a smooth function of B) to 1e-10 relative.
TEST(AlignVectors, MatchesScipy) {
  const Cases cases = load_cases("align_vectors_scipy.csv");
  ASSERT_EQ(cases.size(), 30U);
  for (const auto& [id, rows] : cases) {
    std::vector<Eigen::Vector3d> av, bv;
    std::vector<double> w;
    rigid::SO3d rot;
    double rssd = 0;
    Eigen::Matrix3d sens;
    for (const Row& row : rows) {
      if (row.role == "a") {
        av.emplace_back(row.v[0], row.v[1], row.v[2]);
        w.push_back(row.v[3]);
      } else if (row.role == "b") {
        bv.emplace_back(row.v[0], row.v[1], row.v[2]);
      } else if (row.role == "rot") {
        rot = so3_xyzw<double>(row.v);
      } else if (row.role == "rssd") {
        rssd = row.v[0];
      } else {
        for (int k = 0; k < 9; ++k) sens(k / 3, k % 3) = row.v[static_cast<std::size_t>(k)];
      }
    }
    rigid::Matrix3X<double> a(3, static_cast<Eigen::Index>(av.size())), b(3, a.cols());
    double scale = 0;
    for (Eigen::Index i = 0; i < a.cols(); ++i) {
      a.col(i) = av[static_cast<std::size_t>(i)];
      b.col(i) = bv[static_cast<std::size_t>(i)];
      scale += w[static_cast<std::size_t>(i)] * (a.col(i).squaredNorm() + b.col(i).squaredNorm());
    }
    const auto r = rigid::align_vectors(a, b, w);
    EXPECT_GE(r.rank, 2) << "case " << id;
    EXPECT_LT(angle_between(r.rotation, rot), 1e-12L) << "case " << id;
    EXPECT_NEAR(r.rssd * r.rssd, rssd * rssd, 1e-13 * scale) << "case " << id;
    EXPECT_LT(rigid_test::rel_err(r.sensitivity, sens), 1e-10L) << "case " << id;
  }
}

// One vector: the minimal rotation of b onto a, flagged rank 1 with the free axis a / |a|.
// Two independent noiseless vectors determine the rotation exactly.
TYPED_TEST(AlgoTest, AlignVectorsSingleAndExactlyDetermined) {
  using T = TypeParam;
  auto g = make_rng(8);
  for (int n = 0; n < 50; ++n) {
    const rigid::Vector3<T> a = rigid_test::random_vec<T, 3>(g, 2.0);
    const rigid::Vector3<T> b = rigid_test::random_vec<T, 3>(g, 2.0);
    const auto r = rigid::align_vectors(a, b);
    EXPECT_EQ(r.rank, 1);
    EXPECT_TRUE(r.degenerate());
    EXPECT_LT(rigid_test::rel_err(r.null_direction.cwiseAbs(), a.normalized().cwiseAbs()),
              16 * eps<T>());
    EXPECT_LT(rigid_test::rel_err(r.rotation * b.normalized(), a.normalized()), 16 * eps<T>());
    const LD angle = std::acos(std::clamp(LD(a.normalized().dot(b.normalized())), LD(-1), LD(1)));
    EXPECT_NEAR(double(r.rotation.angle()), double(angle), double(1e3L * eps<T>()));
    EXPECT_TRUE(std::isinf(r.sensitivity(0, 0)));

    const auto rot = rigid::SO3<T>::random(g);
    Eigen::Matrix<T, 3, 2> bb, aa;
    bb.col(0) = rigid_test::random_vec<T, 3>(g, 1.0);
    bb.col(1) = rigid_test::random_vec<T, 3>(g, 1.0);
    for (int k = 0; k < 2; ++k)
      aa.col(k) = (rot.template cast<LD>() * bb.col(k).template cast<LD>()).template cast<T>();
    const auto e = rigid::align_vectors(aa, bb);
    EXPECT_GE(e.rank, 2);
    EXPECT_LT(angle_between(e.rotation, rot), 1e3 * eps<T>());
  }
  Eigen::Matrix<T, 3, 2> z = Eigen::Matrix<T, 3, 2>::Zero();
  expect_throws_with<std::domain_error>([&] { rigid::align_vectors(z, z); }, "not unique");
  EXPECT_EQ(rigid::try_align_vectors(z, z)->rank, 0);
}

// ---------------------------------------------------------------------------------------------
// align_points.
// ---------------------------------------------------------------------------------------------

/// n points with coordinates uniform in [-s, s], from the seeded generator.
template <class T, class G>
rigid::Matrix3X<T> random_points(G& g, Eigen::Index n, double s = 1.0) {
  rigid::Matrix3X<T> a(3, n);
  for (Eigen::Index i = 0; i < n; ++i) a.col(i) = rigid_test::random_vec<T, 3>(g, s);
  return a;
}

/// b = s R a + t computed in long double, rounded to T.
template <class T>
rigid::Matrix3X<T> apply_ld(const rigid::SE3<T>& pose, T s, const rigid::Matrix3X<T>& a) {
  const auto m = pose.rotation().template cast<LD>().matrix();
  const auto t = pose.translation().template cast<LD>();
  rigid::Matrix3X<T> b(3, a.cols());
  for (Eigen::Index i = 0; i < a.cols(); ++i)
    b.col(i) = (LD(s) * (m * a.col(i).template cast<LD>()) + t).template cast<T>();
  return b;
}

// Eigen::umeyama on the same inputs (10 to 1000 points, noise, with and without scale,
// coordinates up to 1e6): the same 4x4 transform to 1e-12 of its scale.
TEST(AlignPoints, MatchesEigenUmeyama) {
  auto g = make_rng(9);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (double coord : {1.0, 1e3, 1e6}) {
    for (int n : {3, 10, 100, 1000}) {
      for (bool scaled : {false, true}) {
        const rigid::Matrix3X<double> a = random_points<double>(g, n, coord);
        const auto pose = rigid::SE3d::random(g, coord);
        rigid::Matrix3X<double> b = apply_ld(pose, scaled ? 1.7 : 1.0, a);
        for (Eigen::Index i = 0; i < n; ++i)
          for (int k = 0; k < 3; ++k) b(k, i) += 0.01 * coord * noise(g);
        const auto r = rigid::align_points(a, b, {}, scaled);
        const Eigen::Matrix4d e = Eigen::umeyama(a, b, scaled);
        Eigen::Matrix4d ours = r.pose.matrix();
        ours.topLeftCorner<3, 3>() *= r.scale;
        EXPECT_LT((ours.topLeftCorner<3, 3>() - e.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(),
                  1e-12);
        EXPECT_LT((ours.col(3) - e.col(3)).cwiseAbs().maxCoeff(), 1e-12 * coord);
        // The similarity member is the same transform as Eigen's.
        const Eigen::Matrix4d sim = r.sim3.matrix();
        EXPECT_LT((sim.topLeftCorner<3, 3>() - e.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(),
                  1e-12);
        EXPECT_LT((sim.col(3) - e.col(3)).cwiseAbs().maxCoeff(), 1e-12 * coord);
        EXPECT_EQ(r.sim3.scale(), r.scale);
        EXPECT_GE(r.rank, 2);
        // The RMS from the residuals under Eigen's transform.
        double sum2 = 0;
        for (Eigen::Index i = 0; i < n; ++i)
          sum2 += (e.topLeftCorner<3, 3>() * a.col(i) + e.topRightCorner<3, 1>() - b.col(i))
                      .squaredNorm();
        EXPECT_NEAR(r.rms, std::sqrt(sum2 / n), 1e-10 * coord);
      }
    }
  }
}

// Noiseless sets (random, planar, 1e6 offsets) give back the motion: to a few ulp of the
// inputs' rounding. Integer weights equal duplicated points.
TYPED_TEST(AlgoTest, AlignPointsRecoversNoiselessMotion) {
  using T = TypeParam;
  auto g = make_rng(10);
  for (int n = 0; n < 40; ++n) {
    const auto pose = rigid::SE3<T>::random(g, T(2));
    rigid::Matrix3X<T> a = random_points<T>(g, 20);
    if (n % 2) a.row(2).setZero();  // planar
    const auto r = rigid::align_points(a, apply_ld(pose, T(1), a));
    EXPECT_GE(r.rank, 2);
    EXPECT_LT(angle_between(rigid::SO3<T>(r.pose.rotation()), rigid::SO3<T>(pose.rotation())),
              32 * eps<T>());
    EXPECT_LT(rigid_test::rel_err(r.pose.translation(), pose.translation()), 64 * eps<T>());
    EXPECT_LT(r.rms, 16 * eps<T>());
    const auto s = rigid::align_points(a, apply_ld(pose, T(0.25), a), {}, true);
    EXPECT_NEAR(double(s.scale), 0.25, 32 * double(eps<T>()));

    // Weights 1, 2, 3 equal one, two and three copies.
    // Well-spread points and a perturbed image (singular values far apart: a well-posed fit).
    rigid::Matrix3X<T> p(3, 3), noise(3, 3);
    p << T(2), T(0), T(-1), T(0), T(3), T(1), T(1), T(-1), T(4);
    noise << T(0.05), T(-0.03), T(0.02), T(-0.01), T(0.04), T(0.03), T(0.02), T(0.01), T(-0.05);
    const rigid::Matrix3X<T> q = apply_ld(pose, T(0.5), p) + noise;
    rigid::Matrix3X<T> pd(3, 6), qd(3, 6);
    pd << p.col(0), p.col(1), p.col(1), p.col(2), p.col(2), p.col(2);
    qd << q.col(0), q.col(1), q.col(1), q.col(2), q.col(2), q.col(2);
    const auto rw = rigid::align_points(p, q, {T(1), T(2), T(3)}, true);
    const auto rd = rigid::align_points(pd, qd, {}, true);
    EXPECT_LT(angle_between(rigid::SO3<T>(rw.pose.rotation()), rigid::SO3<T>(rd.pose.rotation())),
              256 * eps<T>());
    EXPECT_NEAR(double(rw.rms), double(rd.rms), 256 * double(eps<T>()));
  }
  // 1e6 offsets with unit spread: the inputs' own rounding (ulp(1e6) = 1.2e-10 in double)
  // bounds what any method can recover; double gets within a few of it.
  if (std::is_same_v<T, double>) {
    const auto pose = rigid::SE3<T>::random(g, T(1e6));
    rigid::Matrix3X<T> a = random_points<T>(g, 50);
    a.colwise() += rigid::Vector3<T>(T(1e6), T(-2e6), T(3e6));
    const auto r = rigid::align_points(a, apply_ld(pose, T(1), a));
    EXPECT_LT(angle_between(rigid::SO3<T>(r.pose.rotation()), rigid::SO3<T>(pose.rotation())),
              1e-9L);
  }
}

// Ill-conditioned sets: nearly collinear (spread ratios down to 3e-4, the line in a random
// direction), nearly planar, 1e6-scale coordinates, 1e6 offsets of a unit spread. With H the
// centred cross-covariance and s0 >= s1 >= |s2| its sign-corrected singular values, Horn's
// matrix has the eigenvalue gap 2 (s1 + s2) below its largest, 2 (s0 + s1 + s2), so the
// optimal rotation is determined to eps k with k = s0 / (s1 + s2) (and to eps k |offset| /
// spread when the centring loses digits): align_points stays within 8 eps k of the optimum,
// computed by Eigen::umeyama in long double on the same double input, and as close to Eigen's
// umeyama in double, which reaches the same bound by an SVD.
TEST(AlignPoints, IllConditionedSetsMeetTheConditioningBound) {
  auto g = make_rng(13);
  std::normal_distribution<double> noise(0.0, 1.0);
  struct Shape {
    double sx, sy, sz, offset;
  };
  std::vector<Shape> shapes;
  for (double d : {1e-1, 1e-2, 3e-3, 1e-3, 3e-4}) shapes.push_back({1.0, d, d, 0.0});
  for (double d : {1e-2, 1e-4, 1e-6}) shapes.push_back({1.0, 1.0, d, 0.0});
  shapes.push_back({1e6, 1e6, 1e6, 0.0});
  shapes.push_back({1e6, 1e3, 1e3, 0.0});
  shapes.push_back({1.0, 1.0, 1.0, 1e6});
  shapes.push_back({1.0, 1e-2, 1e-2, 1e6});
  for (const Shape& sh : shapes) {
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::Index n = 40;
      rigid::Matrix3X<double> a = random_points<double>(g, n);
      a.row(0) *= sh.sx;
      a.row(1) *= sh.sy;
      a.row(2) *= sh.sz;
      a = rigid::SO3d::random(g).matrix() * a;
      a.colwise() += rigid::Vector3<double>(1, -2, 3) * sh.offset;
      const auto pose = rigid::SE3d::random(g, 2.0);
      rigid::Matrix3X<double> b = apply_ld(pose, 1.0, a);
      for (Eigen::Index i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) b(k, i) += 1e-3 * sh.sz * noise(g);
      const auto r = rigid::align_points(a, b);

      using ML = Eigen::Matrix<LD, 3, Eigen::Dynamic>;
      const ML al = a.cast<LD>(), bl = b.cast<LD>();
      const Eigen::Matrix<LD, 4, 4> e = Eigen::umeyama(al, bl, false);
      const rigid::SO3<LD> opt = rigid::SO3<LD>::from_matrix(e.topLeftCorner<3, 3>().eval());
      const Eigen::Matrix<LD, 3, 1> ma = al.rowwise().mean(), mb = bl.rowwise().mean();
      const Eigen::Matrix<LD, 3, 3> h = (bl.colwise() - mb) * (al.colwise() - ma).transpose();
      const Eigen::JacobiSVD<Eigen::Matrix<LD, 3, 3>> svd(h);
      const auto sv = svd.singularValues();
      const LD k = sv(0) / (sv(1) + sv(2));
      const LD spread = std::max({sh.sx, sh.sy, sh.sz});
      const LD bound = 8 * LD(eps<double>()) * k * (1 + LD(sh.offset) / spread);

      const LD err = rigid::distance(rigid::SO3<LD>(r.pose.rotation().cast<LD>()), opt);
      EXPECT_LT(err, bound) << "spread " << sh.sx << " " << sh.sy << " " << sh.sz << " offset "
                            << sh.offset << " k " << double(k);
      const Eigen::Matrix4d ed = Eigen::umeyama(a, b, false);
      const LD err_eigen =
          rigid::distance(rigid::SO3<LD>(r.pose.rotation().cast<LD>()),
                          rigid::SO3<LD>::from_matrix(ed.topLeftCorner<3, 3>().cast<LD>().eval()));
      EXPECT_LT(err_eigen, 2 * bound);
    }
  }
}

// Mirror images (in the least-spread axis z, and in the widest x): the fit is a proper
// rotation (det +1), the Kabsch-corrected one that Eigen::umeyama finds too.
TYPED_TEST(AlgoTest, AlignPointsHandlesReflections) {
  using T = TypeParam;
  auto g = make_rng(12);
  rigid::Matrix3X<T> a = random_points<T>(g, 30);
  a.row(0) *= T(4);
  a.row(1) *= T(2);
  a.row(2) *= T(0.1);
  for (int axis : {2, 0}) {
    rigid::Matrix3X<T> b = a;
    b.row(axis) *= T(-1);
    const Eigen::Matrix4d e =
        Eigen::umeyama(a.template cast<double>().eval(), b.template cast<double>().eval(), false);
    const auto r = rigid::align_points(a, b);
    EXPECT_NEAR(double(r.pose.rotation().matrix().determinant()), 1.0, 8 * double(eps<T>()));
    EXPECT_LT((r.pose.rotation().matrix().template cast<double>() - e.topLeftCorner<3, 3>())
                  .cwiseAbs()
                  .maxCoeff(),
              1e3 * double(eps<T>()));
  }
}

// Collinear, two-point, one-point and coincident sets: align_points throws std::domain_error;
// try_align_points flags the rank with the free axis along b's line; bad input is rejected.
TYPED_TEST(AlgoTest, AlignPointsFlagsDegenerateSets) {
  using T = TypeParam;
  auto g = make_rng(11);
  const auto pose = rigid::SE3<T>::random(g, T(1));
  const rigid::Vector3<T> dir = rigid_test::random_unit<T>(g);
  rigid::Matrix3X<T> a(3, 5);
  for (int i = 0; i < 5; ++i) a.col(i) = rigid::Vector3<T>(T(1), T(2), T(3)) + T(i - 1) * dir;
  const rigid::Matrix3X<T> b = apply_ld(pose, T(1), a);
  expect_throws_with<std::domain_error>([&] { rigid::align_points(a, b); }, "collinear");
  const auto r = rigid::try_align_points(a, b);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->rank, 1);
  const rigid::Vector3<T> line_b = pose.rotation() * dir;
  EXPECT_NEAR(double(std::abs(r->null_direction.dot(line_b))), 1.0, 64 * double(eps<T>()));
  // The line itself is mapped exactly, with zero residual.
  EXPECT_LT(r->rms, 64 * eps<T>());
  expect_throws_with<std::domain_error>([&] { rigid::align_points(a.leftCols(2), b.leftCols(2)); },
                                        "collinear");
  const auto one = rigid::try_align_points(a.leftCols(1), b.leftCols(1));
  EXPECT_EQ(one->rank, 0);
  EXPECT_LT(rigid_test::rel_err((one->pose * a.col(0)).eval(), b.col(0)), 8 * eps<T>());
  rigid::Matrix3X<T> same(3, 4);
  same.colwise() = a.col(0);
  expect_throws_with<std::domain_error>([&] { rigid::align_points(same, same); }, "coincide");
  expect_throws_with<std::invalid_argument>([&] { rigid::align_points(a, b.leftCols(4)); },
                                            "same number of columns");
  expect_throws_with<std::invalid_argument>(
      [&] {
        rigid::align_points(a, b, {T(1), T(1), T(-1), T(1), T(1)});
      },
      "non-negative");
  expect_throws_with<std::invalid_argument>(
      [&] { rigid::align_points(a, b, std::vector<T>(5, T(0))); }, "all zero");
  EXPECT_FALSE(rigid::try_align_points(a, b, {T(1)}).has_value());
}

}  // namespace
