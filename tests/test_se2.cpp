// Tests of rigid::SE2 (se2.hpp) beyond the generic Lie-group suite: the closed forms of
// Sola, Deray & Atchuthan, "A micro Lie theory for state estimation in robotics" (2018),
// appendix C (SE(2)): exp's V(theta) (eq. 156), the right Jacobian of exp (eq. 163), the
// Jacobians of the inverse (eq. 160), of composition (eq. 161-162) and of the action
// (eq. 166-167), written out here in long double; the half turn and tiny angles; large
// translations; the planar quadrotor of the lecture notes (its pose in the (y, z) plane with
// roll phi, integrated independently by RK4); the embedding into SE3 and from_matrix's
// messages. No expected value comes from the library's output.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rigid/rigid.hpp"
#include "test_util.hpp"

// Explicit instantiation: every non-template member compiles for every scalar and storage.
template class rigid::SE2<float>;
template class rigid::SE2<double>;
template class rigid::SE2<long double>;
template class rigid::SE2Base<rigid::SE2<double>>;
template class rigid::SE2MutableBase<rigid::SE2<double>>;
template class Eigen::Map<rigid::SE2<float>>;
template class Eigen::Map<rigid::SE2<double>>;
template class Eigen::Map<const rigid::SE2<float>>;
template class Eigen::Map<const rigid::SE2<double>>;

namespace {

using LD = long double;
using M2L = Eigen::Matrix<LD, 2, 2>;
using M3L = Eigen::Matrix<LD, 3, 3>;
using V2L = Eigen::Matrix<LD, 2, 1>;
using V3L = Eigen::Matrix<LD, 3, 1>;
using rigid_test::eps;
using rigid_test::expect_invalid_argument;
using rigid_test::rel_err;
const LD kPi = 3.141592653589793238462643383279502884L;

/// 1^x = [[0, -1], [1, 0]] (Sola's notation for hat(1) in so(2)).
M2L one_x() {
  M2L m;
  m << 0, -1, 1, 0;
  return m;
}
M2L rot(LD t) {
  M2L m;
  m << cosl(t), -sinl(t), sinl(t), cosl(t);
  return m;
}
/// The stored rotation and translation of g, in long double.
template <class G>
M2L rot_of(const G& g) {
  M2L m;
  m << LD(g.data()[0]), -LD(g.data()[1]), LD(g.data()[1]), LD(g.data()[0]);
  return m;
}
template <class G>
V2L trans_of(const G& g) {
  return V2L(LD(g.data()[2]), LD(g.data()[3]));
}
/// Ad = [[R, -1^x t], [0, 1]] (eq. 159).
M3L adjoint_ref(const M2L& r, const V2L& t) {
  M3L m = M3L::Identity();
  m.topLeftCorner<2, 2>() = r;
  m.topRightCorner<2, 1>() = -one_x() * t;
  return m;
}

template <class T>
class SE2Test : public ::testing::Test {};
struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    return sizeof(T) == sizeof(float) ? "float" : "double";
  }
};
TYPED_TEST_SUITE(SE2Test, rigid_test::Scalars, ScalarNames);

TYPED_TEST(SE2Test, StorageIsRotationThenTranslation) {
  using T = TypeParam;
  using G = rigid::SE2<T>;
  EXPECT_EQ(G::num_parameters, 4);
  EXPECT_EQ(G::DoF, 3);
  const G g(T(0.4), rigid::Vector2<T>(T(1.5), T(-2)));
  EXPECT_EQ(g.data()[0], std::cos(T(0.4)));
  EXPECT_EQ(g.data()[1], std::sin(T(0.4)));
  EXPECT_EQ(g.data()[2], T(1.5));
  EXPECT_EQ(g.data()[3], T(-2));
  const rigid::Matrix3<T> m = g.matrix();
  EXPECT_EQ(m(2, 0), T(0));
  EXPECT_EQ(m(2, 2), T(1));
  EXPECT_EQ(m(0, 2), T(1.5));
  // x_y_theta and from_xy_theta are inverse (GTSAM Pose2's order).
  const rigid::Vector3<T> p = g.x_y_theta();
  EXPECT_EQ(p(0), T(1.5));
  EXPECT_EQ(p(1), T(-2));
  EXPECT_NEAR(double(p(2)), 0.4, 2 * double(eps<T>()));
  EXPECT_TRUE(G::from_xy_theta(p(0), p(1), p(2)).is_approx(g, 4 * eps<T>()));
  // Points move by R p + t, free vectors by R v.
  const rigid::Vector2<T> q(T(1), T(0));
  EXPECT_LE(rel_err(g * q, (rot(LD(0.4L)) * V2L(1, 0) + V2L(1.5, -2)).eval()), 4 * LD(eps<T>()));
  EXPECT_LE(rel_err(g.transform_vector(q), (rot(LD(0.4L)) * V2L(1, 0)).eval()), 4 * LD(eps<T>()));
}

TYPED_TEST(SE2Test, ExpIsSolasClosedForm) {
  using T = TypeParam;
  using G = rigid::SE2<T>;
  auto g = rigid_test::make_rng(2202);
  for (int n = 0; n < 100; ++n) {
    const rigid::Vector3<T> xi = rigid_test::random_vec<T, 3>(g, 4.0);
    const LD th = LD(xi(2));
    // eq. 156: t = V rho, V = (1/theta) [[sin, -(1 - cos)], [1 - cos, sin]].
    M2L v;
    v << sinl(th), -(1 - cosl(th)), 1 - cosl(th), sinl(th);
    v /= th;
    const V2L t = v * V2L(LD(xi(0)), LD(xi(1)));
    const G e = G::exp(xi);
    EXPECT_LE(rel_err(trans_of(e), t), 8 * LD(eps<T>()));
    EXPECT_LE((rot_of(e) - rot(th)).cwiseAbs().maxCoeff(), 2 * LD(eps<T>()));
  }
}

TYPED_TEST(SE2Test, JacobiansAreSolasClosedForms) {
  using T = TypeParam;
  using G = rigid::SE2<T>;
  using J3 = rigid::Matrix3<T>;
  auto g = rigid_test::make_rng(2203);
  const LD tol = 64 * LD(eps<T>());
  for (int n = 0; n < 50; ++n) {
    const rigid::Vector3<T> xi = rigid_test::random_vec<T, 3>(g, 3.0);
    const LD r1 = LD(xi(0)), r2 = LD(xi(1)), th = LD(xi(2));
    const LD s = sinl(th), c = cosl(th), t2 = th * th;
    // eq. 163: the right Jacobian of exp.
    M3L jr;
    jr << s / th, (1 - c) / th, (th * r1 - r2 + r2 * c - r1 * s) / t2,  //
        (c - 1) / th, s / th, (r1 + th * r2 - r1 * c - r2 * s) / t2,    //
        0, 0, 1;
    J3 j;
    G::exp(xi, j);
    EXPECT_LE(rel_err(j, jr), tol) << "exp";
    EXPECT_LE(rel_err(G::right_jacobian(xi), jr), tol);
    // eq. 164: the left Jacobian.
    M3L jl;
    jl << s / th, (c - 1) / th, (th * r1 + r2 - r2 * c - r1 * s) / t2,  //
        (1 - c) / th, s / th, (-r1 + th * r2 + r1 * c - r2 * s) / t2,   //
        0, 0, 1;
    EXPECT_LE(rel_err(G::left_jacobian(xi), jl), tol);
    EXPECT_LE(rel_err(G::right_jacobian_inverse(xi), M3L(jr.inverse())), tol);
    EXPECT_LE(rel_err(G::left_jacobian_inverse(xi), M3L(jl.inverse())), tol);

    const G x = G::random(g), y = G::random(g);
    const M2L rx = rot_of(x), ry = rot_of(y);
    const V2L tx = trans_of(x), ty = trans_of(y);
    // eq. 160: J of the inverse is -Ad_X.
    x.inverse(j);
    EXPECT_LE(rel_err(j, M3L(-adjoint_ref(rx, tx))), tol) << "inverse";
    // eq. 161-162: J_X of X Y is [[R_Y^T, R_Y^T 1^x t_Y], [0, 1]], J_Y = I.
    J3 j2;
    x.compose(y, j, j2);
    M3L jc = M3L::Identity();
    jc.topLeftCorner<2, 2>() = ry.transpose();
    jc.topRightCorner<2, 1>() = ry.transpose() * one_x() * ty;
    EXPECT_LE(rel_err(j, jc), tol) << "compose";
    EXPECT_EQ(j2, J3::Identity());
    // eq. 166-167: J_X of X p is [R, R 1^x p], J_p = R.
    const rigid::Vector2<T> p = rigid_test::random_vec<T, 2>(g, 5.0);
    Eigen::Matrix<T, 2, 3> ja;
    Eigen::Matrix<T, 2, 2> jp;
    x.act(p, ja, jp);
    Eigen::Matrix<LD, 2, 3> jae;
    jae.leftCols<2>() = rx;
    jae.col(2) = rx * one_x() * p.template cast<LD>();
    EXPECT_LE(rel_err(ja, jae), tol) << "act";
    EXPECT_LE(rel_err(jp, rx), tol);
    // The adjoint (eq. 159) and the small adjoint: Ad_exp(xi) = exp(ad(xi)) is checked by the
    // suite; here Ad against the closed form.
    EXPECT_LE(rel_err(x.adjoint(), adjoint_ref(rx, tx)), tol);
  }
}

TYPED_TEST(SE2Test, LogAtAndNearTheHalfTurn) {
  using T = TypeParam;
  using G = rigid::SE2<T>;
  const T x = T(0.75), y = T(-2.5);
  // At exactly pi: V^-1 = [[0, pi/2], [-pi/2, 0]], so v = (pi/2) (y, -x).
  for (const T s : {T(0), T(-0.0)}) {
    const G h(rigid::SO2<T>::from_unit_complex_unchecked(T(-1), s), rigid::Vector2<T>(x, y));
    const rigid::Vector3<T> l = h.log();
    EXPECT_EQ(l(2), rigid::pi<T>());
    const LD hp = kPi / 2;
    EXPECT_LE(rel_err(l, V3L(hp * LD(y), -hp * LD(x), kPi)), 2 * LD(eps<T>()));
  }
  // Near it, alpha = (w/2) cot(w/2) -> 0: reference from the stored (c, s) in long double.
  for (const double d : {1e-2, 1e-4, 1e-6, 1e-9, 1e-12}) {
    for (const double sign : {1.0, -1.0}) {
      const rigid::SO2<T> r = rigid::SO2<T>::exp(T(sign * (3.141592653589793 - d)));
      if (r.data()[1] == T(0)) continue;
      const G h(r, rigid::Vector2<T>(x, y));
      const LD th = atan2l(LD(r.data()[1]), LD(r.data()[0]));
      const LD alpha = th / 2 * cosl(th / 2) / sinl(th / 2);
      const V3L ref(alpha * LD(x) + th / 2 * LD(y), alpha * LD(y) - th / 2 * LD(x), th);
      EXPECT_LE(rel_err(h.log(), ref), 4 * LD(eps<T>())) << d;
      // The alpha entries of J_r^-1 keep their relative accuracy as alpha -> 0.
      rigid::Matrix3<T> j;
      h.log(j);
      EXPECT_LE(std::abs(LD(j(0, 0)) - alpha), 4 * LD(eps<T>()) * std::abs(alpha) + 1e-30L) << d;
    }
  }
}

TYPED_TEST(SE2Test, TinyAnglesAndLargeTranslations) {
  using T = TypeParam;
  using G = rigid::SE2<T>;
  for (const double w : {1e-300, 1e-100, 1e-30, 1e-10, 1e-6, 1e-4}) {
    const T tw = T(w);
    if (tw == T(0)) continue;
    const rigid::Vector3<T> xi(T(1), T(2), tw);
    // t = V v with V = I + (w/2) hat(1) + O(w^2): (1 - w, 2 + w/2)... to first order.
    const LD lw = LD(tw);
    const V2L t(1 * (1 - lw * lw / 6) - 2 * (lw / 2 - lw * lw * lw / 24),
                1 * (lw / 2 - lw * lw * lw / 24) + 2 * (1 - lw * lw / 6));
    const G e = G::exp(xi);
    EXPECT_LE(rel_err(trans_of(e), t), 4 * LD(eps<T>())) << w;
    EXPECT_LE(rel_err(e.log(), xi), 4 * LD(eps<T>())) << w;
  }
  // Large translations: log(exp(xi)) = xi relative to |xi|, at every angle.
  auto g = rigid_test::make_rng(2204);
  for (int n = 0; n < 50; ++n) {
    rigid::Vector3<T> xi = rigid_test::random_vec<T, 3>(g, 1e6);
    xi(2) = T(std::uniform_real_distribution<double>(-3.1, 3.1)(g));
    EXPECT_LE(rel_err(G::exp(xi).log(), xi), 8 * LD(eps<T>()));
  }
}

// The planar quadrotor of the lecture notes: its pose in the (y, z) plane with roll phi is the
// SE2 element (phi, (y, z)). The thrust u1 acts along the body z axis (the body frame's second
// coordinate), so the world force is R(phi) (0, u1) = (-u1 sin phi, u1 cos phi), the notes'
// m y'' = -u1 sin phi, m z'' = u1 cos phi - m g. A constant body twist (v_b, phidot) is the
// one-parameter subgroup X(t) = X0 exp(t xi): against an RK4 integration of the kinematics
// p' = R(phi) v_b, phi' = phidot in long double.
TYPED_TEST(SE2Test, PlanarQuadrotorKinematics) {
  using T = TypeParam;
  using G = rigid::SE2<T>;
  const T phi = T(0.3), u1 = T(9.81);
  const G x0(phi, rigid::Vector2<T>(T(1), T(2)));
  const rigid::Vector2<T> f = x0.transform_vector(rigid::Vector2<T>(T(0), u1));
  EXPECT_NEAR(double(f(0)), double(-LD(u1) * sinl(LD(phi))), double(u1) * 8 * double(eps<T>()));
  EXPECT_NEAR(double(f(1)), double(LD(u1) * cosl(LD(phi))), double(u1) * 8 * double(eps<T>()));

  const LD vy = 1.5L, vz = -0.5L, phidot = 0.8L, duration = 2.0L;
  const int steps = 4000;
  LD py = 1, pz = 2, ph = LD(phi);
  const auto deriv = [&](LD a, LD& dy, LD& dz) {
    dy = cosl(a) * vy - sinl(a) * vz;
    dz = sinl(a) * vy + cosl(a) * vz;
  };
  const LD h = duration / steps;
  for (int k = 0; k < steps; ++k) {
    LD k1y, k1z, k2y, k2z, k3y, k3z, k4y, k4z;
    deriv(ph, k1y, k1z);
    deriv(ph + h / 2 * phidot, k2y, k2z);
    deriv(ph + h / 2 * phidot, k3y, k3z);
    deriv(ph + h * phidot, k4y, k4z);
    py += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
    pz += h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
    ph += h * phidot;
  }
  const rigid::Vector3<T> xi(T(vy * duration), T(vz * duration), T(phidot * duration));
  const G x1 = x0 * G::exp(xi);
  EXPECT_LE(rel_err(trans_of(x1), V2L(py, pz)), 16 * LD(eps<T>()));
  EXPECT_NEAR(double(x1.angle()), double(ph), 8 * double(eps<T>()));
}

TYPED_TEST(SE2Test, EmbeddingIntoSe3AndIsometry) {
  using T = TypeParam;
  using G = rigid::SE2<T>;
  auto g = rigid_test::make_rng(2205);
  for (int n = 0; n < 20; ++n) {
    const G a = G::random(g), b = G::random(g);
    const rigid::SE3<T> a3 = a.to_se3();
    rigid::Matrix4<T> expected = rigid::Matrix4<T>::Identity();
    expected.template topLeftCorner<2, 2>() = a.so2().matrix();
    expected.template block<2, 1>(0, 3) = a.translation();
    EXPECT_LE((a3.matrix() - expected).cwiseAbs().maxCoeff(), 4 * eps<T>());
    // A group homomorphism: (a b) in 3-space is a3 b3.
    EXPECT_LE(((a * b).to_se3().matrix() - (a3 * b.to_se3()).matrix()).cwiseAbs().maxCoeff(),
              16 * eps<T>());
    // Eigen's Isometry2 agrees on points and converts back.
    const auto iso = a.to_isometry();
    const rigid::Vector2<T> p = rigid_test::random_vec<T, 2>(g, 3.0);
    EXPECT_LE(((iso * p) - a * p).cwiseAbs().maxCoeff(), 8 * eps<T>());
    EXPECT_TRUE(G::from_isometry(iso).is_approx(a, 4 * eps<T>()));
  }
}

TYPED_TEST(SE2Test, FromMatrixValidatesAndNamesTheDefect) {
  using T = TypeParam;
  using G = rigid::SE2<T>;
  using M3 = rigid::Matrix3<T>;
  const G a(T(2.0), rigid::Vector2<T>(T(3), T(-4)));
  EXPECT_TRUE(G::from_matrix(a.matrix()).is_approx(a, 4 * eps<T>()));
  M3 bottom = M3::Identity();
  bottom(2, 1) = T(1);
  expect_invalid_argument([&] { G::from_matrix(bottom); },
                          {"rigid::SE2::from_matrix", "bottom row", "(0, 1, 1)", "expected"});
  M3 nan = M3::Identity();
  nan(1, 2) = std::numeric_limits<T>::quiet_NaN();
  expect_invalid_argument([&] { G::from_matrix(nan); }, {"rigid::SE2::from_matrix", "non-finite"});
  M3 nan_bottom = M3::Identity();
  nan_bottom(2, 0) = std::numeric_limits<T>::quiet_NaN();
  expect_invalid_argument([&] { G::from_matrix(nan_bottom); }, {"non-finite"});
  EXPECT_FALSE(G::try_from_matrix(nan_bottom).has_value());
  M3 scaled = M3::Identity();
  scaled.template topLeftCorner<2, 2>() *= T(2);
  expect_invalid_argument([&] { G::from_matrix(scaled); },
                          {"rotation block is not a rotation", "not orthonormal"});
  M3 reflection = M3::Identity();
  reflection(1, 1) = T(-1);
  expect_invalid_argument([&] { G::from_matrix(reflection); }, {"rotation block", "reflection"});
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> small =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Identity(2, 2);
  expect_invalid_argument([&] { G::from_matrix(small); }, {"is 2x2", "expected a 3x3 matrix"});
  EXPECT_FALSE(G::try_from_matrix(small).has_value());
  EXPECT_FALSE(G::try_from_matrix(scaled).has_value());
  M3 near_ok = M3::Identity();
  near_ok(2, 1) = rigid::default_tolerance<T>() / 2;
  EXPECT_NO_THROW(G::from_matrix(near_ok));
}

}  // namespace
