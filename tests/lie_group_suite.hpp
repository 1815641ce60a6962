// The generic Lie-group property suite: one GoogleTest typed suite that every group runs.
//
// A group G joins by one entry in the type list of test_lie_groups.cpp and one
// GroupSampler<G> specialisation: its name, the dimension of the points it acts on, how to draw
// random elements and a tangent of a given rotation angle, and its hard elements. The suite
// reads everything else through LieGroupAdapter<G>, whose default serves every group with
// rigid's member vocabulary (Scalar, DoF, num_parameters, Tangent, exp, log, inverse, compose,
// between, plus, minus, lplus, lminus, act, adjoint, apply_adjoint, left/right Jacobians and
// their inverses, matrix(), interpolate, Eigen::Map over the raw parameters), and which converts
// a Tangent that is a plain scalar (SO2's angle) to and from the 1-vector the Jacobians'
// columns index.
//
// What it asserts, for every group and scalar:
// - group axioms: identity, associativity, inverse on both sides, matrix() a homomorphism;
// - exp/log: log(exp(tau)) = tau over random tangents, tiny ones (1e-300 .. 1e-8) and rotation
//   angles near pi; exp(log(X)) = X for random and hard elements, exactly at pi included;
// - hat/vee: vee(hat(tau)) = tau exactly, hat linear, exp(tau).matrix() = expm(hat(tau)) with
//   a long double scaling-and-squaring Taylor series as the independent matrix exponential;
// - adjoint: X exp(tau) X^-1 = exp(Ad_X tau), Ad_X hat form, Ad_{XY} = Ad_X Ad_Y,
//   Ad_{X^-1} = Ad_X^-1, apply_adjoint(tau) = Ad_X tau;
// - every Jacobian the groups offer against long double central differences of its definition
//   (Sola, Deray & Atchuthan 2018: J = d(f(X (+) d) (-) f(X))/d d at d = 0, X (+) d = X exp(d),
//   Y (-) X = log(X^-1 Y)), with vectors differenced plainly;
// - Map agreement: Eigen::Map<G> and Eigen::Map<const G> over the raw parameters give results
//   bit-identical to the owned G, Jacobians included, and writes through a Map land in memory;
// - Map semantics: Coeffs and the noexcept operations, a copy of a Map views the same memory,
//   Map = Map copies values (never rebinds), Eigen::Aligned16 views over aligned memory.
//
// Hard cases follow Sophus's and manif's group tests: quaternions with w = +-1e-12 (a hair from
// a half turn), a negative-w near-identity quaternion, half turns about generic axes (a half
// turn conjugated by a rotation), tangents longer than pi (exp wraps), and rotation angles of
// 1e-10, 1e-6 and pi - 1e-6.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rigid/se2.hpp"
#include "rigid/se23.hpp"
#include "rigid/se3.hpp"
#include "rigid/sim3.hpp"
#include "rigid/so2.hpp"
#include "rigid/so3.hpp"
#include "test_util.hpp"

namespace rigid_test {

/// G with its scalar replaced by U: rebind_t<SO3<float>, long double> = SO3<long double>.
template <class G, class U>
struct rebind;
template <template <class> class Group, class T, class U>
struct rebind<Group<T>, U> {
  using type = Group<U>;
};
template <class G, class U>
using rebind_t = typename rebind<G, U>::type;

/// What the suite needs to know of each group that its member vocabulary does not say: the
/// name, the dimension of the points it acts on, random elements, a tangent with a given
/// rotation angle, the hard elements. The one specialisation a new group writes.
template <class G>
struct GroupSampler;

/// True when G has a static member hat(Tangent).
template <class G, class = void>
struct has_member_hat : std::false_type {};
template <class G>
struct has_member_hat<G, std::void_t<decltype(G::hat(std::declval<typename G::Tangent>()))>>
    : std::true_type {};

/// The view the suite has of a group: its tangent as a DoF-vector, its matrix form, and the
/// calls that take or return a tangent, converted. It fits every group with rigid's member
/// vocabulary, whether its Tangent is an Eigen vector or a plain scalar; a group that differs
/// further specialises it.
template <class G>
struct LieGroupAdapter {
  using Scalar = typename G::Scalar;
  static constexpr int DoF = G::DoF;
  static constexpr int num_parameters = G::num_parameters;
  /// The tangent as a column vector (what the Jacobians' columns index).
  using Vec = Eigen::Matrix<Scalar, DoF, 1>;
  /// The matrix form: matrix() and hat(tau) are N x N.
  static constexpr int N = decltype(std::declval<G>().matrix())::RowsAtCompileTime;
  /// Points acted on, in Cartesian coordinates (the group's sampler says how many).
  static constexpr int PointDim = GroupSampler<G>::point_dim;
  using Point = Eigen::Matrix<Scalar, PointDim, 1>;
  using Mat = Eigen::Matrix<Scalar, N, N>;

  using Tangent = typename G::Tangent;
  /// A scalar tangent (SO2's angle) is the one entry of a 1-vector; a vector tangent is itself.
  static constexpr bool scalar_tangent = std::is_same_v<Tangent, Scalar>;
  static Vec to_vec(const Tangent& t) {
    if constexpr (scalar_tangent) {
      Vec v;
      v(0) = t;
      return v;
    } else {
      return Vec(t);
    }
  }
  static Tangent from_vec(const Vec& v) {
    if constexpr (scalar_tangent) {
      return v(0);
    } else {
      return Tangent(v);
    }
  }
  static G exp(const Vec& v) { return G::exp(from_vec(v)); }
  static Vec log(const G& x) { return to_vec(x.log()); }
  /// hat and vee: the group's static members where it has them (SO2, SE2, Sim3 and SE23, whose
  /// tangents or matrices share their types with other groups'), else the free functions.
  static Mat hat(const Vec& v) {
    if constexpr (has_member_hat<G>::value) {
      return G::hat(from_vec(v));
    } else {
      return rigid::hat(from_vec(v));
    }
  }
  static Vec vee(const Mat& m) {
    if constexpr (has_member_hat<G>::value) {
      return to_vec(G::vee(m));
    } else {
      return to_vec(rigid::vee(m));
    }
  }
  /// x.apply_adjoint(tau, J...) with tau converted (X may be a Map of G).
  template <class X, class... J>
  static Vec apply_adjoint(const X& x, const Vec& v, J&&... j) {
    return to_vec(x.apply_adjoint(from_vec(v), std::forward<J>(j)...));
  }
};

/// SO3: its tangent is the rotation vector w; random elements Haar-uniform.
template <class T>
struct GroupSampler<rigid::SO3<T>> {
  using G = rigid::SO3<T>;
  using V = Eigen::Matrix<T, 3, 1>;
  static constexpr const char* name() { return "SO3"; }
  static constexpr int point_dim = 3;
  template <class R>
  static G random(R& g) {
    return G::random(g);
  }
  /// A tangent whose rotation angle is `angle`, about a random axis.
  template <class R>
  static V tangent_with_angle(R& g, T angle) {
    return random_unit<T>(g) * angle;
  }
  /// Sophus's and manif's hard elements, and those of the cube's rotation group.
  static std::vector<G> hard_elements() {
    std::vector<G> out;
    const auto q = [](double w, double x, double y, double z) {
      const double n = std::sqrt(w * w + x * x + y * y + z * z);
      return G::from_quaternion_unchecked(
          rigid::Quaternion<T>::from_wxyz(T(w / n), T(x / n), T(y / n), T(z / n)));
    };
    out.push_back(G::identity());
    out.push_back(q(1e-12, 0, 1, 0));   // a hair short of a half turn about y
    out.push_back(q(-1e-12, 0, 1, 0));  // the same, past it (w < 0)
    out.push_back(q(-1, 1e-5, 0, 0));   // near the identity, stored with w < 0
    out.push_back(q(0, 1, 0, 0));       // a half turn about x, exactly
    out.push_back(q(0, -2, 1, 2));      // a half turn about a generic axis
    out.push_back(G::exp(V(T(0), T(0), T(1e-5))));
    const G a = G::exp(V(T(0.3), T(0.5), T(0.1)));
    out.push_back(a * q(0, 1, 0, 0) * a.inverse());  // a half turn, conjugated
    for (const auto& m : cube_rotations<T>()) out.push_back(G::from_matrix_unchecked(m));
    return out;
  }
  /// The rotation angle of a tangent.
  static T angle(const V& v) { return v.norm(); }
};

/// SE3: tangent (v, w), linear first; random poses with translations in [-1, 1]^3.
template <class T>
struct GroupSampler<rigid::SE3<T>> {
  using G = rigid::SE3<T>;
  using V = Eigen::Matrix<T, 6, 1>;
  static constexpr const char* name() { return "SE3"; }
  static constexpr int point_dim = 3;
  template <class R>
  static G random(R& g) {
    return G::random(g);
  }
  template <class R>
  static V tangent_with_angle(R& g, T angle) {
    V v;
    v.template head<3>() = random_vec<T, 3>(g);
    v.template tail<3>() = random_unit<T>(g) * angle;
    return v;
  }
  static std::vector<G> hard_elements() {
    std::vector<G> out;
    std::mt19937_64 g(77);
    for (const auto& r : GroupSampler<rigid::SO3<T>>::hard_elements()) {
      out.push_back(G::from_rotation(r));
      out.push_back(G(r, random_vec<T, 3>(g)));
    }
    out.push_back(G::from_translation(rigid::Vector3<T>(T(1), T(-3), T(0.5))));
    return out;
  }
  static T angle(const V& v) { return v.template tail<3>().norm(); }
};

/// Sim3: tangent (v, w, sigma); random similarities with translations in [-1, 1]^3 and
/// log-scales in [-1, 1].
template <class T>
struct GroupSampler<rigid::Sim3<T>> {
  using G = rigid::Sim3<T>;
  using V = Eigen::Matrix<T, 7, 1>;
  static constexpr const char* name() { return "Sim3"; }
  static constexpr int point_dim = 3;
  template <class R>
  static G random(R& g) {
    return G::random(g);
  }
  template <class R>
  static V tangent_with_angle(R& g, T angle) {
    V v;
    v.template head<3>() = random_vec<T, 3>(g);
    v.template segment<3>(3) = random_unit<T>(g) * angle;
    v(6) = T(std::uniform_real_distribution<double>(-1, 1)(g));
    return v;
  }
  /// SE3's hard elements at scales 1, 2 and 1/3, and a scale a hair from 1.
  static std::vector<G> hard_elements() {
    std::vector<G> out;
    for (const auto& x : GroupSampler<rigid::SE3<T>>::hard_elements())
      for (const double s : {1.0, 2.0, 1.0 / 3.0, 1.0 + 1e-7})
        out.push_back(G(x.rotation(), x.translation(), T(s)));
    return out;
  }
  static T angle(const V& v) { return v.template segment<3>(3).norm(); }
};

/// SE23: tangent (rho_v, rho_p, w); random extended poses with velocity and position in
/// [-1, 1]^3.
template <class T>
struct GroupSampler<rigid::SE23<T>> {
  using G = rigid::SE23<T>;
  using V = Eigen::Matrix<T, 9, 1>;
  static constexpr const char* name() { return "SE23"; }
  static constexpr int point_dim = 3;
  template <class R>
  static G random(R& g) {
    return G::random(g);
  }
  template <class R>
  static V tangent_with_angle(R& g, T angle) {
    V v;
    v.template head<6>() = random_vec<T, 6>(g);
    v.template tail<3>() = random_unit<T>(g) * angle;
    return v;
  }
  /// SE3's hard elements with a random velocity.
  static std::vector<G> hard_elements() {
    std::vector<G> out;
    std::mt19937_64 g(78);
    for (const auto& x : GroupSampler<rigid::SE3<T>>::hard_elements())
      out.push_back(G(x, random_vec<T, 3>(g)));
    return out;
  }
  static T angle(const V& v) { return v.template tail<3>().norm(); }
};

/// SO2: its tangent is the angle (the suite's 1-vector); random elements Haar-uniform.
template <class T>
struct GroupSampler<rigid::SO2<T>> {
  using G = rigid::SO2<T>;
  using V = Eigen::Matrix<T, 1, 1>;
  static constexpr const char* name() { return "SO2"; }
  static constexpr int point_dim = 2;
  template <class R>
  static G random(R& g) {
    return G::random(g);
  }
  /// The angle +-angle, the sign random.
  template <class R>
  static V tangent_with_angle(R& g, T angle) {
    return V(std::bernoulli_distribution(0.5)(g) ? angle : T(-angle));
  }
  /// The half turn stored with +0 and with -0, a hair either side of it, quarter turns, and
  /// tiny angles.
  static std::vector<G> hard_elements() {
    std::vector<G> out;
    const auto z = [](double c, double s) {
      const double n = std::sqrt(c * c + s * s);
      return G::from_unit_complex_unchecked(T(c / n), T(s / n));
    };
    out.push_back(G::identity());
    out.push_back(z(-1, 0));       // a half turn, exactly
    out.push_back(z(-1, -0.0));    // the same, stored with -0
    out.push_back(z(-1, 1e-12));   // a hair short of a half turn
    out.push_back(z(-1, -1e-12));  // a hair past it
    out.push_back(z(0, 1));        // quarter turns
    out.push_back(z(0, -1));
    out.push_back(z(1, 1e-300));  // tiny angles (1e-300 is 0 in float)
    out.push_back(z(1, -1e-8));
    out.push_back(G::exp(T(1e-5)));
    return out;
  }
  static T angle(const V& v) { return std::abs(v(0)); }
};

/// SE2: tangent (vx, vy, w), linear first; random poses with translations in [-1, 1]^2.
template <class T>
struct GroupSampler<rigid::SE2<T>> {
  using G = rigid::SE2<T>;
  using V = Eigen::Matrix<T, 3, 1>;
  static constexpr const char* name() { return "SE2"; }
  static constexpr int point_dim = 2;
  template <class R>
  static G random(R& g) {
    return G::random(g);
  }
  template <class R>
  static V tangent_with_angle(R& g, T angle) {
    const Eigen::Matrix<T, 2, 1> v = random_vec<T, 2>(g);
    return V(v(0), v(1), GroupSampler<rigid::SO2<T>>::tangent_with_angle(g, angle)(0));
  }
  static std::vector<G> hard_elements() {
    std::vector<G> out;
    std::mt19937_64 g(78);
    for (const auto& r : GroupSampler<rigid::SO2<T>>::hard_elements()) {
      out.push_back(G::from_rotation(r));
      out.push_back(G(r, random_vec<T, 2>(g)));
    }
    out.push_back(G::from_translation(Eigen::Matrix<T, 2, 1>(T(1), T(-3))));
    return out;
  }
  static T angle(const V& v) { return std::abs(v(2)); }
};

/// Tolerances and the step of the reference differences, per scalar type.
template <class T>
struct Precision {
  /// k units in the last place of T, as a long double.
  static Ref ulp(int k) { return Ref(k) * Ref(eps<T>()); }
  /// Step of the long double central differences. Truncation h^2 |f'''|/6 and rounding
  /// eps_ld |f|/h are both below 1e-12 at h = 1e-7 for the O(1)-sized functions here, far
  /// under either scalar's tolerance, and 1e-7 stays ten times inside the 1e-6 that separates
  /// the nearest test point from log's cut at a half turn.
  static Ref step() { return Ref(1e-7); }
  /// A Jacobian in T: a few dozen roundings of eps_T on entries bounded by |J|, coefficients
  /// that lose at most a factor ~40 to cancellation (see detail/math.hpp), so 512 eps_T
  /// relative; 2e-11 for the reference difference (its error above, 20x).
  static Ref jacobian() { return ulp(512) + Ref(2e-11); }
};

/// Matrix exponential in long double: scaling and squaring with a Taylor series, independent
/// of every closed form in rigid. |A / 2^s| <= 1/4 and 30 terms leave a truncation below
/// 4^-30 / 30!, far under eps_ld.
template <int N>
Eigen::Matrix<Ref, N, N> expm(const Eigen::Matrix<Ref, N, N>& a) {
  using M = Eigen::Matrix<Ref, N, N>;
  int s = 0;
  Ref norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  while (norm > Ref(0.25)) {
    norm /= 2;
    ++s;
  }
  const M b = a / std::ldexp(Ref(1), s);
  M term = M::Identity(), sum = M::Identity();
  for (int k = 1; k <= 30; ++k) {
    term = (term * b / Ref(k)).eval();
    sum += term;
  }
  for (int i = 0; i < s; ++i) sum = (sum * sum).eval();
  return sum;
}

/// The types and reference helpers of the suite for G (kept out of the fixture, so that the
/// tests' local aliases do not shadow its members).
template <class G>
struct LieGroupKit {
  using A = LieGroupAdapter<G>;
  using S = GroupSampler<G>;
  using T = typename A::Scalar;
  using Vec = typename A::Vec;
  using Point = typename A::Point;
  using Mat = typename A::Mat;
  static constexpr int DoF = A::DoF;
  static constexpr int PointDim = A::PointDim;
  using Jac = Eigen::Matrix<T, DoF, DoF>;
  using GL = rebind_t<G, Ref>;
  using AL = LieGroupAdapter<GL>;
  using VecL = typename AL::Vec;
  using JacL = Eigen::Matrix<Ref, DoF, DoF>;

  static GL ref(const G& x) { return x.template cast<Ref>(); }
  static VecL ref(const Vec& v) { return v.template cast<Ref>(); }

  /// Tangents with rotation angles 0, 1e-10, 1e-6, 1e-3, pi - 1e-6 and random ones in
  /// [0.1, 3]: the points of every Jacobian test (exactly pi is left out: log's derivative is
  /// one-sided there).
  template <class R>
  static std::vector<Vec> jacobian_tangents(R& g) {
    std::vector<Vec> out;
    for (const double a : {0.0, 1e-10, 1e-6, 1e-3, 3.141592653589793 - 1e-6})
      out.push_back(S::tangent_with_angle(g, T(a)));
    std::uniform_real_distribution<double> u(0.1, 3.0);
    for (int n = 0; n < 6; ++n) out.push_back(S::tangent_with_angle(g, T(u(g))));
    return out;
  }

  /// Central difference of f at x, for x and f(x) each a group element (perturbed on the
  /// right, X exp(d); differenced by log(Y0^-1 Y)) or a vector (x + d; f - f0).
  template <int M, int K, class F, class X>
  static Eigen::Matrix<Ref, M, K> num_jac(F&& f, const X& x) {
    const Ref h = Precision<T>::step();
    const auto f0 = f(x);
    Eigen::Matrix<Ref, M, K> j;
    for (int i = 0; i < K; ++i) {
      Eigen::Matrix<Ref, K, 1> d = Eigen::Matrix<Ref, K, 1>::Zero();
      d(i) = h;
      j.col(i) =
          (diff(f(perturb(x, d)), f0) - diff(f(perturb(x, Eigen::Matrix<Ref, K, 1>(-d))), f0)) /
          (Ref(2) * h);
    }
    return j;
  }

  static GL perturb(const GL& x, const VecL& d) { return x * AL::exp(d); }
  template <int K>
  static Eigen::Matrix<Ref, K, 1> perturb(const Eigen::Matrix<Ref, K, 1>& x,
                                          const Eigen::Matrix<Ref, K, 1>& d) {
    return x + d;
  }
  static VecL diff(const GL& y, const GL& y0) { return AL::log(GL(y0.inverse() * y)); }
  template <int K>
  static Eigen::Matrix<Ref, K, 1> diff(const Eigen::Matrix<Ref, K, 1>& y,
                                       const Eigen::Matrix<Ref, K, 1>& y0) {
    return y - y0;
  }

  /// |a - b| in the matrix form, relative to 1 + |b| (translations scale with the pose).
  static Ref matrix_err(const G& a, const G& b) {
    const Eigen::Matrix<Ref, A::N, A::N> mb = b.matrix().template cast<Ref>();
    return (a.matrix().template cast<Ref>() - mb).norm() / (1 + mb.norm());
  }

  // The tests, one function each (run by the typed tests below).

  static void group_axioms() {
    auto g = make_rng(1901);
    const Ref tol = Precision<T>::ulp(16);
    EXPECT_EQ(G().coeffs(), G::identity().coeffs());
    EXPECT_EQ(G::identity().matrix(), Mat::Identity());
    EXPECT_EQ(A::log(G::identity()), Vec::Zero());
    std::vector<G> xs = S::hard_elements();
    for (int n = 0; n < 50; ++n) xs.push_back(S::random(g));
    for (const G& a : xs) {
      const G b = S::random(g), c = S::random(g);
      EXPECT_LE(matrix_err((a * b) * c, a * (b * c)), tol);
      EXPECT_LE(matrix_err(a * G::identity(), a), tol);
      EXPECT_LE(matrix_err(G::identity() * a, a), tol);
      EXPECT_LE(matrix_err(a * a.inverse(), G::identity()), tol);
      EXPECT_LE(matrix_err(a.inverse() * a, G::identity()), tol);
      EXPECT_LE(matrix_err(a.inverse().inverse(), a), tol);
      // matrix() is a homomorphism, and the inverse is the matrix inverse.
      EXPECT_LE(max_abs_diff((a * b).matrix(), a.matrix() * b.matrix()), tol * 4);
      EXPECT_LE(max_abs_diff(a.inverse().matrix(), a.matrix().inverse()), tol * 4);
      // compose and between are the products they name; *= is *.
      EXPECT_EQ(a.compose(b).coeffs(), (a * b).coeffs());
      EXPECT_LE(matrix_err(a.between(b), a.inverse() * b), tol);
      G d = a;
      d *= b;
      EXPECT_EQ(d.coeffs(), (a * b).coeffs());
    }
  }

  static void exp_log_round_trip() {
    auto g = make_rng(1902);
    const double pi = 3.141592653589793;
    // log(exp(tau)) = tau: each a few ulp, the composition 8 ulp relative.
    std::vector<Vec> taus;
    for (int n = 0; n < 100; ++n)
      taus.push_back(
          S::tangent_with_angle(g, T(std::uniform_real_distribution<double>(0, 3.1)(g))));
    // Near pi, the offsets T can hold apart from pi (16 ulp of pi or more).
    for (const double d : {1e-3, 1e-6, 1e-9, 1e-12})
      if (d > 16 * pi * double(eps<T>()))
        for (int n = 0; n < 10; ++n) taus.push_back(S::tangent_with_angle(g, T(pi - d)));
    for (const Vec& tau : taus) {
      EXPECT_LE(rel_err(A::log(A::exp(tau)), tau), Precision<T>::ulp(8))
          << "angle " << double(S::angle(tau));
    }
    // Tiny tangents, the whole tangent scaled (1e-300 underflows to 0 in float and is skipped).
    for (const double s : {1e-300, 1e-200, 1e-100, 1e-30, 1e-20, 1e-15, 1e-10, 1e-8}) {
      for (int n = 0; n < 10; ++n) {
        const Vec tau = (random_vec<Ref, DoF>(g) * Ref(s)).template cast<T>();
        if (tau.norm() == 0) continue;
        EXPECT_LE(rel_err(A::log(A::exp(tau)), tau), Precision<T>::ulp(8)) << "scale " << s;
      }
      // A tiny rotation with an O(1) linear part.
      const Vec tau = S::tangent_with_angle(g, T(s));
      EXPECT_LE(rel_err(A::log(A::exp(tau)), tau), Precision<T>::ulp(8)) << "angle " << s;
    }
    // exp(log(X)) = X for random and hard elements, half turns exactly included (there log
    // picks one of the two tangents; either maps back to X).
    std::vector<G> xs = S::hard_elements();
    for (int n = 0; n < 100; ++n) xs.push_back(S::random(g));
    for (const G& x : xs) {
      const Vec l = A::log(x);
      EXPECT_LE(matrix_err(A::exp(l), x), Precision<T>::ulp(8));
      EXPECT_LE(S::angle(l), T(pi) * (1 + eps<T>()));
    }
  }

  static void hat_vee_and_matrix_exponential() {
    constexpr int N = A::N;
    auto g = make_rng(1903);
    std::vector<Vec> taus;
    for (int n = 0; n < 40; ++n) taus.push_back(random_vec<T, DoF>(g, 2.0));
    for (const double a : {0.0, 1e-10, 1e-6, 1e-3, 1.0, 3.0, 3.141592653589793, 4.0, 20.0})
      taus.push_back(S::tangent_with_angle(g, T(a)));
    for (const Vec& tau : taus) {
      const Vec sigma = random_vec<T, DoF>(g);
      EXPECT_EQ(A::vee(A::hat(tau)), tau);
      // hat is linear (exact up to the rounding of one addition per entry).
      EXPECT_LE(max_abs_diff(A::hat(Vec(tau + sigma)), A::hat(tau) + A::hat(sigma)),
                Precision<T>::ulp(2) * (1 + Ref(tau.norm() + sigma.norm())));
      // exp(tau).matrix() = expm(hat(tau)): relative to the size of the matrix (the translation
      // of SE3 grows with the tangent). 16 ulp: exp's coefficients are a few ulp each.
      const Eigen::Matrix<Ref, N, N> expected = expm<N>(A::hat(tau).template cast<Ref>());
      EXPECT_LE(max_abs_diff(A::exp(tau).matrix(), expected),
                Precision<T>::ulp(16) * (1 + expected.norm()))
          << "tau = " << tau.transpose();
    }
  }

  static void adjoint_identities() {
    auto g = make_rng(1904);
    const Ref tol = Precision<T>::ulp(32);
    std::vector<G> xs = S::hard_elements();
    for (int n = 0; n < 50; ++n) xs.push_back(S::random(g));
    for (const G& x : xs) {
      const G y = S::random(g);
      const Vec tau = random_vec<T, DoF>(g);
      const Jac ad = x.adjoint();
      // X exp(tau) X^-1 = exp(Ad_X tau), and Ad_X tau = vee(X hat(tau) X^-1).
      EXPECT_LE(matrix_err(x * A::exp(tau) * x.inverse(), A::exp(Vec(ad * tau))), tol);
      EXPECT_LE(max_abs_diff(A::vee(x.matrix() * A::hat(tau) * x.inverse().matrix()), ad * tau),
                tol);
      // Ad_{XY} = Ad_X Ad_Y; Ad_{X^-1} = Ad_X^-1.
      EXPECT_LE(max_abs_diff((x * y).adjoint(), ad * y.adjoint()), tol);
      EXPECT_LE(max_abs_diff(x.inverse().adjoint() * ad, Jac::Identity()), tol);
      EXPECT_LE(max_abs_diff(x.inverse().adjoint(), ad.inverse()), tol);
      // apply_adjoint is Ad_X tau without the matrix.
      EXPECT_LE(max_abs_diff(A::apply_adjoint(x, tau), ad * tau), tol);
    }
  }

  static void jacobians_of_exp_log_inverse() {
    constexpr int D = DoF;
    auto g = make_rng(1905);
    const Ref tol = Precision<T>::jacobian();
    for (const Vec& tau : jacobian_tangents(g)) {
      SCOPED_TRACE(::testing::Message() << "angle " << double(S::angle(tau)));
      const auto ta = A::from_vec(tau);
      const G x = G::exp(ta);
      const GL xl = ref(x);
      const VecL taul = ref(tau);
      Jac j;
      G::exp(ta, j);
      EXPECT_LE(rel_err(j, num_jac<D, D>([](const VecL& v) { return AL::exp(v); }, taul)), tol)
          << "exp";
      x.log(j);
      EXPECT_LE(rel_err(j, num_jac<D, D>([](const GL& y) { return AL::log(y); }, xl)), tol)
          << "log";
      x.inverse(j);
      EXPECT_LE(rel_err(j, num_jac<D, D>([](const GL& y) { return GL(y.inverse()); }, xl)), tol)
          << "inverse";
      // J_r(tau): exp(tau + d) = exp(tau) exp(J_r d); J_l(tau): exp(tau + d) = exp(J_l d) exp(tau).
      const GL e = AL::exp(taul);
      const auto jr =
          num_jac<D, D>([&](const VecL& v) { return AL::log(GL(e.inverse() * AL::exp(v))); }, taul);
      const auto jl =
          num_jac<D, D>([&](const VecL& v) { return AL::log(GL(AL::exp(v) * e.inverse())); }, taul);
      EXPECT_LE(rel_err(G::right_jacobian(ta), jr), tol) << "right_jacobian";
      EXPECT_LE(rel_err(G::left_jacobian(ta), jl), tol) << "left_jacobian";
      // J_r^-1(tau) = d log(exp(tau) exp(d)) / d d; J_l^-1(tau) = d log(exp(d) exp(tau)) / d d.
      const VecL zero = VecL::Zero();
      const auto jri =
          num_jac<D, D>([&](const VecL& d) { return AL::log(GL(e * AL::exp(d))); }, zero);
      const auto jli =
          num_jac<D, D>([&](const VecL& d) { return AL::log(GL(AL::exp(d) * e)); }, zero);
      EXPECT_LE(rel_err(G::right_jacobian_inverse(ta), jri), tol) << "right_jacobian_inverse";
      EXPECT_LE(rel_err(G::left_jacobian_inverse(ta), jli), tol) << "left_jacobian_inverse";
      // The analytic ones among themselves: J_r J_r^-1 = I, J_l = Ad_exp(tau) J_r, J_l(tau) =
      // J_r(-tau), and exp's and log's Jacobians are J_r and J_r^-1.
      EXPECT_LE(
          max_abs_diff(G::right_jacobian(ta) * G::right_jacobian_inverse(ta), Jac::Identity()),
          Precision<T>::ulp(64));
      EXPECT_LE(max_abs_diff(G::left_jacobian(ta) * G::left_jacobian_inverse(ta), Jac::Identity()),
                Precision<T>::ulp(64));
      EXPECT_LE(rel_err(G::left_jacobian(ta), x.adjoint() * G::right_jacobian(ta)),
                Precision<T>::ulp(64));
      EXPECT_EQ(G::left_jacobian(ta), G::right_jacobian(A::from_vec(Vec(-tau))));
      G::exp(ta, j);
      EXPECT_LE(rel_err(j, G::right_jacobian(ta)), Precision<T>::ulp(64));
    }
  }

  static void jacobians_of_binary_operations() {
    constexpr int D = DoF;
    auto g = make_rng(1906);
    const Ref tol = Precision<T>::jacobian();
    for (const Vec& tau : jacobian_tangents(g)) {
      SCOPED_TRACE(::testing::Message() << "angle " << double(S::angle(tau)));
      // The operations are taken where their result's tangent is tau: B = A exp(tau),
      // C = exp(tau) A; compose and between at X = exp(tau) and a second element Y.
      const G a = S::random(g), x = A::exp(tau), y = S::random(g);
      const G b = a * x, c = x * a;
      const GL al = ref(a), bl = ref(b), cl = ref(c), xl = ref(x), yl = ref(y);
      const VecL taul = ref(tau);
      Jac j1, j2;

      x.compose(y, j1, j2);
      EXPECT_LE(rel_err(j1, num_jac<D, D>([&](const GL& u) { return GL(u * yl); }, xl)), tol)
          << "compose, this";
      EXPECT_LE(rel_err(j2, num_jac<D, D>([&](const GL& u) { return GL(xl * u); }, yl)), tol)
          << "compose, other";
      a.between(b, j1, j2);
      EXPECT_LE(rel_err(j1, num_jac<D, D>([&](const GL& u) { return GL(u.inverse() * bl); }, al)),
                tol)
          << "between, this";
      EXPECT_LE(rel_err(j2, num_jac<D, D>([&](const GL& u) { return GL(al.inverse() * u); }, bl)),
                tol)
          << "between, other";
      a.plus(A::from_vec(tau), j1, j2);
      EXPECT_LE(rel_err(j1, num_jac<D, D>([&](const GL& u) { return GL(u * AL::exp(taul)); }, al)),
                tol)
          << "plus, this";
      EXPECT_LE(
          rel_err(j2, num_jac<D, D>([&](const VecL& v) { return GL(al * AL::exp(v)); }, taul)), tol)
          << "plus, tangent";
      b.minus(a, j1, j2);
      EXPECT_LE(rel_err(j1, num_jac<D, D>(
                                [&](const GL& u) { return AL::log(GL(al.inverse() * u)); }, bl)),
                tol)
          << "minus, this";
      EXPECT_LE(rel_err(j2, num_jac<D, D>(
                                [&](const GL& u) { return AL::log(GL(u.inverse() * bl)); }, al)),
                tol)
          << "minus, other";
      a.lplus(A::from_vec(tau), j1, j2);
      EXPECT_LE(rel_err(j1, num_jac<D, D>([&](const GL& u) { return GL(AL::exp(taul) * u); }, al)),
                tol)
          << "lplus, this";
      EXPECT_LE(
          rel_err(j2, num_jac<D, D>([&](const VecL& v) { return GL(AL::exp(v) * al); }, taul)), tol)
          << "lplus, tangent";
      c.lminus(a, j1, j2);
      EXPECT_LE(rel_err(j1, num_jac<D, D>(
                                [&](const GL& u) { return AL::log(GL(u * al.inverse())); }, cl)),
                tol)
          << "lminus, this";
      EXPECT_LE(rel_err(j2, num_jac<D, D>(
                                [&](const GL& u) { return AL::log(GL(cl * u.inverse())); }, al)),
                tol)
          << "lminus, other";
      // interpolate(a, b, t) = a exp(t log(a^-1 b)). At t = 1 the result is b whatever a is:
      // J_a is zero, and held absolutely (a relative error of a zero matrix means nothing).
      for (const T t : {T(0), T(0.3), T(1)}) {
        const Ref tl = Ref(t);
        interpolate(a, b, t, j1, j2);
        const auto ja = num_jac<D, D>(
            [&](const GL& u) { return GL(u * AL::exp(VecL(tl * AL::log(GL(u.inverse() * bl))))); },
            al);
        EXPECT_LE(t == T(1) ? max_abs_diff(j1, ja) : rel_err(j1, ja), tol)
            << "interpolate, a, t = " << double(t);
        EXPECT_LE(
            rel_err(j2, num_jac<D, D>(
                            [&](const GL& u) {
                              return GL(al * AL::exp(VecL(tl * AL::log(GL(al.inverse() * u)))));
                            },
                            bl)),
            tol)
            << "interpolate, b, t = " << double(t);
      }
    }
  }

  static void jacobians_of_actions() {
    constexpr int D = DoF;
    constexpr int P = PointDim;
    using PointL = Eigen::Matrix<Ref, P, 1>;
    auto g = make_rng(1907);
    const Ref tol = Precision<T>::jacobian();
    for (const Vec& tau : jacobian_tangents(g)) {
      SCOPED_TRACE(::testing::Message() << "angle " << double(S::angle(tau)));
      const G x = A::exp(tau);
      const GL xl = ref(x);
      const Point p = random_vec<T, P>(g, 2.0);
      const PointL pl = p.template cast<Ref>();
      Eigen::Matrix<T, P, D> jx;
      Eigen::Matrix<T, P, P> jp;
      x.act(p, jx, jp);
      EXPECT_LE(rel_err(jx, num_jac<P, D>([&](const GL& u) { return PointL(u * pl); }, xl)), tol)
          << "act, this";
      EXPECT_LE(rel_err(jp, num_jac<P, P>([&](const PointL& q) { return PointL(xl * q); }, pl)),
                tol)
          << "act, point";
      // The adjoint action, differenced through the matrix Ad (an independent path).
      const Vec sigma = random_vec<T, D>(g);
      const VecL sigmal = ref(sigma);
      Jac j1, j2;
      A::apply_adjoint(x, sigma, j1, j2);
      EXPECT_LE(
          rel_err(j1, num_jac<D, D>([&](const GL& u) { return VecL(u.adjoint() * sigmal); }, xl)),
          tol)
          << "apply_adjoint, this";
      EXPECT_LE(
          rel_err(j2, num_jac<D, D>([&](const VecL& s) { return VecL(xl.adjoint() * s); }, sigmal)),
          tol)
          << "apply_adjoint, tangent";
    }
  }

  static void jacobians_leave_values_unchanged() {
    constexpr int P = PointDim;
    auto g = make_rng(1908);
    for (const Vec& tau : jacobian_tangents(g)) {
      const G a = S::random(g), x = A::exp(tau);
      const Point p = random_vec<T, P>(g);
      const auto t = A::from_vec(tau);
      Jac j1, j2;
      Eigen::Matrix<T, P, DoF> jx;
      Eigen::Matrix<T, P, P> jp;
      EXPECT_EQ(G::exp(t, j1).coeffs(), G::exp(t).coeffs());
      EXPECT_EQ(x.log(j1), x.log());
      EXPECT_EQ(x.inverse(j1).coeffs(), x.inverse().coeffs());
      EXPECT_EQ(a.compose(x, j1, j2).coeffs(), a.compose(x).coeffs());
      EXPECT_EQ(a.between(x, j1, j2).coeffs(), a.between(x).coeffs());
      EXPECT_EQ(a.plus(t, j1, j2).coeffs(), a.plus(t).coeffs());
      EXPECT_EQ(x.minus(a, j1, j2), x.minus(a));
      EXPECT_EQ(a.lplus(t, j1, j2).coeffs(), a.lplus(t).coeffs());
      EXPECT_EQ(x.lminus(a, j1, j2), x.lminus(a));
      EXPECT_EQ(x.act(p, jx, jp), x.act(p));
      EXPECT_EQ(A::apply_adjoint(x, tau, j1, j2), A::apply_adjoint(x, tau));
      EXPECT_EQ(interpolate(a, x, T(0.3), j1, j2).coeffs(), interpolate(a, x, T(0.3)).coeffs());
    }
  }

  static void maps_agree_bit_for_bit() {
    constexpr int P = PointDim;
    constexpr int NP = A::num_parameters;
    auto g = make_rng(1909);
    for (int n = 0; n < 20; ++n) {
      const G x = S::random(g), y = S::random(g);
      const Vec tau = S::tangent_with_angle(g, T(std::uniform_real_distribution<double>(0, 3)(g)));
      const auto t = A::from_vec(tau);
      const Point p = random_vec<T, P>(g);
      std::array<T, NP> raw{}, raw_y{};
      std::copy(x.data(), x.data() + NP, raw.begin());
      std::copy(y.data(), y.data() + NP, raw_y.begin());
      const Eigen::Map<const G> cm(raw.data());
      Eigen::Map<G> m(raw.data());
      const Eigen::Map<const G> ym(raw_y.data());
      EXPECT_EQ(cm.data(), raw.data());
      EXPECT_EQ(cm.coeffs(), x.coeffs());
      EXPECT_EQ(cm.matrix(), x.matrix());
      EXPECT_EQ(m.matrix(), x.matrix());
      EXPECT_EQ(cm.adjoint(), x.adjoint());
      // Each pair: the result through a Map (Jacobians j1, j2) and through the owned element
      // (k1, k2), bit-identical, Jacobians included.
      Jac j1 = Jac::Zero(), j2 = Jac::Zero(), k1 = Jac::Zero(), k2 = Jac::Zero();
      const auto same = [&](const auto& through_map, const auto& owned) {
        EXPECT_EQ(through_map, owned);
        EXPECT_EQ(j1, k1);
        EXPECT_EQ(j2, k2);
      };
      same(cm.log(j1), x.log(k1));
      same(m.log(j1), x.log(k1));
      same(cm.inverse(j1).coeffs(), x.inverse(k1).coeffs());
      same((cm * ym).coeffs(), (x * y).coeffs());
      same((m * y).coeffs(), (x * y).coeffs());
      same((x * ym).coeffs(), (x * y).coeffs());
      same(cm.compose(ym, j1, j2).coeffs(), x.compose(y, k1, k2).coeffs());
      same(cm.between(ym, j1, j2).coeffs(), x.between(y, k1, k2).coeffs());
      same(cm.plus(t, j1, j2).coeffs(), x.plus(t, k1, k2).coeffs());
      same(m.plus(t, j1, j2).coeffs(), x.plus(t, k1, k2).coeffs());
      same(cm.minus(ym, j1, j2), x.minus(y, k1, k2));
      same(cm.lplus(t, j1, j2).coeffs(), x.lplus(t, k1, k2).coeffs());
      same(cm.lminus(ym, j1, j2), x.lminus(y, k1, k2));
      same(A::apply_adjoint(cm, tau, j1, j2), A::apply_adjoint(x, tau, k1, k2));
      same(interpolate(cm, ym, T(0.3), j1, j2).coeffs(),
           interpolate(x, y, T(0.3), k1, k2).coeffs());
      // A Map as the other argument, const or mutable.
      same(y.minus(cm, j1, j2), y.minus(x, k1, k2));
      same(y.minus(m, j1, j2), y.minus(x, k1, k2));
      same(y.lminus(m, j1, j2), y.lminus(x, k1, k2));
      same(y.compose(cm, j1, j2).coeffs(), y.compose(x, k1, k2).coeffs());
      same(y.between(m, j1, j2).coeffs(), y.between(x, k1, k2).coeffs());
      Eigen::Matrix<T, P, DoF> jx, kx;
      Eigen::Matrix<T, P, P> jp, kp;
      EXPECT_EQ(cm.act(p, jx, jp), x.act(p, kx, kp));
      EXPECT_EQ(jx, kx);
      EXPECT_EQ(jp, kp);
      EXPECT_EQ(cm * p, x * p);
      EXPECT_TRUE(cm.is_approx(x, T(0)));
      // Writes through the mutable Map land in the wrapped memory, and only there.
      m = y;
      for (int i = 0; i < NP; ++i) EXPECT_EQ(raw[size_t(i)], y.data()[i]) << "assignment, " << i;
      m *= x;
      const G yx = y * x;
      for (int i = 0; i < NP; ++i) EXPECT_EQ(raw[size_t(i)], yx.data()[i]) << "*=, " << i;
      EXPECT_EQ(cm.coeffs(), yx.coeffs());  // the const view sees the write
      T* w = m.data();
      EXPECT_EQ(w, raw.data());
      // A Map over a buffer with more room writes exactly num_parameters scalars.
      std::array<T, NP + 2> padded;
      padded.fill(T(7));
      Eigen::Map<G> pm(padded.data() + 1);
      pm = x;
      EXPECT_EQ(padded[0], T(7));
      EXPECT_EQ(padded[NP + 1], T(7));
      EXPECT_EQ(G(pm).coeffs(), x.coeffs());
    }
  }

  /// The view semantics of Eigen::Map<G, Options> and Eigen::Map<const G, Options>: the types
  /// they declare, what is noexcept, that a copy is another view of the same memory while an
  /// assignment copies values (never rebinds), and that Options (alignment) is honoured.
  static void maps_are_views() {
    constexpr int NP = A::num_parameters;
    using M = Eigen::Map<G>;
    using CM = Eigen::Map<const G>;
    using M16 = Eigen::Map<G, Eigen::Aligned16>;
    using CM16 = Eigen::Map<const G, Eigen::Aligned16>;
    using Vector = Eigen::Matrix<T, NP, 1>;
    // Coeffs: an Eigen::Map over the NP scalars with the view's Options, writable only through
    // a mutable view.
    static_assert(std::is_same_v<typename M::Coeffs, Eigen::Map<Vector>>);
    static_assert(std::is_same_v<typename CM::Coeffs, Eigen::Map<const Vector>>);
    static_assert(std::is_same_v<typename M16::Coeffs, Eigen::Map<Vector, Eigen::Aligned16>>);
    static_assert(
        std::is_same_v<typename CM16::Coeffs, Eigen::Map<const Vector, Eigen::Aligned16>>);
    static_assert(std::is_same_v<decltype(std::declval<M&>().coeffs()), typename M::Coeffs&>);
    static_assert(
        std::is_same_v<decltype(std::declval<CM&>().coeffs()), const typename CM::Coeffs&>);
    static_assert(
        std::is_same_v<decltype(std::declval<const M&>().coeffs()), const typename M::Coeffs&>);
    // The group's vocabulary, as the owned type's.
    static_assert(std::is_same_v<typename M::Scalar, T> && std::is_same_v<typename CM::Scalar, T>);
    static_assert(std::is_same_v<typename M::Plain, G> && std::is_same_v<typename CM16::Plain, G>);
    static_assert(M::DoF == DoF && CM::num_parameters == NP);
    // Constructed explicitly from a pointer (a mutable view only from a mutable one).
    static_assert(std::is_nothrow_constructible_v<M, T*> && !std::is_convertible_v<T*, M>);
    static_assert(std::is_nothrow_constructible_v<CM, const T*> &&
                  std::is_nothrow_constructible_v<CM, T*> && !std::is_convertible_v<const T*, CM>);
    static_assert(!std::is_constructible_v<M, const T*>);
    // Assignment from every element of the group is noexcept; a read-only view takes none, and
    // no view takes an element of another group.
    static_assert(std::is_nothrow_assignable_v<M&, const G&>);
    static_assert(std::is_nothrow_assignable_v<M&, const M&>);
    static_assert(std::is_nothrow_assignable_v<M&, const CM&>);
    static_assert(std::is_nothrow_assignable_v<M&, const M16&>);
    static_assert(std::is_nothrow_assignable_v<M16&, const CM&>);
    static_assert(!std::is_assignable_v<CM&, const G&> && !std::is_assignable_v<CM&, const M&>);
    static_assert(!std::is_assignable_v<M&, const rebind_t<G, Ref>&>);

    auto g = make_rng(2203);
    for (int n = 0; n < 10; ++n) {
      const G x = S::random(g), y = S::random(g), z = S::random(g);
      std::array<T, NP> a{}, b{};
      std::copy(x.data(), x.data() + NP, a.begin());
      std::copy(y.data(), y.data() + NP, b.begin());
      M ma(a.data()), mb(b.data());
      EXPECT_EQ(ma.data(), a.data());
      EXPECT_EQ(ma.coeffs().data(), a.data());
      // Map = Map copies the values into the left view's memory: the view is not rebound, so a
      // later write through the right one leaves the left memory as it was.
      ma = mb;
      EXPECT_EQ(ma.data(), a.data());
      EXPECT_EQ(mb.data(), b.data());
      for (int i = 0; i < NP; ++i) EXPECT_EQ(a[size_t(i)], y.data()[i]) << "Map = Map, " << i;
      mb = z;
      for (int i = 0; i < NP; ++i) EXPECT_EQ(a[size_t(i)], y.data()[i]) << "not rebound, " << i;
      for (int i = 0; i < NP; ++i) EXPECT_EQ(b[size_t(i)], z.data()[i]) << "Map = G, " << i;
      // From a read-only view, likewise; assignment returns the assigned view.
      const CM cb(b.data());
      M& r = (ma = cb);
      EXPECT_EQ(&r, &ma);
      EXPECT_EQ(ma.coeffs(), z.coeffs());
      EXPECT_EQ(ma.data(), a.data());
      // A copy of a view is another view of the same memory: writes through it land there.
      M copy(ma);
      EXPECT_EQ(copy.data(), a.data());
      copy = x;
      EXPECT_EQ(ma.coeffs(), x.coeffs());
      const CM ccopy(cb);
      EXPECT_EQ(ccopy.data(), b.data());
      // A write through coeffs() edits the memory.
      ma.coeffs() = y.coeffs();
      for (int i = 0; i < NP; ++i) EXPECT_EQ(a[size_t(i)], y.data()[i]) << "coeffs() = , " << i;

      // Aligned views over 32-byte aligned memory (Eigen asserts the pointer against Options in
      // a debug build).
      alignas(32) std::array<T, NP + 8> buf{};
      T* const p = buf.data();
      M16 am(p);
      am = x;
      const CM16 acm(p);
      EXPECT_EQ(am.data(), p);
      EXPECT_EQ(acm.data(), p);
      for (int i = 0; i < NP; ++i) EXPECT_EQ(p[i], x.data()[i]) << "aligned, " << i;
      EXPECT_EQ(acm.matrix(), x.matrix());
      EXPECT_EQ(acm.log(), x.log());
      EXPECT_EQ((acm * y).coeffs(), (x * y).coeffs());
      EXPECT_EQ((y * am).coeffs(), (y * x).coeffs());
      EXPECT_EQ(acm.inverse().coeffs(), x.inverse().coeffs());
      am *= y;
      EXPECT_EQ(acm.coeffs(), (x * y).coeffs());
      // Between views of different Options: values copied both ways.
      ma = acm;
      EXPECT_EQ(ma.coeffs(), (x * y).coeffs());
      am = cb;
      EXPECT_EQ(acm.coeffs(), z.coeffs());
      // The text form of a view is that of the owned element.
      std::ostringstream through_view, owned;
      through_view << acm;
      owned << z;
      EXPECT_EQ(through_view.str(), owned.str());
    }
  }
};

template <class G>
class LieGroupSuite : public ::testing::Test {};

TYPED_TEST_SUITE_P(LieGroupSuite);

TYPED_TEST_P(LieGroupSuite, GroupAxioms) { LieGroupKit<TypeParam>::group_axioms(); }
TYPED_TEST_P(LieGroupSuite, ExpLogRoundTrip) { LieGroupKit<TypeParam>::exp_log_round_trip(); }
TYPED_TEST_P(LieGroupSuite, HatVeeAndMatrixExponential) {
  LieGroupKit<TypeParam>::hat_vee_and_matrix_exponential();
}
TYPED_TEST_P(LieGroupSuite, AdjointIdentities) { LieGroupKit<TypeParam>::adjoint_identities(); }
TYPED_TEST_P(LieGroupSuite, JacobiansOfExpLogInverse) {
  LieGroupKit<TypeParam>::jacobians_of_exp_log_inverse();
}
TYPED_TEST_P(LieGroupSuite, JacobiansOfBinaryOperations) {
  LieGroupKit<TypeParam>::jacobians_of_binary_operations();
}
TYPED_TEST_P(LieGroupSuite, JacobiansOfActions) { LieGroupKit<TypeParam>::jacobians_of_actions(); }
TYPED_TEST_P(LieGroupSuite, JacobiansLeaveValuesUnchanged) {
  LieGroupKit<TypeParam>::jacobians_leave_values_unchanged();
}
TYPED_TEST_P(LieGroupSuite, MapsAgreeBitForBit) {
  LieGroupKit<TypeParam>::maps_agree_bit_for_bit();
}
TYPED_TEST_P(LieGroupSuite, MapsAreViews) { LieGroupKit<TypeParam>::maps_are_views(); }

REGISTER_TYPED_TEST_SUITE_P(LieGroupSuite, GroupAxioms, ExpLogRoundTrip, HatVeeAndMatrixExponential,
                            AdjointIdentities, JacobiansOfExpLogInverse,
                            JacobiansOfBinaryOperations, JacobiansOfActions,
                            JacobiansLeaveValuesUnchanged, MapsAgreeBitForBit, MapsAreViews);

/// Test names per group: "SO3f", "SE3d", ...
struct LieGroupNames {
  template <class G>
  static std::string GetName(int) {
    using T = typename G::Scalar;
    return std::string(GroupSampler<G>::name()) + (std::is_same_v<T, float> ? "f" : "d");
  }
};

}  // namespace rigid_test
