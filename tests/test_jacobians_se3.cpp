// Tests of the SE3 Jacobians (se3.hpp): every analytic Jacobian against central
// differences in the tangent spaces, the Lie-group identities that tie them together, and
// their behaviour at the hard places (identity, tiny rotations, near and at a half turn, large
// translations).
//
// References: each Jacobian is compared with a central difference computed in long double
// (64-bit mantissa), on the same pose cast exactly to long double, using the definition of
// the right Jacobian J = d(f(X exp(tau)) (-) f(X))/d tau, Y (-) X = log(X^-1 Y). The
// differences use SE3<long double>'s exp and log (tested on their own in test_se3.cpp), not
// the Jacobian code under test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rigid/se3.hpp"
#include "test_util.hpp"

// Every non-template member (inverse(J), log(J), matrix3x4(J), ...) compiles for a dual
// scalar and for the Maps.
template class rigid::SE3Base<Eigen::Map<rigid::SE3<float>>>;
template class rigid::SE3Base<Eigen::Map<const rigid::SE3<float>>>;

namespace {

using rigid_test::eps;
using rigid_test::Ref;
using rigid_test::rel_err;

using L = rigid::SE3<Ref>;
using V6L = rigid::Vector6<Ref>;

template <int N>
using VecL = Eigen::Matrix<Ref, N, 1>;

// Tangent-space perturbation and difference: X (+) d = X exp(d) and A (-) B = log(B^-1 A) on
// the group; plain + and - on vectors (points, twists).
L perturb(const L& x, const V6L& d) { return x * L::exp(d); }
template <int N>
VecL<N> perturb(const VecL<N>& x, const VecL<N>& d) {
  return x + d;
}
V6L difference(const L& a, const L& b) { return (b.inverse() * a).log(); }
template <int N>
VecL<N> difference(const VecL<N>& a, const VecL<N>& b) {
  return a - b;
}

/// Central-difference Jacobian of f at x (a pose or a vector), M outputs, N inputs, step h:
/// column i = ((f(x (+) h e_i) (-) f(x)) - (f(x (+) -h e_i) (-) f(x)))/(2h).
template <int M, int N, class F, class X>
Eigen::Matrix<Ref, M, N> num_jac(F&& f, const X& x, Ref h) {
  const auto f0 = f(x);
  Eigen::Matrix<Ref, M, N> j;
  for (int i = 0; i < N; ++i) {
    VecL<N> d = VecL<N>::Zero();
    d(i) = h;
    j.col(i) = (difference(f(perturb(x, d)), f0) - difference(f(perturb(x, VecL<N>(-d))), f0)) /
               (Ref(2) * h);
  }
  return j;
}

/// The central-difference step: cbrt(eps_ld) balances truncation h^2 against rounding
/// eps_ld/h. Near a half turn the step must stay well inside the 1e-6 that separates the
/// pose from log's branch cut at pi: h = 1e-8 there.
Ref default_step() { return rigid_test::ref_step(); }
Ref near_pi_step() { return Ref(1e-8); }

/// Tolerance on |J - J_num|/|J_num| (Frobenius). The analytic Jacobian in T carries a few
/// dozen roundings of relative size eps_T each on entries bounded by |J|, and its
/// coefficients lose at most a factor 37 to cancellation (c' at |w| = 2, see detail/math.hpp):
/// 512 eps_T covers both. The long double central difference errs by its rounding and its
/// truncation. The rounding is eps_ld times the size of the values differenced (poses and
/// points up to `size` = 1 + the largest translation or point of the case; a composition or
/// a difference of two such poses up to 4 size) over h, relative to |J| >= 1 (every Jacobian
/// here has a rotation or identity block): 4 size eps_ld/h. The truncation is h^2 |f'''|/6,
/// where f''' scales like |J| (translations enter linearly): h^2. Both times 10 for safety:
/// 5e-12 at unit size and the default step, 1e-10 near pi (h = 1e-8), 2e-6 at |t| = 1e6 (long
/// double differences of 1e6-sized values cannot resolve more), far below any wrong term.
template <class T>
Ref tol(Ref h, Ref size) {
  return Ref(512) * Ref(eps<T>()) +
         Ref(10) * (Ref(4) * size * std::numeric_limits<Ref>::epsilon() / h + h * h);
}

/// One place where every Jacobian is checked: the pose x = exp(xi) (or a random pose), a
/// base pose `base` with the same translation scale for the two-argument operations, a point
/// and a twist at the pose's scale, and the finite-difference step.
template <class T>
struct Case {
  std::string name;
  rigid::SE3<T> x;
  rigid::Vector6<T> xi;
  rigid::SE3<T> base;
  rigid::Vector3<T> point;
  rigid::Vector6<T> tau;
  Ref h;
  Ref size;  // 1 + the largest translation or point magnitude of the case
};

/// (a, b) as one 6-vector, filled by halves: GCC 12 at -O3 reports a false -Warray-bounds in
/// Eigen's SSE path for a 3-vector comma-initialised into a 6-vector (the release build).
template <class T>
rigid::Vector6<T> stack6(const rigid::Vector3<T>& a, const rigid::Vector3<T>& b) {
  rigid::Vector6<T> v;
  v.template head<3>() = a;
  v.template tail<3>() = b;
  return v;
}

template <class T>
std::vector<Case<T>> cases() {
  using G = rigid::SE3<T>;
  using V6 = rigid::Vector6<T>;
  auto g = rigid_test::make_rng(606);
  std::vector<Case<T>> out;
  const auto add = [&](const std::string& name, const V6& xi, double scale, Ref h) {
    const G base = G::random(g, T(scale));
    const G x = G::exp(xi);
    const rigid::Vector3<T> point = rigid_test::random_vec<T, 3>(g, scale);
    const Ref size = 1 + std::max({Ref(x.translation().norm()), Ref(base.translation().norm()),
                                   Ref(point.norm()), Ref(xi.norm())});
    out.push_back({name, x, xi, base, point, rigid_test::random_vec<T, 6>(g, 0.5), h, size});
  };
  add("identity", V6::Zero(), 1.0, default_step());
  for (int i = 0; i < 3; ++i) {
    const V6 xi =
        stack6<T>(rigid_test::random_vec<T, 3>(g, 1.0), rigid_test::random_unit<T>(g) * T(0.5 + i));
    add("random" + std::to_string(i), xi, 1.0, default_step());
  }
  for (const double a : {1e-10, 1e-6, 1e-3}) {
    const V6 xi =
        stack6<T>(rigid_test::random_vec<T, 3>(g, 1.0), rigid_test::random_unit<T>(g) * T(a));
    add("|w|=" + std::to_string(a), xi, 1.0, default_step());
  }
  {
    const V6 xi = stack6<T>(rigid_test::random_vec<T, 3>(g, 1.0),
                            rigid_test::random_unit<T>(g) * T(3.141592653589793 - 1e-6));
    add("|w|=pi-1e-6", xi, 1.0, near_pi_step());
  }
  for (const double s : {1e3, 1e6}) {
    const V6 xi =
        stack6<T>(rigid_test::random_unit<T>(g) * T(s), rigid_test::random_unit<T>(g) * T(1.2));
    add("|t|=" + std::to_string(s), xi, s, default_step());
  }
  return out;
}

template <class T>
L wide(const rigid::SE3<T>& x) {
  return x.template cast<Ref>();
}
template <class D>
auto wide(const Eigen::MatrixBase<D>& v) {
  return v.template cast<Ref>().eval();
}

template <class T>
class SE3JacobianTest : public ::testing::Test {};

struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    return std::is_same<T, float>::value ? "float" : "double";
  }
};
TYPED_TEST_SUITE(SE3JacobianTest, rigid_test::Scalars, ScalarNames);

#define EXPECT_JAC(J, JN, H)                                               \
  EXPECT_LE(rel_err(J, JN), tol<T>(H, c.size)) << c.name << "\nanalytic\n" \
                                               << (J) << "\nnumeric\n"     \
                                               << (JN)

// ----------------------------------------------------------------------------------------------
// Every Jacobian against central differences.
// ----------------------------------------------------------------------------------------------

TYPED_TEST(SE3JacobianTest, InverseAndLog) {
  using T = TypeParam;
  for (const auto& c : cases<T>()) {
    rigid::Matrix6<T> j;
    c.x.inverse(j);
    EXPECT_JAC(j, (num_jac<6, 6>([](const L& x) { return x.inverse(); }, wide(c.x), c.h)), c.h);
    c.x.log(j);
    EXPECT_JAC(j, (num_jac<6, 6>([](const L& x) { return V6L(x.log()); }, wide(c.x), c.h)), c.h);
  }
}

TYPED_TEST(SE3JacobianTest, Exp) {
  using T = TypeParam;
  for (const auto& c : cases<T>()) {
    rigid::Matrix6<T> j;
    rigid::SE3<T>::exp(c.xi, j);
    EXPECT_JAC(j, (num_jac<6, 6>([](const V6L& xi) { return L::exp(xi); }, wide(c.xi), c.h)), c.h);
  }
}

TYPED_TEST(SE3JacobianTest, ComposeAndBetween) {
  using T = TypeParam;
  for (const auto& c : cases<T>()) {
    const L a = wide(c.base), b = wide(c.x);
    rigid::Matrix6<T> ja, jb;
    c.base.compose(c.x, ja, jb);
    EXPECT_JAC(ja, (num_jac<6, 6>([&](const L& x) { return L(x * b); }, a, c.h)), c.h);
    EXPECT_JAC(jb, (num_jac<6, 6>([&](const L& y) { return L(a * y); }, b, c.h)), c.h);
    // between(base, base x) = x: the hard place is the result.
    const rigid::SE3<T> y = c.base * c.x;
    const L yl = wide(y);
    c.base.between(y, ja, jb);
    EXPECT_JAC(ja, (num_jac<6, 6>([&](const L& x) { return L(x.inverse() * yl); }, a, c.h)), c.h);
    EXPECT_JAC(jb, (num_jac<6, 6>([&](const L& z) { return L(a.inverse() * z); }, yl, c.h)), c.h);
  }
}

TYPED_TEST(SE3JacobianTest, Act) {
  using T = TypeParam;
  for (const auto& c : cases<T>()) {
    const L x = wide(c.x);
    const VecL<3> p = wide(c.point);
    Eigen::Matrix<T, 3, 6> jx;
    rigid::Matrix3<T> jp;
    c.x.act(c.point, jx, jp);
    EXPECT_JAC(jx, (num_jac<3, 6>([&](const L& y) { return VecL<3>(y * p); }, x, c.h)), c.h);
    EXPECT_JAC(jp, (num_jac<3, 3>([&](const VecL<3>& q) { return VecL<3>(x * q); }, p, c.h)), c.h);
    // Homogeneous (x, s) with s = 0.7 (a scaled point) and s = 0 (a free vector).
    for (const double s : {0.7, 0.0}) {
      rigid::Vector4<T> hv;
      hv << c.point, T(s);
      const VecL<4> hl = wide(hv);
      Eigen::Matrix<T, 4, 6> jhx;
      rigid::Matrix4<T> jh;
      c.x.act(hv, jhx, jh);
      EXPECT_JAC(jhx, (num_jac<4, 6>([&](const L& y) { return VecL<4>(y * hl); }, x, c.h)), c.h);
      EXPECT_JAC(jh, (num_jac<4, 4>([&](const VecL<4>& q) { return VecL<4>(x * q); }, hl, c.h)),
                 c.h);
    }
  }
}

TYPED_TEST(SE3JacobianTest, PlusAndMinus) {
  using T = TypeParam;
  for (const auto& c : cases<T>()) {
    rigid::Matrix6<T> ja, jb;
    // plus at the hard pose with a moderate step tau, and at a random pose with the hard tau.
    c.x.plus(c.tau, ja, jb);
    const L x = wide(c.x), base = wide(c.base);
    const V6L tau = wide(c.tau), xi = wide(c.xi);
    EXPECT_JAC(ja, (num_jac<6, 6>([&](const L& y) { return L(y * L::exp(tau)); }, x, c.h)), c.h);
    EXPECT_JAC(jb, (num_jac<6, 6>([&](const V6L& t) { return L(x * L::exp(t)); }, tau, c.h)), c.h);
    c.base.plus(c.xi, ja, jb);
    EXPECT_JAC(ja, (num_jac<6, 6>([&](const L& y) { return L(y * L::exp(xi)); }, base, c.h)), c.h);
    EXPECT_JAC(jb, (num_jac<6, 6>([&](const V6L& t) { return L(base * L::exp(t)); }, xi, c.h)),
               c.h);
    // minus: (base x) (-) base = log(x), the hard place.
    const rigid::SE3<T> y = c.base * c.x;
    const L yl = wide(y);
    y.minus(c.base, ja, jb);
    EXPECT_JAC(
        ja, (num_jac<6, 6>([&](const L& z) { return V6L((base.inverse() * z).log()); }, yl, c.h)),
        c.h);
    EXPECT_JAC(
        jb, (num_jac<6, 6>([&](const L& z) { return V6L((z.inverse() * yl).log()); }, base, c.h)),
        c.h);
  }
}

TYPED_TEST(SE3JacobianTest, LeftPlusAndLeftMinus) {
  using T = TypeParam;
  for (const auto& c : cases<T>()) {
    rigid::Matrix6<T> ja, jb;
    const L base = wide(c.base);
    const V6L xi = wide(c.xi);
    c.base.lplus(c.xi, ja, jb);
    EXPECT_JAC(ja, (num_jac<6, 6>([&](const L& y) { return L(L::exp(xi) * y); }, base, c.h)), c.h);
    EXPECT_JAC(jb, (num_jac<6, 6>([&](const V6L& t) { return L(L::exp(t) * base); }, xi, c.h)),
               c.h);
    // lminus: (x base) (-)_left base = log(x), the hard place.
    const rigid::SE3<T> y = c.x * c.base;
    const L yl = wide(y);
    y.lminus(c.base, ja, jb);
    EXPECT_JAC(
        ja, (num_jac<6, 6>([&](const L& z) { return V6L((z * base.inverse()).log()); }, yl, c.h)),
        c.h);
    EXPECT_JAC(
        jb, (num_jac<6, 6>([&](const L& z) { return V6L((yl * z.inverse()).log()); }, base, c.h)),
        c.h);
  }
}

TYPED_TEST(SE3JacobianTest, AdjointActionAndMatrix) {
  using T = TypeParam;
  for (const auto& c : cases<T>()) {
    const L x = wide(c.x);
    const V6L tau = wide(c.tau);
    rigid::Matrix6<T> jx, jt;
    c.x.apply_adjoint(c.tau, jx, jt);
    EXPECT_JAC(jx, (num_jac<6, 6>([&](const L& y) { return V6L(y.apply_adjoint(tau)); }, x, c.h)),
               c.h);
    EXPECT_JAC(jt, (num_jac<6, 6>([&](const V6L& t) { return V6L(x.apply_adjoint(t)); }, tau, c.h)),
               c.h);
    Eigen::Matrix<T, 12, 6> jm;
    c.x.matrix3x4(jm);
    const auto vec = [](const L& y) {
      const Eigen::Matrix<Ref, 3, 4> m = y.matrix3x4();
      return VecL<12>(Eigen::Map<const VecL<12>>(m.data()));
    };
    EXPECT_JAC(jm, (num_jac<12, 6>(vec, x, c.h)), c.h);
  }
}

TYPED_TEST(SE3JacobianTest, Interpolate) {
  using T = TypeParam;
  for (const auto& c : cases<T>()) {
    // b = base x, so that log(a^-1 b) = log(x) is the hard place.
    const rigid::SE3<T> b = c.base * c.x;
    const L al = wide(c.base), bl = wide(b);
    for (const double s : {0.3, 0.7}) {
      const Ref sl = Ref(s);
      rigid::Matrix6<T> ja, jb;
      rigid::interpolate(c.base, b, T(s), ja, jb);
      EXPECT_JAC(
          ja, (num_jac<6, 6>([&](const L& y) { return rigid::interpolate(y, bl, sl); }, al, c.h)),
          c.h);
      EXPECT_JAC(
          jb, (num_jac<6, 6>([&](const L& y) { return rigid::interpolate(al, y, sl); }, bl, c.h)),
          c.h);
    }
    // The ends: interpolate(a, b, 0) = a and (a, b, 1) = b, so (J_a, J_b) = (I, 0) and (0, I)
    // in exact arithmetic. At s = 1, J_a = Ad_E^-1 - J_r(d) J_l^-1(d) cancels terms of size
    // |Ad| + |J_r| |J_l^-1|: the tolerance is relative to that sum.
    rigid::Matrix6<T> ja, jb;
    const rigid::Matrix6<T> id = rigid::Matrix6<T>::Identity();
    rigid::interpolate(c.base, b, T(0), ja, jb);
    EXPECT_LE(rigid_test::max_abs_diff(ja, id), Ref(512) * Ref(eps<T>())) << c.name;
    EXPECT_LE(rigid_test::max_abs_diff(jb, rigid::Matrix6<T>::Zero()), Ref(0)) << c.name;
    rigid::interpolate(c.base, b, T(1), ja, jb);
    const rigid::Matrix6<T> jr = rigid::SE3<T>::right_jacobian(c.xi);
    const Ref scale = wide(c.x.adjoint()).norm() + wide(jr).norm() * wide(jb).norm();
    EXPECT_LE(rigid_test::max_abs_diff(ja, rigid::Matrix6<T>::Zero()),
              Ref(512) * Ref(eps<T>()) * scale)
        << c.name;
    EXPECT_LE(rigid_test::max_abs_diff(jb, id), Ref(512) * Ref(eps<T>()) * scale) << c.name;
  }
}

// ----------------------------------------------------------------------------------------------
// Identities. Both sides are computed in T by different formulas; unless stated, the
// tolerance is 512 eps_T relative to the larger side (as tol<T>, without a finite difference).
// ----------------------------------------------------------------------------------------------

template <class T>
Ref id_tol() {
  return Ref(512) * Ref(eps<T>());
}

TYPED_TEST(SE3JacobianTest, LeftIsAdjointTimesRightAndRightOfMinus) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  for (const auto& c : cases<T>()) {
    rigid::Matrix6<T> jr, jr_neg;
    G::exp(c.xi, jr);
    G::exp(rigid::Vector6<T>(-c.xi), jr_neg);
    // J_l(xi) = J_r(-xi) against the Barfoot-Furgale closed form of left_jacobian (the Q
    // block), a formula independent of exp's Jacobian.
    const rigid::Matrix6<T> jl = G::left_jacobian(c.xi);
    EXPECT_LE(rel_err(jr_neg, jl), id_tol<T>()) << c.name;
    // J_l = Ad_exp(xi) J_r. Each entry of the product sums an O(1) rotation entry times an
    // entry of J_r or of hat(t) R (up to |v| or |t|): its rounding is relative to
    // |Ad| + |J_r|, not to |J_l|.
    const rigid::Matrix6<T> ad_jr = G::exp(c.xi).adjoint() * jr;
    const Ref scale = (wide(G::exp(c.xi).adjoint()).norm() + wide(jr).norm()) / wide(jl).norm();
    EXPECT_LE(rel_err(ad_jr, jl), id_tol<T>() * scale) << c.name;
    // exp's Jacobian equals the static right_jacobian (the same closed form at -xi).
    EXPECT_LE(rel_err(jr, G::right_jacobian(c.xi)), id_tol<T>()) << c.name;
  }
}

TYPED_TEST(SE3JacobianTest, RightTimesRightInverseIsIdentity) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  for (const auto& c : cases<T>()) {
    rigid::Matrix6<T> jr, jri;
    const G x = G::exp(c.xi, jr);
    const rigid::Vector6<T> xi = x.log(jri);
    // log's Jacobian is J_r^-1 at log(x) (= xi up to rounding; |w| < pi in every case).
    EXPECT_LE(rel_err(jri, G::right_jacobian_inverse(xi)), id_tol<T>()) << c.name;
    // J_r(xi) J_r^-1(xi) = I. Both are [[A, B], [0, A^{+-1}]] with |A| = O(1) and corners B
    // up to |v|: each product entry sums O(1) x O(|v|) terms, so the rounding is relative to
    // |J_r| + |J_r^-1|. jr * jri also carries the error of the recomputed xi = log(exp(xi))
    // (a few eps relative), which moves J_r^-1 by as much: twice the budget.
    const rigid::Matrix6<T> p = jr * G::right_jacobian_inverse(c.xi);
    const Ref scale = wide(jr).norm() + wide(jri).norm();
    EXPECT_LE(rigid_test::max_abs_diff(p, rigid::Matrix6<T>::Identity()), id_tol<T>() * scale)
        << c.name;
    EXPECT_LE(rigid_test::max_abs_diff(jr * jri, rigid::Matrix6<T>::Identity()),
              Ref(2) * id_tol<T>() * scale)
        << c.name;
  }
}

TYPED_TEST(SE3JacobianTest, AdjointOfInverseAndInverseJacobian) {
  using T = TypeParam;
  for (const auto& c : cases<T>()) {
    const rigid::Matrix6<T> ad = c.x.adjoint();
    const rigid::Matrix6<T> ad_inv = c.x.inverse().adjoint();
    // Ad_{X^-1} Ad_X = I: the corner sums O(1) x O(|t|) terms that cancel, so the rounding
    // is relative to |Ad| + |Ad^-1|.
    const Ref scale = wide(ad).norm() + wide(ad_inv).norm();
    EXPECT_LE(rigid_test::max_abs_diff(ad_inv * ad, rigid::Matrix6<T>::Identity()),
              id_tol<T>() * scale)
        << c.name;
    EXPECT_LE(
        rel_err(rigid::detail::se3_inverse_adjoint<T>(c.x.rotation().matrix(), c.x.translation()),
                ad_inv),
        id_tol<T>())
        << c.name;
    rigid::Matrix6<T> j;
    c.x.inverse(j);
    EXPECT_EQ(j, (-ad).eval()) << c.name;
  }
}

TYPED_TEST(SE3JacobianTest, BetweenIsInverseThenCompose) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  for (const auto& c : cases<T>()) {
    const G y = c.base * c.x;
    rigid::Matrix6<T> ja, jb, jinv, jca, jcb;
    const G z = c.base.between(y, ja, jb);
    const G z2 = c.base.inverse(jinv).compose(y, jca, jcb);
    EXPECT_EQ(z.coeffs(), z2.coeffs()) << c.name;  // the same arithmetic, bit for bit
    // Chain rule: J_between_this = J_compose_this(base^-1, y) J_inverse(base).
    const rigid::Matrix6<T> chained = jca * jinv;
    // Ad products: O(1) x O(|t|) terms (see above), relative to |J_compose| + |J_inverse|.
    const Ref scale = (wide(jca).norm() + wide(jinv).norm()) / wide(ja).norm();
    EXPECT_LE(rel_err(ja, chained), id_tol<T>() * scale) << c.name;
    EXPECT_EQ(jb, jcb) << c.name;
  }
}

TYPED_TEST(SE3JacobianTest, LeftVariantsFollowTheAdjointRecipe) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  for (const auto& c : cases<T>()) {
    const G& x = c.base;
    // exp(tau) X = X exp(Ad_X^-1 tau); J_tau = J_plus_tau(Ad_X^-1 tau) Ad_X^-1. The recipe
    // itself is ill-conditioned far from the origin: Ad_X^-1 tau has a linear part of size
    // |t| |w|, whose exp is then cancelled by X's translation, so its rounding grows like
    // |t|^2. It is checked for the poses of unit scale; the lplus Jacobians of the
    // large-translation poses are checked by finite differences above.
    const bool unit_scale = x.translation().norm() < T(10);
    const rigid::Matrix6<T> ad_inv = x.inverse().adjoint();
    const rigid::Vector6<T> tau_r = ad_inv * c.xi;
    rigid::Matrix6<T> jl_x, jl_t, jp_x, jp_t;
    const G l = x.lplus(c.xi, jl_x, jl_t);
    const G r = x.plus(tau_r, jp_x, jp_t);
    // The two sides differ by the rounding of Ad_X^-1 tau (|Ad^-1| |tau| eps) pushed through
    // exp: a few hundred eps relative to the pose scale.
    if (unit_scale) {
      EXPECT_TRUE(l.is_approx(r, T(512) * eps<T>())) << c.name;
      const rigid::Matrix6<T> recipe = jp_t * ad_inv;
      const Ref s1 = (wide(jp_t).norm() + wide(ad_inv).norm()) / wide(jl_t).norm();
      EXPECT_LE(rel_err(jl_t, recipe), id_tol<T>() * s1) << c.name;
    }
    EXPECT_EQ(jl_x, (rigid::Matrix6<T>::Identity()).eval()) << c.name;

    // log(Y X^-1) = Ad_X (Y (-) X); J_this = Ad_X J_minus_this, and by the product rule
    // J_other = J_apply_adjoint_this(Y (-) X) + Ad_X J_minus_other.
    const G y = c.x * x;
    rigid::Matrix6<T> jlm_y, jlm_x, jm_y, jm_x, jad_x;
    const rigid::Vector6<T> dl = y.lminus(x, jlm_y, jlm_x);
    const rigid::Vector6<T> dr = y.minus(x, jm_y, jm_x);
    const rigid::Vector6<T> dl2 = x.apply_adjoint(dr, jad_x);
    const rigid::Matrix6<T> ad = x.adjoint();
    // Both sides round by about eps (|Ad| |dr| + |t|) (the product Ad_X dr and the
    // translations of Y X^-1 and X^-1 Y): an absolute tolerance, as dl is 0 at the identity.
    const Ref s0 = wide(ad).norm() * (1 + wide(dr).norm()) + Ref(x.translation().norm());
    EXPECT_LE(rigid_test::max_abs_diff(dl, dl2), id_tol<T>() * s0) << c.name;
    const Ref s2 = (wide(ad).norm() + wide(jm_y).norm()) / wide(jlm_y).norm();
    EXPECT_LE(rel_err(jlm_y, (ad * jm_y).eval()), id_tol<T>() * s2) << c.name;
    const rigid::Matrix6<T> other = jad_x + ad * jm_x;
    const Ref s3 = (wide(jad_x).norm() + wide(ad).norm() + wide(jm_x).norm()) / wide(jlm_x).norm();
    EXPECT_LE(rel_err(jlm_x, other), id_tol<T>() * s3) << c.name;
  }
}

// ----------------------------------------------------------------------------------------------
// Exactly 0 and exactly pi; the values are unchanged by asking for Jacobians; blocks.
// ----------------------------------------------------------------------------------------------

template <class T>
void expect_all_jacobians_finite(const rigid::SE3<T>& x, const rigid::Vector6<T>& xi,
                                 const std::string& name) {
  using G = rigid::SE3<T>;
  rigid::Matrix6<T> a, b;
  x.log(a);
  EXPECT_TRUE(a.allFinite()) << name << " log\n" << a;
  G::exp(xi, a);
  EXPECT_TRUE(a.allFinite()) << name << " exp\n" << a;
  x.minus(G::identity(), a, b);
  EXPECT_TRUE(a.allFinite() && b.allFinite()) << name << " minus";
  x.lminus(G::identity(), a, b);
  EXPECT_TRUE(a.allFinite() && b.allFinite()) << name << " lminus";
  x.plus(xi, a, b);
  EXPECT_TRUE(a.allFinite() && b.allFinite()) << name << " plus";
  x.lplus(xi, a, b);
  EXPECT_TRUE(a.allFinite() && b.allFinite()) << name << " lplus";
  rigid::interpolate(G::identity(), x, T(0.5), a, b);
  EXPECT_TRUE(a.allFinite() && b.allFinite()) << name << " interpolate";
}

TYPED_TEST(SE3JacobianTest, FiniteAtExactlyZeroAndPi) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  const rigid::Vector3<T> t(T(0.3), T(-1), T(2));
  const rigid::Vector6<T> zero = rigid::Vector6<T>::Zero();
  expect_all_jacobians_finite(G::identity(), zero, "identity");
  expect_all_jacobians_finite(G::from_translation(t), zero, "translation");
  // Exact half turns: quaternion w = 0 exactly (rot_x(pi) has w = cos(pi/2) ~ 6e-17; these
  // have none).
  const std::vector<rigid::Vector4<T>> half_turns = {rigid::Vector4<T>(T(1), T(0), T(0), T(0)),
                                                     rigid::Vector4<T>(T(0), T(0.6), T(0.8), T(0))};
  for (const auto& q : half_turns) {
    const G x(
        rigid::SO3<T>::from_quaternion(rigid::Quaternion<T>::from_xyzw(q(0), q(1), q(2), q(3))), t);
    const rigid::Vector6<T> xi = stack6<T>(t, rigid::pi<T>() * q.template head<3>());
    expect_all_jacobians_finite(x, xi, "half turn");
    // At exactly pi: log's Jacobian against J_r^-1 at the log (the static closed form).
    rigid::Matrix6<T> j;
    const rigid::Vector6<T> l = x.log(j);
    EXPECT_LE(rel_err(j, G::right_jacobian_inverse(l)), id_tol<T>());
  }
}

/// The derivative coefficients of detail/math.hpp against their closed forms in long double
/// with long double sin and cos, on both sides of each series threshold (t^2 = 4 and 10).
/// The long double closed forms cancel at small t (a' by 2/t^2, c' by 45/h^4): from t = 0.3
/// (a', b') and t = 0.7 (c') their error stays below 1e-16 relative. The T value is within
/// 128 eps_T: the series are exact to rounding (a few eps), the T closed forms above the
/// thresholds lose at most a factor 37 (c') or 6 (a') of their inputs' half-ulp roundings.
TYPED_TEST(SE3JacobianTest, DerivativeCoefficients) {
  using T = TypeParam;
  for (const double td : {0.3, 0.7, 1.5, 1.99, 2.01, 2.5, 3.0, 3.14159, 3.16, 3.17, 4.0}) {
    const T t = T(td);
    const Ref tl = Ref(t);
    const Ref s = tl * tl;
    const Ref h = tl / 2;
    // c' = (h^2/(2 sin^2 h) + h cot h/2 - 1)/t^4, only used for t <= pi (log's range).
    if (td >= 0.7 && td <= 3.1416) {
      const Ref ref =
          (h * h / (2 * std::sin(h) * std::sin(h)) + h * std::cos(h) / std::sin(h) / 2 - 1) /
          (s * s);
      const T dc = rigid::detail::inverse_jacobian_coefficient_derivative(
          t * t, T(h / std::sin(h)), T(h * std::cos(h) / std::sin(h)));
      EXPECT_LE(std::abs(Ref(dc) - ref) / ref, Ref(128) * Ref(eps<T>())) << "c' at t=" << td;
    }
    const Ref a = (1 - std::cos(tl)) / s, b = (tl - std::sin(tl)) / (s * tl);
    const Ref da_ref = (1 - 2 * a - s * b) / (2 * s), db_ref = (a - 3 * b) / (2 * s);
    T cos_half, sinc_half, at, bt, da, db;
    rigid::detail::se3_exp_coefficients(t * t, cos_half, sinc_half, at, bt);
    rigid::detail::se3_exp_coefficient_derivatives(t * t, at, bt, da, db);
    EXPECT_LE(std::abs(Ref(da) - da_ref) / std::abs(da_ref), Ref(128) * Ref(eps<T>()))
        << "a' at t=" << td;
    EXPECT_LE(std::abs(Ref(db) - db_ref) / std::abs(db_ref), Ref(128) * Ref(eps<T>()))
        << "b' at t=" << td;
  }
}

TYPED_TEST(SE3JacobianTest, ValuesUnchangedByJacobians) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  for (const auto& c : cases<T>()) {
    rigid::Matrix6<T> a, b;
    EXPECT_EQ(c.x.log(a), c.x.log()) << c.name;
    EXPECT_EQ(G::exp(c.xi, a).coeffs(), G::exp(c.xi).coeffs()) << c.name;
    EXPECT_EQ(c.x.inverse(a).coeffs(), c.x.inverse().coeffs()) << c.name;
    EXPECT_EQ(c.base.compose(c.x, a, b).coeffs(), (c.base * c.x).coeffs()) << c.name;
    EXPECT_EQ(c.base.plus(c.tau, a, b).coeffs(), (c.base * G::exp(c.tau)).coeffs()) << c.name;
    Eigen::Matrix<T, 3, 6> j36;
    EXPECT_EQ(c.x.act(c.point, j36), c.x * c.point) << c.name;
    const G y = c.base * c.x;
    EXPECT_EQ(rigid::interpolate(c.base, y, T(0.3), a, b).coeffs(),
              rigid::interpolate(c.base, y, T(0.3)).coeffs())
        << c.name;
    EXPECT_EQ(rigid::interpolate(c.base, y, T(0.3), a).coeffs(),
              rigid::interpolate(c.base, y, T(0.3)).coeffs())
        << c.name;
  }
}

TYPED_TEST(SE3JacobianTest, JacobianLandsInABlockOfALargerMatrix) {
  using T = TypeParam;
  using G = rigid::SE3<T>;
  auto g = rigid_test::make_rng(7);
  const G x = G::random(g), y = G::random(g);
  const rigid::Vector3<T> p = rigid_test::random_vec<T, 3>(g);
  const T sentinel = T(7.25);
  Eigen::Matrix<T, 12, 20> big = Eigen::Matrix<T, 12, 20>::Constant(sentinel);
  rigid::Matrix6<T> jlog, ja, jb;
  Eigen::Matrix<T, 3, 6> jact;
  x.log(big.template block<6, 6>(2, 3));
  x.log(jlog);
  x.compose(y, big.template block<6, 6>(0, 10), big.template block<6, 6>(6, 14));
  x.compose(y, ja, jb);
  x.act(p, big.template block<3, 6>(9, 3));
  x.act(p, jact);
  // The four blocks are disjoint.
  EXPECT_EQ((big.template block<6, 6>(2, 3)), jlog);
  EXPECT_EQ((big.template block<6, 6>(0, 10)), ja);
  EXPECT_EQ((big.template block<6, 6>(6, 14)), jb);
  EXPECT_EQ((big.template block<3, 6>(9, 3)), jact);
  int untouched = 0;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 12; ++i) {
      const bool in_log = i >= 2 && i < 8 && j >= 3 && j < 9;
      const bool in_a = i < 6 && j >= 10 && j < 16;
      const bool in_b = i >= 6 && j >= 14 && j < 20;
      const bool in_act = i >= 9 && j >= 3 && j < 9;
      if (!in_log && !in_a && !in_b && !in_act) {
        EXPECT_EQ(big(i, j), sentinel) << i << "," << j;
        ++untouched;
      }
    }
  EXPECT_EQ(untouched, 12 * 20 - 3 * 36 - 18);
  // A Map over the same storage gives the same Jacobian as the pose itself.
  const Eigen::Map<const G> mx(x.data());
  rigid::Matrix6<T> jm;
  mx.log(jm);
  EXPECT_EQ(jm, jlog);
}

}  // namespace
