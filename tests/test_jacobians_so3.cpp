// Tests of the Jacobians of SO3 and of Quaternion::rotate: every analytic Jacobian against central
// differences in the tangent spaces, computed in long double, at random points and at the hard
// places (identity, |w| in {1e-10, 1e-6, 1e-3}, pi - 1e-6, exactly 0 and exactly pi); the Lie-group
// identities; the OptionalJacobian binding forms; and the README's Gauss-Newton example.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rigid/quaternion.hpp"
#include "rigid/so3.hpp"
#include "test_util.hpp"

namespace {

using rigid_test::eps;
using rigid_test::max_abs_diff;
using rigid_test::Ref;
using rigid_test::rel_err;

template <class T>
using V3 = rigid::Vector3<T>;
template <class T>
using M3 = rigid::Matrix3<T>;
using L = Ref;  // reference scalar, long double
using SO3L = rigid::SO3<L>;

template <class T>
class JacobiansSO3 : public ::testing::Test {};
TYPED_TEST_SUITE(JacobiansSO3, rigid_test::Scalars);

// Central-difference step of the long double references: h = 1e-7 (not cbrt(eps_ld) =
// 4.8e-7) so that a perturbation of a point at angle pi - 1e-6 never crosses the cut of log
// at pi, even for a float point whose angle is off by a few 1e-7. Error of the reference:
// truncation h^2 |f'''|/6 < 1e-14 |f'''| plus rounding eps_ld |f|/h ~ 1.1e-12 |f|; with |f'''|
// and |f| at most ~10 on these functions, below 2e-11 relative to Jacobians of norm >= 1.
const L kStep = 1e-7L;

/// Tolerance of an analytic Jacobian in T against the reference (relative Frobenius error):
/// each entry is a few products of quantities correct to a few ulp (the coefficients of
/// detail/math.hpp are documented to a few ulp, cancellation at most 6.3x), so <= ~20 eps of
/// T; 64 eps leaves 3x headroom. Plus 2e-11 for the reference (see kStep). double: 2.0e-11;
/// float: 7.6e-6.
template <class T>
Ref jac_tol() {
  return 64 * Ref(eps<T>()) + Ref(2e-11);
}

template <class D>
SO3L to_ref(const rigid::SO3Base<D>& x) {
  return x.template cast<L>();
}
template <class T>
V3<L> to_ref(const V3<T>& v) {
  return v.template cast<L>();
}

// d(f(X exp(d)) (-) f(X)) / d d for f: SO3 -> SO3.
template <class F>
M3<L> jac_g2g(F&& f, const SO3L& x) {
  const SO3L y0 = f(x);
  return rigid_test::numeric_jacobian<3, 3>(
      [&](const V3<L>& d) { return V3<L>((y0.inverse() * f(x * SO3L::exp(d))).log()); },
      V3<L>(V3<L>::Zero()), kStep);
}
// d f(X exp(d)) / d d for f: SO3 -> R^M.
template <int M, class F>
Eigen::Matrix<L, M, 3> jac_g2v(F&& f, const SO3L& x) {
  return rigid_test::numeric_jacobian<M, 3>(
      [&](const V3<L>& d) { return Eigen::Matrix<L, M, 1>(f(x * SO3L::exp(d))); },
      V3<L>(V3<L>::Zero()), kStep);
}
// d(f(v + d) (-) f(v)) / d d for f: R^3 -> SO3.
template <class F>
M3<L> jac_v2g(F&& f, const V3<L>& v) {
  const SO3L y0 = f(v);
  return rigid_test::numeric_jacobian<3, 3>(
      [&](const V3<L>& d) { return V3<L>((y0.inverse() * f(V3<L>(v + d))).log()); },
      V3<L>(V3<L>::Zero()), kStep);
}
// d f(v + d) / d d for f: R^N -> R^3.
template <int N, class F>
Eigen::Matrix<L, 3, N> jac_v2v(F&& f, const Eigen::Matrix<L, N, 1>& v) {
  return rigid_test::numeric_jacobian<3, N>(
      [&](const Eigen::Matrix<L, N, 1>& x) { return V3<L>(f(x)); }, v, kStep);
}

/// The tangents of the test: |w| in {0, 1e-10, 1e-6, 1e-3, pi - 1e-6} about random axes, and
/// random |w| in [0.1, 3].
template <class T, class G>
std::vector<V3<T>> test_tangents(G& g) {
  std::vector<V3<T>> out;
  for (const double m : {0.0, 1e-10, 1e-6, 1e-3, 3.141592653589793 - 1e-6})
    out.push_back(T(m) * rigid_test::random_unit<T>(g));
  std::uniform_real_distribution<double> u(0.1, 3.0);
  for (int n = 0; n < 8; ++n) out.push_back(T(u(g)) * rigid_test::random_unit<T>(g));
  return out;
}

TYPED_TEST(JacobiansSO3, AgainstCentralDifferences) {
  using T = TypeParam;
  using G = rigid::SO3<T>;
  auto g = rigid_test::make_rng(601);
  const Ref tol = jac_tol<T>();
  // The worst relative error, recorded in the test's XML output (--gtest_output=xml).
  Ref worst = 0;
  const auto track = [&](const auto& a, const auto& b) {
    const Ref e = rel_err(a, b);
    worst = std::max(worst, e);
    return e;
  };
  for (const V3<T>& w : test_tangents<T>(g)) {
    SCOPED_TRACE(::testing::Message() << "|w| = " << double(w.norm()));
    // The second tangent has the same magnitude about another axis.
    const V3<T> w2 = w.norm() * rigid_test::random_unit<T>(g);
    const G A = G::random(g);
    const V3<T> p = rigid_test::random_vec<T, 3>(g, 2.0);
    const G X = G::exp(w), Y = G::exp(w2);
    const SO3L AL = to_ref(A), XL = to_ref(X), YL = to_ref(Y);
    const V3<L> wL = to_ref(w), pL = to_ref(p);
    M3<T> J1, J2;

    X.inverse(J1);
    EXPECT_LE(track(J1, jac_g2g([](const SO3L& x) { return x.inverse(); }, XL)), tol) << "inverse";

    X.compose(Y, J1, J2);
    EXPECT_LE(track(J1, jac_g2g([&](const SO3L& x) { return SO3L(x * YL); }, XL)), tol);
    EXPECT_LE(track(J2, jac_g2g([&](const SO3L& y) { return SO3L(XL * y); }, YL)), tol);

    X.act(p, J1, J2);
    EXPECT_LE(track(J1, jac_g2v<3>([&](const SO3L& x) { return V3<L>(x * pL); }, XL)), tol);
    EXPECT_LE(track(J2, jac_v2v<3>([&](const V3<L>& q) { return V3<L>(XL * q); }, pL)), tol);

    X.log(J1);
    EXPECT_LE(track(J1, jac_g2v<3>([](const SO3L& x) { return x.log(); }, XL)), tol) << "log";

    G::exp(w, J1);
    EXPECT_LE(track(J1, jac_v2g([](const V3<L>& v) { return SO3L::exp(v); }, wL)), tol) << "exp";

    A.plus(w, J1, J2);
    EXPECT_LE(track(J1, jac_g2g([&](const SO3L& x) { return SO3L(x * SO3L::exp(wL)); }, AL)), tol);
    EXPECT_LE(track(J2, jac_v2g([&](const V3<L>& v) { return SO3L(AL * SO3L::exp(v)); }, wL)), tol);

    // minus and between with the difference A^-1 (A exp(w)) = exp(w) at the hard magnitude.
    const G B = A * X;
    const SO3L BL = to_ref(B);
    B.minus(A, J1, J2);
    EXPECT_LE(track(J1, jac_g2v<3>([&](const SO3L& y) { return (AL.inverse() * y).log(); }, BL)),
              tol);
    EXPECT_LE(track(J2, jac_g2v<3>([&](const SO3L& x) { return (x.inverse() * BL).log(); }, AL)),
              tol);
    A.between(B, J1, J2);
    EXPECT_LE(track(J1, jac_g2g([&](const SO3L& x) { return SO3L(x.inverse() * BL); }, AL)), tol);
    EXPECT_LE(track(J2, jac_g2g([&](const SO3L& y) { return SO3L(AL.inverse() * y); }, BL)), tol);

    // The adjoint action through the matrix Ad_X (an independent path).
    X.apply_adjoint(p, J1, J2);
    EXPECT_LE(track(J1, jac_g2v<3>([&](const SO3L& x) { return V3<L>(x.adjoint() * pL); }, XL)),
              tol);
    EXPECT_LE(track(J2, jac_v2v<3>([&](const V3<L>& q) { return V3<L>(XL.adjoint() * q); }, pL)),
              tol);

    A.lplus(w, J1, J2);
    EXPECT_LE(track(J1, jac_g2g([&](const SO3L& x) { return SO3L(SO3L::exp(wL) * x); }, AL)), tol);
    EXPECT_LE(track(J2, jac_v2g([&](const V3<L>& v) { return SO3L(SO3L::exp(v) * AL); }, wL)), tol);

    const G C = X * A;  // C A^-1 = exp(w)
    const SO3L CL = to_ref(C);
    C.lminus(A, J1, J2);
    EXPECT_LE(track(J1, jac_g2v<3>([&](const SO3L& y) { return (y * AL.inverse()).log(); }, CL)),
              tol);
    EXPECT_LE(track(J2, jac_g2v<3>([&](const SO3L& x) { return (CL * x.inverse()).log(); }, AL)),
              tol);

    Eigen::Matrix<T, 9, 3> Jm;
    X.matrix(Jm);
    EXPECT_LE(track(Jm, jac_g2v<9>(
                            [](const SO3L& x) {
                              const M3<L> m = x.matrix();
                              return Eigen::Matrix<L, 9, 1>(
                                  Eigen::Map<const Eigen::Matrix<L, 9, 1>>(m.data()));
                            },
                            XL)),
              tol);

    // interpolate(a, b, t) = a exp(t log(a^-1 b)), b = A exp(w).
    const T t = T(0.3);
    const L tl = L(t);
    interpolate(A, B, t, J1, J2);
    EXPECT_LE(track(J1, jac_g2g(
                            [&](const SO3L& a) {
                              return SO3L(a * SO3L::exp(V3<L>(tl * (a.inverse() * BL).log())));
                            },
                            AL)),
              tol);
    EXPECT_LE(track(J2, jac_g2g(
                            [&](const SO3L& b) {
                              return SO3L(AL * SO3L::exp(V3<L>(tl * (AL.inverse() * b).log())));
                            },
                            BL)),
              tol);

    // Quaternion::rotate: tangent (right perturbation of the unit quaternion), vector, and
    // the raw coefficients (x, y, z, w), at the unit q and at 1.3 q (the formula as written).
    const rigid::Quaternion<T> q = X.quaternion();
    Eigen::Matrix<T, 3, 4> Jq;
    q.rotate(p, J1, J2, Jq);
    EXPECT_LE(track(J1, jac_g2v<3>([&](const SO3L& x) { return x.quaternion().rotate(pL); }, XL)),
              tol);
    const auto qL = q.template cast<L>();
    EXPECT_LE(track(J2, jac_v2v<3>([&](const V3<L>& v) { return qL.rotate(v); }, pL)), tol);
    const auto rot_coeffs = [&](const rigid::Vector4<L>& c) {
      return rigid::Quaternion<L>::from_xyzw(c(0), c(1), c(2), c(3)).rotate(pL);
    };
    EXPECT_LE(track(Jq, jac_v2v<4>(rot_coeffs, qL.xyzw())), tol);
    const rigid::Quaternion<T> q13 = q * T(1.3);
    M3<T> Jv13;
    q13.rotate(p, {}, Jv13, Jq);
    EXPECT_LE(track(Jq, jac_v2v<4>(rot_coeffs, q13.template cast<L>().xyzw())), tol);
    EXPECT_LE(
        track(Jv13,
              jac_v2v<3>([&](const V3<L>& v) { return q13.template cast<L>().rotate(v); }, pL)),
        tol);
  }
  std::ostringstream os;
  os << double(worst) << " (" << double(worst / Ref(eps<T>())) << " eps)";
  ::testing::Test::RecordProperty("worst_rel_err", os.str());
}

/// The Lie-group identities, each between two different computations.
TYPED_TEST(JacobiansSO3, Identities) {
  using T = TypeParam;
  using G = rigid::SO3<T>;
  auto g = rigid_test::make_rng(602);
  const M3<T> I = M3<T>::Identity();
  // Each side is a few products of few-ulp quantities with entries of size <= pi/2 + 1, so a
  // few tens of eps: 64 eps.
  const Ref tol = 64 * Ref(eps<T>());
  for (const V3<T>& w : test_tangents<T>(g)) {
    SCOPED_TRACE(::testing::Message() << "|w| = " << double(w.norm()));
    M3<T> Je, Jl;
    const G X = G::exp(w, Je);
    const M3<T> Jr = G::right_jacobian(w), Jri = G::right_jacobian_inverse(w);
    // J_l = Ad_exp(w) J_r, and J_l(w) = J_r(-w) (from exp's own Jacobian at -w).
    EXPECT_LE(max_abs_diff(G::left_jacobian(w), X.adjoint() * Jr), tol);
    G::exp(V3<T>(-w), Jl);
    EXPECT_LE(max_abs_diff(G::left_jacobian(w), Jl), tol);
    // exp's Jacobian (half-angle path) agrees with right_jacobian (the series path).
    EXPECT_LE(max_abs_diff(Je, Jr), tol);
    // J_r J_r^-1 = I, also as exp's Jacobian times log's.
    EXPECT_LE(max_abs_diff(Jr * Jri, I), tol);
    M3<T> Jlog;
    X.log(Jlog);
    EXPECT_LE(max_abs_diff(Je * Jlog, I), tol);
    // Ad_{X^-1} = Ad_X^-1.
    EXPECT_LE(max_abs_diff(X.inverse().adjoint() * X.adjoint(), I), tol);

    // between == inverse then compose: values and the chained Jacobians.
    const G A = G::random(g), B = A * X;
    M3<T> Jb_this, Jb_other, Jinv, Jc_this, Jc_other;
    const G z1 = A.between(B, Jb_this, Jb_other);
    const G ai = A.inverse(Jinv);
    const G z2 = ai.compose(B, Jc_this, Jc_other);
    EXPECT_TRUE(z1.is_approx(z2, T(4) * eps<T>()));
    EXPECT_LE(max_abs_diff(Jb_this, Jc_this * Jinv), tol);
    EXPECT_LE(max_abs_diff(Jb_other, Jc_other), tol);

    // lplus via the adjoint: exp(w) A = A exp(Ad_A^-1 w), with the chain rule through
    // apply_adjoint (of A^-1) and plus.
    M3<T> Jl_this, Jl_tau, Jp_this, Jp_tau, Jad_this, Jad_tau, Jai;
    const G l1 = A.lplus(w, Jl_this, Jl_tau);
    const G a_inv = A.inverse(Jai);
    const V3<T> w_local = a_inv.apply_adjoint(w, Jad_this, Jad_tau);
    const G l2 = A.plus(w_local, Jp_this, Jp_tau);
    EXPECT_TRUE(l1.is_approx(l2, T(16) * eps<T>()));
    EXPECT_LE(max_abs_diff(Jl_tau, Jp_tau * Jad_tau), tol);
    EXPECT_LE(max_abs_diff(Jl_this, Jp_this + Jp_tau * Jad_this * Jai), tol);

    // lminus via the adjoint: log(C A^-1) = Ad_A (C (-) A).
    const G C = X * A;
    M3<T> Jm_this, Jm_other, Jr_this, Jr_other, Jx_this, Jx_tau;
    const V3<T> m1 = C.lminus(A, Jm_this, Jm_other);
    const V3<T> local = C.minus(A, Jr_this, Jr_other);
    const V3<T> m2 = A.apply_adjoint(local, Jx_this, Jx_tau);
    EXPECT_LE(max_abs_diff(m1, m2), tol * 4);  // |m| <= pi
    EXPECT_LE(max_abs_diff(Jm_this, Jx_tau * Jr_this), tol);
    EXPECT_LE(max_abs_diff(Jm_other, Jx_this + Jx_tau * Jr_other), tol);
  }
}

/// No NaN or inf at exactly 0 and exactly pi, where the closed forms divide by sin; and the
/// values there from the closed forms: J_r^-1(pi u) = u u^T + (pi/2) hat(u),
/// J_r(pi u) = u u^T - (2/pi) hat(u), J = I at 0.
TYPED_TEST(JacobiansSO3, FiniteAtZeroAndPi) {
  using T = TypeParam;
  using G = rigid::SO3<T>;
  const T p = rigid::pi<T>();
  const M3<T> I = M3<T>::Identity();
  const Ref tol = 16 * Ref(eps<T>());
  const G half_turns[] = {
      G::from_quaternion_unchecked(rigid::Quaternion<T>::from_wxyz(1, 0, 0, 0)),
      G::from_quaternion_unchecked(rigid::Quaternion<T>::from_wxyz(0, 1, 0, 0)),
      G::from_quaternion_unchecked(rigid::Quaternion<T>::from_wxyz(0, 0, -1, 0))};
  for (const G& X : half_turns) {
    const V3<T> w = X.log();
    SCOPED_TRACE(::testing::Message() << "log = " << w.transpose());
    M3<T> J1, J2;
    Eigen::Matrix<T, 9, 3> Jm;
    const auto finite = [&] { return J1.allFinite() && J2.allFinite(); };
    X.log(J1);
    const V3<T> u = w.norm() > T(0) ? V3<T>(w / w.norm()) : V3<T>(V3<T>::Zero());
    const M3<T> expected_log =
        w.norm() > T(0) ? M3<T>(u * u.transpose() + (p / T(2)) * rigid::hat(u)) : I;
    EXPECT_LE(max_abs_diff(J1, expected_log), tol);
    G::exp(w, J2);
    const M3<T> expected_exp =
        w.norm() > T(0) ? M3<T>(u * u.transpose() - (T(2) / p) * rigid::hat(u)) : I;
    EXPECT_LE(max_abs_diff(J2, expected_exp), tol);
    X.inverse(J1);
    EXPECT_TRUE(J1.allFinite());
    X.plus(w, J1, J2);
    EXPECT_TRUE(finite());
    X.minus(G(), J1, J2);
    EXPECT_TRUE(finite());
    G().minus(X, J1, J2);
    EXPECT_TRUE(finite());
    X.lminus(G(), J1, J2);
    EXPECT_TRUE(finite());
    X.lplus(w, J1, J2);
    EXPECT_TRUE(finite());
    X.between(G(), J1, J2);
    EXPECT_TRUE(finite());
    interpolate(G(), X, T(0.5), J1, J2);
    EXPECT_TRUE(finite());
    interpolate(X, X, T(0.5), J1, J2);
    EXPECT_TRUE(finite());
    X.matrix(Jm);
    EXPECT_TRUE(Jm.allFinite());
  }
}

/// A Jacobian bound to a block of a larger matrix lands in place and touches nothing else;
/// pointers, nullptr and {} work as documented.
TYPED_TEST(JacobiansSO3, BlocksLandInPlace) {
  using T = TypeParam;
  using G = rigid::SO3<T>;
  auto g = rigid_test::make_rng(603);
  const G X = G::random(g), Y = G::random(g);
  M3<T> Jt, Jo;
  const G z = X.compose(Y, Jt, Jo);

  Eigen::Matrix<T, 6, 9> H = Eigen::Matrix<T, 6, 9>::Constant(T(7));
  const G z2 = X.compose(Y, H.template block<3, 3>(0, 3), H.template block<3, 3>(3, 6));
  EXPECT_EQ(z.coeffs(), z2.coeffs());
  EXPECT_EQ(M3<T>(H.template block<3, 3>(0, 3)), Jt);
  EXPECT_EQ(M3<T>(H.template block<3, 3>(3, 6)), Jo);
  Eigen::Matrix<T, 6, 9> rest = H;
  rest.template block<3, 3>(0, 3).setConstant(T(7));
  rest.template block<3, 3>(3, 6).setConstant(T(7));
  EXPECT_EQ(rest, (Eigen::Matrix<T, 6, 9>::Constant(T(7))));

  // A dynamic matrix, a dynamic-size block, the 9x3 matrix() Jacobian.
  Eigen::Matrix<T, 9, 3> Jm;
  X.matrix(Jm);
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> D =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(12, 5);
  X.matrix(D.block(2, 1, 9, 3));
  const Eigen::Matrix<T, 9, 3> in_place = D.block(2, 1, 9, 3);
  EXPECT_EQ(in_place, Jm);
  EXPECT_EQ(D.col(0).norm(), T(0));
  EXPECT_EQ(D.col(4).norm(), T(0));
  EXPECT_EQ(D.row(0).norm() + D.row(1).norm() + D.row(11).norm(), T(0));

  // Pointer, nullptr and empty forms; the value never depends on them.
  M3<T> Jl;
  const V3<T> w0 = X.log();
  EXPECT_EQ(X.log(&Jl), w0);
  EXPECT_EQ(X.log(nullptr), w0);
  EXPECT_EQ(X.log({}), w0);
  M3<T> Jl2;
  X.log(Jl2);
  EXPECT_EQ(Jl, Jl2);
  EXPECT_EQ(X.act(w0, nullptr, &Jl), X * w0);
  EXPECT_EQ(Jl, X.matrix());
}

/// Maps over raw memory give the same values and Jacobians as SO3.
TYPED_TEST(JacobiansSO3, Maps) {
  using T = TypeParam;
  using G = rigid::SO3<T>;
  auto g = rigid_test::make_rng(604);
  const G X = G::random(g), Y = G::random(g);
  T buf[4] = {X.coeffs()[0], X.coeffs()[1], X.coeffs()[2], X.coeffs()[3]};
  const Eigen::Map<const G> cm(buf);
  Eigen::Map<G> mm(buf);
  M3<T> a1, a2, b1, b2, c1, c2;
  EXPECT_EQ(X.minus(Y, a1, a2), cm.minus(Y, b1, b2));
  EXPECT_EQ(a1, b1);
  EXPECT_EQ(a2, b2);
  EXPECT_EQ(Y.minus(mm, a1, a2), Y.minus(cm, c1, c2));
  EXPECT_EQ(a1, c1);
  EXPECT_EQ(a2, c2);
  EXPECT_EQ(mm.log(a1), X.log(b1));
  EXPECT_EQ(a1, b1);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The README example (docs: "Jacobians"), verbatim between the markers: Gauss-Newton for a
// rotation from point pairs y_i = R x_i, with act's Jacobian and the right plus.
// ---------------------------------------------------------------------------------------------
// README-BEGIN
// Gauss-Newton: find R minimising sum |R x_i - y_i|^2, perturbing R on the right.
rigid::SO3d align(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& y,
                  rigid::SO3d R, int& iterations) {
  for (iterations = 1; iterations <= 20; ++iterations) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < x.size(); ++i) {
      Eigen::Matrix3d J;  // d r_i / d tau for R exp(tau), written by the same call
      const Eigen::Vector3d r = R.act(x[i], J) - y[i];
      H += J.transpose() * J;
      b += J.transpose() * r;
    }
    const Eigen::Vector3d step = -H.ldlt().solve(b);
    R = R.plus(step);  // R exp(step)
    if (step.norm() < 1e-13) break;
  }
  return R;
}
// README-END

TEST(JacobiansSO3Readme, GaussNewtonConverges) {
  auto g = rigid_test::make_rng(606);
  for (int trial = 0; trial < 5; ++trial) {
    const rigid::SO3d R_true = rigid::SO3d::random(g);
    std::vector<Eigen::Vector3d> x, y;
    for (int i = 0; i < 6; ++i) {
      x.push_back(rigid_test::random_vec<double, 3>(g, 2.0));
      y.push_back(R_true * x.back());
    }
    // Start 1 rad away about a random axis.
    const rigid::SO3d R0 = R_true.plus(1.0 * rigid_test::random_unit<double>(g));
    ASSERT_NEAR(R0.minus(R_true).norm(), 1.0, 1e-12);
    int iterations = 0;
    const rigid::SO3d R = align(x, y, R0, iterations);
    // Noise-free data: the minimum is R_true, reached to rounding (a few eps of |x| ~ 2).
    EXPECT_LT(R.minus(R_true).norm(), 1e-12);
    // Zero-residual problem: Gauss-Newton converges quadratically; "a few" iterations.
    EXPECT_LE(iterations, 8);
  }
}
