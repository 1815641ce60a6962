// rigid with real autodiff scalars: ceres::Jet<double, N> (jet.h, header only) and
// Eigen::AutoDiffScalar (dynamic and fixed-size derivative vectors) through the whole scalar
// API, and the derivatives they carry checked against rigid's analytic Jacobians and against
// long double central differences, including every series branch (angle exactly 0, 1e-12,
// 1e-6) and the half turn, where Sophus's log once gave zero gradients under Jet.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <rigid/autodiff.hpp>
#include <rigid/rigid.hpp>
#include <vector>

#include "test_util.hpp"

// Explicit instantiation with a real autodiff scalar: every non-template member of the groups'
// classes and of the screw chain compiles for ceres::Jet.
template class rigid::SO3<ceres::Jet<double, 6>>;
template class rigid::SE3<ceres::Jet<double, 6>>;
template class rigid::SE3Base<rigid::SE3<ceres::Jet<double, 6>>>;
template class rigid::ScrewChain<ceres::Jet<double, 6>>;

namespace {

using Jet6 = ceres::Jet<double, 6>;
using Jet3 = ceres::Jet<double, 3>;
using AdX = Eigen::AutoDiffScalar<Eigen::VectorXd>;
using Ad6 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
using Ref = long double;

/// The value of a scalar as double.
inline double value(double x) { return x; }
template <int N>
double value(const ceres::Jet<double, N>& x) {
  return x.a;
}
template <class D>
double value(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}

/// Every part of the scalar API for the scalar T: a sum of results, compared with the same
/// sum in double (so a wrong branch under the autodiff type shows as a wrong value).
template <class T>
double exercise() {
  using V3 = rigid::Vector3<T>;
  using V6 = rigid::Vector6<T>;
  const V3 w(T(0.1), T(-0.2), T(0.3));
  const V3 p(T(1), T(2), T(3));
  rigid::Matrix3<T> J;
  rigid::Matrix6<T> J6;
  const rigid::SO3<T> r = rigid::SO3<T>::exp(w, J);
  T s = r.log(J)(0) + r.angle() + r.axis_angle().angle;
  const rigid::SO3<T> ri = r.inverse(J);
  s += (r * ri).coeffs()(0) + (r * p)(0) + r.act(p, J, J)(1) + r.plus(w, J, J).coeffs()(2);
  s += r.minus(ri, J, J)(0) + r.between(ri, J, J).coeffs()(1) + r.lplus(w, J, J).coeffs()(3);
  s += r.lminus(ri, J, J)(2) + rigid::distance(r, ri);
  Eigen::Matrix<T, 9, 3> J93;
  s += r.matrix(J93)(1, 2) + J93(4, 1);
  s += rigid::SO3<T>::left_jacobian(w)(0, 1) + rigid::SO3<T>::left_jacobian_inverse(w)(1, 2) +
       rigid::SO3<T>::right_jacobian(w)(2, 0) + rigid::SO3<T>::right_jacobian_inverse(w)(0, 2);
  s += rigid::SO3<T>::from_matrix(r.matrix()).coeffs()(0) +
       rigid::SO3<T>::project(r.matrix()).coeffs()(1) +
       rigid::SO3<T>::from_axis_angle(V3(T(0), T(0), T(1)), T(0.5)).coeffs()(2) +
       rigid::SO3<T>::from_two_vectors(p, w).coeffs()(3) +
       rigid::SO3<T>::from_quaternion(r.quaternion()).coeffs()(0) +
       rigid::SO3<T>::rot_x(T(0.3)).coeffs()(0);
  // Quaternion
  const rigid::Quaternion<T> q = r.quaternion();
  const rigid::Quaternion<T> qq = q * q.inverse();
  s += qq.w() + q.normalized().x() + q.exp().y() + q.log().z() + slerp(q, qq, T(0.3)).w();
  // SE3
  V6 xi;
  xi << T(0.1), T(0.2), T(0.3), T(0.4), T(-0.5), T(0.6);
  const rigid::SE3<T> t = rigid::SE3<T>::exp(xi, J6);
  s += t.log(J6)(3) + J6(1, 4);
  const rigid::SE3<T> ti = t.inverse(J6);
  s += (t * ti).coeffs()(4) + (t * p)(1) + t.act(p)(2) + t.plus(xi, J6, J6).coeffs()(5);
  s += t.minus(ti, J6, J6)(1) + t.between(ti, J6, J6).coeffs()(6) + t.adjoint()(0, 4);
  Eigen::Matrix<T, 12, 6> J126;
  s += t.matrix3x4(J126)(1, 3) + J126(7, 2);
  s += rigid::SE3<T>::left_jacobian(xi)(0, 4) + rigid::SE3<T>::left_jacobian_inverse(xi)(1, 5) +
       rigid::SE3<T>::right_jacobian(xi)(2, 3) + rigid::SE3<T>::right_jacobian_inverse(xi)(0, 5);
  s += rigid::SE3<T>::from_matrix(t.matrix()).coeffs()(6);
  // Sim3 and SE23
  Eigen::Matrix<T, 7, 1> x7;
  x7 << T(0.1), T(0.2), T(0.3), T(0.4), T(-0.5), T(0.6), T(0.2);
  Eigen::Matrix<T, 7, 7> J7;
  const rigid::Sim3<T> sm = rigid::Sim3<T>::exp(x7, J7);
  const rigid::Sim3<T> smi = sm.inverse(J7);
  s += sm.log(J7)(6) + J7(1, 4) + (sm * smi).coeffs()(4) + sm.act(p)(1) + sm.minus(smi, J7, J7)(2) +
       sm.between(smi, J7, J7).coeffs()(7) + rigid::Sim3<T>::from_matrix(sm.matrix()).scale() +
       rigid::distance(sm, smi) + rigid::Sim3<T>::left_jacobian_inverse(x7)(0, 6);
  Eigen::Matrix<T, 9, 1> x9;
  x9 << T(0.1), T(0.2), T(0.3), T(1), T(2), T(3), T(0.4), T(-0.5), T(0.6);
  Eigen::Matrix<T, 9, 9> J9;
  const rigid::SE23<T> ex = rigid::SE23<T>::exp(x9, J9);
  const rigid::SE23<T> exi = ex.inverse(J9);
  s += ex.log(J9)(7) + J9(2, 8) + (ex * exi).coeffs()(5) + ex.act(p)(2) +
       ex.lminus(exi, J9, J9)(4) + interpolate(ex, exi, T(0.3)).coeffs()(9) +
       rigid::SE23<T>::from_matrix(ex.matrix()).coeffs()(8) +
       rigid::SE23<T>::left_jacobian_inverse(x9)(1, 7);
  // SO2 and SE2
  Eigen::Matrix<T, 1, 1> J1;
  const rigid::SO2<T> r2 = rigid::SO2<T>::exp(T(0.4), J1);
  const rigid::Vector2<T> p2(T(1), T(-2));
  s += r2.log(J1) + (r2 * r2.inverse()).coeffs()(0) + (r2 * p2)(1) + r2.minus(r2.inverse(), J1, J1);
  s += rigid::distance(r2, rigid::SO2<T>::exp(T(-2))) + r2.to_so3().coeffs()(2) +
       rigid::SO2<T>::from_matrix(r2.matrix()).coeffs()(1) +
       rigid::interpolate(r2, rigid::SO2<T>::exp(T(1)), T(0.3)).coeffs()(1);
  const V3 xi2(T(0.3), T(-0.7), T(0.9));
  const rigid::SE2<T> t2 = rigid::SE2<T>::exp(xi2, J);
  s += t2.log(J)(0) + J(1, 2) + (t2 * t2.inverse(J)).coeffs()(2) + (t2 * p2)(0);
  Eigen::Matrix<T, 2, 3> J23;
  s += t2.act(p2, J23)(1) + J23(0, 2) + t2.plus(xi2, J, J).coeffs()(3) +
       t2.minus(t2.inverse(), J, J)(2) + t2.lminus(t2.inverse(), J, J)(1) + t2.adjoint()(0, 2);
  s += rigid::SE2<T>::left_jacobian(xi2)(0, 2) + rigid::SE2<T>::right_jacobian_inverse(xi2)(1, 2) +
       rigid::SE2<T>::from_matrix(t2.matrix()).coeffs()(3) + t2.to_se3().coeffs()(4) +
       rigid::interpolate(t2, t2.inverse(), T(0.3), J, J).coeffs()(2) + rigid::distance(t2, t2);
  // All 12 Euler sequences.
  const auto euler = [&](auto tag) {
    using E = decltype(tag);
    const E e = E::from_so3(r);
    T u = E::from_so3(r, J)[1] + J(0, 1) + E::from_matrix(r.matrix())[0] + E::from_quaternion(q)[2];
    u += e.matrix()(0, 1) + e.to_quaternion().w() + e.to_so3(J).coeffs()(0) + e.alternative()[0];
    u += e.body_rate_matrix()(1, 1) + e.spatial_rate_matrix()(0, 2) +
         e.body_rate_matrix_inverse()(2, 1) + e.angle_rates_from_body(w)(0) +
         e.angle_rates_from_spatial(w)(1) + e.body_angular_velocity(w)(2) +
         e.body_angular_acceleration(w, p)(0) + e.spatial_angular_acceleration(w, p)(1);
    return u;
  };
  s += euler(rigid::EulerXYZ<T>()) + euler(rigid::EulerXZY<T>()) + euler(rigid::EulerYXZ<T>()) +
       euler(rigid::EulerYZX<T>()) + euler(rigid::EulerZXY<T>()) + euler(rigid::EulerZYX<T>()) +
       euler(rigid::EulerXYX<T>()) + euler(rigid::EulerXZX<T>()) + euler(rigid::EulerYXY<T>()) +
       euler(rigid::EulerYZY<T>()) + euler(rigid::EulerZXZ<T>()) + euler(rigid::EulerZYZ<T>());
  s += rigid::EulerZXY<T>::from_roll_pitch_yaw(T(0.1), T(0.2), T(0.3)).body_rate_matrix_rpy()(0, 2);
  // Kinematics
  s += rigid::body_angular_velocity(r, rigid::rotation_derivative_body(r, w))(0);
  s += rigid::integrate_body_rate(r, w, T(0.01)).coeffs()(0) +
       rigid::integrate_body_rate(q, w, T(0.01)).x() +
       rigid::integrate_body_twist(t, xi, T(0.01)).coeffs()(4) +
       rigid::quaternion_derivative_body(q, w).y();
  s += rigid::rkmk4_step_body(
           r, [&](T) { return w; }, T(0), T(0.01))
           .coeffs()(1);
  s += rigid::body_twist(t, rigid::Matrix4<T>(t.matrix() * rigid::hat(w).norm()))(2);
  // Chain
  const std::vector<V6> screws{rigid::revolute_screw(V3(T(0), T(0), T(1)), V3(T(0), T(0), T(0))),
                               rigid::prismatic_screw(V3(T(1), T(0), T(0)))};
  const rigid::ScrewChain<T> chain(screws, t);
  Eigen::Matrix<T, Eigen::Dynamic, 1> qj(2);
  qj << T(0.3), T(0.2);
  s += chain.forward(qj).coeffs()(5) + chain.space_jacobian(qj)(2, 1) +
       chain.body_jacobian(qj)(4, 0);
  // RigidBody: its validating constructor checks the inertia on the values of the entries.
  {
    rigid::Matrix3<T> I = rigid::Matrix3<T>::Identity();
    I(0, 0) = T(2);
    const rigid::RigidBody<T> body(T(1.5), I);
    rigid::RigidBodyState<T> st;
    st.w_b = w;
    const auto st2 = body.step(st, T(0.01), p, w);
    s += st2.p_w(0) + st2.R_w_b.coeffs()(0) + body.kinetic_energy(st2);
    s += rigid::is_valid_inertia(I) ? T(1) : T(0);
  }
  return value(s);
}

TEST(Autodiff, WholeApiCompilesAndAgreesWithDouble) {
  const double ref = exercise<double>();
  EXPECT_NEAR(exercise<AdX>(), ref, 1e-12 * std::abs(ref));
  EXPECT_NEAR(exercise<Ad6>(), ref, 1e-12 * std::abs(ref));
  const double jet = exercise<Jet6>();
  EXPECT_TRUE(std::isfinite(jet));
  EXPECT_NEAR(jet, ref, 1e-12 * std::abs(ref));
}

// ---------------------------------------------------------------------------------------------
// Derivatives
// ---------------------------------------------------------------------------------------------

/// Seeds x + d (d the Jet's N infinitesimals) at a double point x.
template <int N>
Eigen::Matrix<ceres::Jet<double, N>, N, 1> seed(const Eigen::Matrix<double, N, 1>& x) {
  Eigen::Matrix<ceres::Jet<double, N>, N, 1> out;
  for (int i = 0; i < N; ++i) out(i) = ceres::Jet<double, N>(x(i), i);
  return out;
}

/// The derivatives of a vector of Jets (rows: outputs, columns: the N infinitesimals).
template <int M, int N>
Eigen::Matrix<double, M, N> jacobian(const Eigen::Matrix<ceres::Jet<double, N>, M, 1>& y) {
  Eigen::Matrix<double, M, N> j;
  for (int i = 0; i < M; ++i) j.row(i) = y(i).v.transpose();
  return j;
}

/// Long double central differences of f: R^N -> R^M at x with step h.
template <int M, int N, class F>
Eigen::Matrix<Ref, M, N> central(F f, const Eigen::Matrix<Ref, N, 1>& x, Ref h) {
  Eigen::Matrix<Ref, M, N> j;
  for (int k = 0; k < N; ++k) {
    Eigen::Matrix<Ref, N, 1> a = x, b = x;
    a(k) += h;
    b(k) -= h;
    j.col(k) = (f(a) - f(b)) / (2 * h);
  }
  return j;
}

/// Max |a - b| over the entries, relative to max(1, max |b|).
template <class DA, class DB>
double rel(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  const auto bd = b.template cast<double>().eval();
  const double scale = std::max(1.0, bd.cwiseAbs().maxCoeff());
  return (a.template cast<double>() - bd).cwiseAbs().maxCoeff() / scale;
}

/// The angles of the tests: exactly 0, the series branches, ordinary, and towards pi.
const std::vector<double> kAngles = {0.0, 1e-12, 1e-6, 1e-3, 0.7, 2.5, 3.14159, 3.141592};

/// Worst agreement seen per check, printed at the end of each test (the figures of the notes).
struct Worst {
  const char* what;
  double analytic = 0, reference = 0;
  void update(double a, double r) {
    analytic = std::max(analytic, a);
    reference = std::max(reference, r);
  }
  ~Worst() {
    std::printf("[ figures  ] %s: max rel. difference Jet vs analytic %.2e, vs long double %.2e\n",
                what, analytic, reference);
  }
};

TEST(AutodiffDerivatives, So3ExpMatchesRightJacobianAndCentralDifferences) {
  auto rng = rigid_test::make_rng(11);
  Worst worst{"SO3 exp"};
  for (const double angle : kAngles) {
    const Eigen::Vector3d w = angle * rigid_test::random_unit<double>(rng);
    // Tangent derivative: log(exp(w)^-1 exp(w + d)) = J_r(w) d.
    Eigen::Matrix3d jr;
    const rigid::SO3d e = rigid::SO3d::exp(w, jr);
    const auto wj = seed<3>(w);
    const rigid::Vector3<Jet3> g = (e.cast<Jet3>().inverse() * rigid::SO3<Jet3>::exp(wj)).log();
    const double a = rel(jacobian<3, 3>(g), jr);
    EXPECT_LT(a, 1e-14) << "angle " << angle;
    // Ambient derivative of the stored quaternion against long double central differences.
    const Eigen::Matrix<double, 4, 3> jq = jacobian<4, 3>(rigid::SO3<Jet3>::exp(wj).coeffs());
    const auto f = [](const Eigen::Matrix<Ref, 3, 1>& x) {
      return Eigen::Matrix<Ref, 4, 1>(rigid::SO3<Ref>::exp(x).coeffs());
    };
    const double c = rel(jq, central<4, 3>(f, w.cast<Ref>(), 1e-7L));
    EXPECT_LT(c, 1e-10) << "angle " << angle;
    worst.update(a, c);
  }
}

TEST(AutodiffDerivatives, So3LogMatchesInverseRightJacobianAndCentralDifferences) {
  auto rng = rigid_test::make_rng(12);
  Worst worst{"SO3 log"};
  for (const double angle : kAngles) {
    const Eigen::Vector3d u = rigid_test::random_unit<double>(rng);
    const rigid::SO3d r = rigid::SO3d::exp(Eigen::Vector3d(angle * u));
    Eigen::Matrix3d jinv;
    r.log(jinv);
    // d log(R exp(d)) / d d = J_r^-1(log R): nowhere zero (Sophus #269 is the failure here).
    const auto dj = seed<3>(Eigen::Vector3d::Zero());
    const rigid::Vector3<Jet3> l = (r.cast<Jet3>() * rigid::SO3<Jet3>::exp(dj)).log();
    const Eigen::Matrix3d jl = jacobian<3, 3>(l);
    const double a = rel(jl, jinv);
    EXPECT_LT(a, 1e-13) << "angle " << angle;
    EXPECT_GT(jl.norm(), 1.0) << "angle " << angle;
    const rigid::SO3<Ref> rr = r.cast<Ref>();
    const auto f = [&](const Eigen::Matrix<Ref, 3, 1>& d) {
      return Eigen::Matrix<Ref, 3, 1>((rr * rigid::SO3<Ref>::exp(d)).log());
    };
    const double c = rel(jl, central<3, 3>(f, Eigen::Matrix<Ref, 3, 1>::Zero(), 1e-8L));
    EXPECT_LT(c, 1e-9) << "angle " << angle;
    worst.update(a, c);
  }
}

TEST(AutodiffDerivatives, So3LogAtExactlyPiIsTheOneSidedInverseJacobian) {
  // A half turn with w = 0 exactly: log is discontinuous there (w jumps to -w), but along the
  // canonical branch it has the derivative J_r^-1(w), finite at pi, which the Jet must carry.
  auto rng = rigid_test::make_rng(13);
  Worst worst{"SO3 log at pi"};
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d u = rigid_test::random_unit<double>(rng);
    const rigid::SO3d r = rigid::SO3d::from_quaternion_unchecked(
        rigid::Quaterniond::from_xyzw(u(0), u(1), u(2), 0.0));
    ASSERT_EQ(r.coeffs()(3), 0.0);
    Eigen::Matrix3d jinv;
    const Eigen::Vector3d w = r.log(jinv);
    ASSERT_NEAR(w.norm(), rigid::pi<double>(), 1e-15);
    const rigid::Vector3<Jet3> l =
        (r.cast<Jet3>() * rigid::SO3<Jet3>::exp(seed<3>(Eigen::Vector3d::Zero()))).log();
    const double a = rel(jacobian<3, 3>(l), jinv);
    EXPECT_LT(a, 1e-14);
    // The same Jacobian as the limit from inside: central differences 1e-7 short of pi, on the
    // same branch (the sign of u fixed by the canonical choice at pi).
    const rigid::SO3<Ref> rin = rigid::SO3<Ref>::exp(
        Eigen::Matrix<Ref, 3, 1>(w.cast<Ref>() * (1 - 1e-7L / rigid::pi<Ref>())));
    const auto f = [&](const Eigen::Matrix<Ref, 3, 1>& d) {
      return Eigen::Matrix<Ref, 3, 1>((rin * rigid::SO3<Ref>::exp(d)).log());
    };
    const double c =
        rel(jacobian<3, 3>(l), central<3, 3>(f, Eigen::Matrix<Ref, 3, 1>::Zero(), 1e-9L));
    EXPECT_LT(c, 1e-6);  // the Jacobian itself moves by O(1e-7) over the 1e-7 offset
    worst.update(a, c);
  }
}

TEST(AutodiffDerivatives, Se3ExpAndLogMatchAnalyticJacobiansAndCentralDifferences) {
  auto rng = rigid_test::make_rng(14);
  Worst worst_exp{"SE3 exp"}, worst_log{"SE3 log"};
  using Jet6v = rigid::Vector6<Jet6>;
  for (const double angle : kAngles) {
    Eigen::Matrix<double, 6, 1> xi;
    xi << rigid_test::random_vec<double, 3>(rng, 2.0), angle * rigid_test::random_unit<double>(rng);
    Eigen::Matrix<double, 6, 6> jr;
    const rigid::SE3d e = rigid::SE3d::exp(xi, jr);
    const auto xj = seed<6>(xi);
    const Jet6v g = (e.cast<Jet6>().inverse() * rigid::SE3<Jet6>::exp(xj)).log();
    const double a1 = rel(jacobian<6, 6>(g), jr);
    EXPECT_LT(a1, 1e-13) << "angle " << angle;
    const auto fe = [](const Eigen::Matrix<Ref, 6, 1>& x) {
      return Eigen::Matrix<Ref, 7, 1>(rigid::SE3<Ref>::exp(x).coeffs());
    };
    const double c1 = rel(jacobian<7, 6>(rigid::SE3<Jet6>::exp(xj).coeffs()),
                          central<7, 6>(fe, xi.cast<Ref>(), 1e-7L));
    EXPECT_LT(c1, 1e-10) << "angle " << angle;
    worst_exp.update(a1, c1);

    Eigen::Matrix<double, 6, 6> jinv;
    e.log(jinv);
    const Jet6v l =
        (e.cast<Jet6>() * rigid::SE3<Jet6>::exp(seed<6>(Eigen::Matrix<double, 6, 1>::Zero())))
            .log();
    const double a2 = rel(jacobian<6, 6>(l), jinv);
    EXPECT_LT(a2, 1e-13) << "angle " << angle;
    const rigid::SE3<Ref> er = e.cast<Ref>();
    const auto fl = [&](const Eigen::Matrix<Ref, 6, 1>& d) {
      return Eigen::Matrix<Ref, 6, 1>((er * rigid::SE3<Ref>::exp(d)).log());
    };
    const double c2 =
        rel(jacobian<6, 6>(l), central<6, 6>(fl, Eigen::Matrix<Ref, 6, 1>::Zero(), 1e-8L));
    EXPECT_LT(c2, 1e-9) << "angle " << angle;
    worst_log.update(a2, c2);
  }
}

// ---------------------------------------------------------------------------------------------
// SE2 exp and log under Jet, on both sides of the series branch (w^2 < 1) and near the half turn
// ---------------------------------------------------------------------------------------------

/// The angles of the SE2 tests: exactly 0, tiny, both sides of the series' end at |w| = 1, and
/// short of the half turn (2.7e-6 and 6.5e-7 from pi).
const std::vector<double> kPlanarAngles = {0.0,  1e-12, 1e-6, 1e-3,    0.5,
                                           0.99, 1.01,  2.5,  3.14159, 3.141592};

TEST(AutodiffDerivatives, Se2ExpMatchesRightJacobianAndCentralDifferences) {
  auto rng = rigid_test::make_rng(21);
  Worst worst{"SE2 exp"};
  const double eps = rigid_test::eps<double>();
  for (const double angle : kPlanarAngles) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Vector3d xi;
      xi << rigid_test::random_vec<double, 2>(rng, 2.0), sign * angle;
      // Tangent derivative: log(exp(xi)^-1 exp(xi + d)) = J_r(xi) d. Both sides take a few
      // roundings per term of entries at most max(1, |v|) = 2 (J_r's and the Jets' products),
      // and the Jets' log at the identity adds its own: 64 eps relative to max(1, |J|).
      Eigen::Matrix3d jr;
      const rigid::SE2d e = rigid::SE2d::exp(xi, jr);
      const auto xj = seed<3>(xi);
      const rigid::Vector3<Jet3> g = (e.cast<Jet3>().inverse() * rigid::SE2<Jet3>::exp(xj)).log();
      const double a = rel(jacobian<3, 3>(g), jr);
      EXPECT_LT(a, 64 * eps) << "w = " << xi(2);
      // Ambient derivative of the stored (c, s, x, y) against long double central differences
      // with h = 1e-6: truncation h^2 |f'''|/6 <= h^2 max(1, |v|)/6 (the derivatives of
      // sin w/w and (1 - cos w)/w are at most 1) = 3.4e-13, rounding eps_ld |f|/h < 1e-12 with
      // |f| <= 3; the Jets' own error 64 eps. Bound 2e-12 relative to max(1, |J|); a Jet s/t
      // at |w| = 1e-6 is off by eps/|w| = 2e-10.
      const Eigen::Matrix<double, 4, 3> jc = jacobian<4, 3>(rigid::SE2<Jet3>::exp(xj).coeffs());
      const auto f = [](const Eigen::Matrix<Ref, 3, 1>& x) {
        return Eigen::Matrix<Ref, 4, 1>(rigid::SE2<Ref>::exp(x).coeffs());
      };
      const double c = rel(jc, central<4, 3>(f, xi.cast<Ref>(), 1e-6L));
      EXPECT_LT(c, 2e-12) << "w = " << xi(2);
      // The value part is the double exp's, to the roundings in which a Jet's quotient
      // (x * (1/y)) differs from x / y: a few ulp of |t| <= 2 |v|.
      for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(rigid::SE2<Jet3>::exp(xj).coeffs()(i).a, e.coeffs()(i), 16 * eps) << i;
      worst.update(a, c);
    }
  }
}

TEST(AutodiffDerivatives, Se2LogMatchesInverseRightJacobianAndCentralDifferences) {
  auto rng = rigid_test::make_rng(22);
  Worst worst{"SE2 log"};
  const double eps = rigid_test::eps<double>();
  for (const double angle : kPlanarAngles) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Vector3d xi;
      xi << rigid_test::random_vec<double, 2>(rng, 2.0), sign * angle;
      const rigid::SE2d x = rigid::SE2d::exp(xi);
      // d log(X exp(d))/dd at d = 0 = J_r^-1(log X), finite up to the half turn; as for exp,
      // 64 eps relative to max(1, |J|) (the entries reach |v| ~ pi |t|/2).
      Eigen::Matrix3d jinv;
      x.log(jinv);
      const rigid::Vector3<Jet3> l =
          (x.cast<Jet3>() * rigid::SE2<Jet3>::exp(seed<3>(Eigen::Vector3d::Zero()))).log();
      const Eigen::Matrix3d jl = jacobian<3, 3>(l);
      const double a = rel(jl, jinv);
      EXPECT_LT(a, 64 * eps) << "w = " << xi(2);
      // Central differences with h = 1e-7 (not across the half turn, 6.5e-7 away at most):
      // truncation h^2 |f'''|/6 < 1e-14 ((t/2) cot(t/2) is analytic for |t| < 2 pi, its third
      // derivative and |t| of order 1), rounding eps_ld |f|/h < 1e-11 with |f| <= 8. Bound
      // 2e-11 relative to max(1, |J|); the Jet of (1 + c)/s at |w| = 1e-6 is off by 2e-10.
      const rigid::SE2<Ref> xr = x.cast<Ref>();
      const auto f = [&](const Eigen::Matrix<Ref, 3, 1>& d) {
        return Eigen::Matrix<Ref, 3, 1>((xr * rigid::SE2<Ref>::exp(d)).log());
      };
      const double c = rel(jl, central<3, 3>(f, Eigen::Matrix<Ref, 3, 1>::Zero(), 1e-7L));
      EXPECT_LT(c, 2e-11) << "w = " << xi(2);
      // The value part is the double log's (of the same product), to a few ulp of |v| <= 8.
      const Eigen::Vector3d ld = (x * rigid::SE2d::exp(Eigen::Vector3d::Zero())).log();
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(l(i).a, ld(i), 64 * eps) << i;
      worst.update(a, c);
    }
  }
}

TEST(AutodiffDerivatives, EulerNearTheLockMatchesAnalyticAndCentralDifferences) {
  // from_so3(R exp(d)) for each of the 12 sequences, the middle angle 1e-4 and 1e-2 from the
  // lock: the Jet derivative is E_b^-1 (from_so3's analytic J), which grows as 1/distance.
  Worst worst{"Euler near the lock"};
  const auto check = [&](auto tag) {
    using E = decltype(tag);
    using Ed = rigid::Euler<double, E::axis0, E::axis1, E::axis2>;
    for (const double gap : {1e-2, 1e-4}) {
      // Tait-Bryan: the lock at pi/2; proper Euler: at 0.
      const double lock = Ed::is_proper ? 0.0 : rigid::pi<double>() / 2;
      const double mid = Ed::is_proper ? lock + gap : lock - gap;
      const Ed angles(0.4, mid, -0.9);
      const rigid::SO3d r = angles.to_so3();
      Eigen::Matrix3d j;
      Ed::from_so3(r, j);
      const auto dj = seed<3>(Eigen::Vector3d::Zero());
      const auto ej = E::from_so3(rigid::SO3<Jet3>(r.cast<Jet3>() * rigid::SO3<Jet3>::exp(dj)));
      const rigid::Vector3<Jet3> v(ej[0], ej[1], ej[2]);
      const Eigen::Matrix3d jj = jacobian<3, 3>(v);
      // Both sides are computed in double through angles whose conditioning is 1/gap: a few
      // tens of eps times 1/gap apart.
      const double a = rel(jj, j);
      EXPECT_LT(a, 64 * rigid_test::eps<double>() / gap) << Ed::name() << " gap " << gap;
      using Er = rigid::Euler<Ref, E::axis0, E::axis1, E::axis2>;
      const rigid::SO3<Ref> rr = r.cast<Ref>();
      const auto f = [&](const Eigen::Matrix<Ref, 3, 1>& d) {
        const Er x = Er::from_so3(rigid::SO3<Ref>(rr * rigid::SO3<Ref>::exp(d)));
        return Eigen::Matrix<Ref, 3, 1>(x[0], x[1], x[2]);
      };
      const double c = rel(jj, central<3, 3>(f, Eigen::Matrix<Ref, 3, 1>::Zero(), 1e-9L));
      EXPECT_LT(c, 1e-7) << Ed::name() << " gap " << gap;
      worst.update(a, c);
    }
  };
  check(rigid::EulerXYZ<Jet3>());
  check(rigid::EulerXZY<Jet3>());
  check(rigid::EulerYXZ<Jet3>());
  check(rigid::EulerYZX<Jet3>());
  check(rigid::EulerZXY<Jet3>());
  check(rigid::EulerZYX<Jet3>());
  check(rigid::EulerXYX<Jet3>());
  check(rigid::EulerXZX<Jet3>());
  check(rigid::EulerYXY<Jet3>());
  check(rigid::EulerYZY<Jet3>());
  check(rigid::EulerZXZ<Jet3>());
  check(rigid::EulerZYZ<Jet3>());
}

TEST(AutodiffDerivatives, RigidBodyMatchesClosedFormsAndCentralDifferences) {
  // Inputs x = (w_b, I11, I22, I33) of a body with a full (non-diagonal) inertia tensor.
  const double mass = 1.5;
  const auto body_of = [&](const auto& x) {
    using S = std::decay_t<decltype(x(0))>;
    rigid::Matrix3<S> I;
    I << x(3), S(0.1), S(-0.05), S(0.1), x(4), S(0.02), S(-0.05), S(0.02), x(5);
    return rigid::RigidBody<S>(S(mass), I);
  };
  const auto state_of = [](const auto& x) {
    using S = std::decay_t<decltype(x(0))>;
    rigid::RigidBodyState<S> st;
    st.v_w = rigid::Vector3<S>(S(0.5), S(-1), S(2));
    st.R_w_b = rigid::SO3<S>::exp(rigid::Vector3<S>(S(0.3), S(-0.2), S(0.9)));
    st.w_b = x.template head<3>();
    return st;
  };
  // One RKMK4 step under a constant wrench: the new w_b and the rotation's quaternion.
  const auto step = [&](const auto& x) {
    using S = std::decay_t<decltype(x(0))>;
    const auto st = body_of(x).step(state_of(x), S(0.05), rigid::Vector3<S>(S(1), S(0), S(-1)),
                                    rigid::Vector3<S>(S(0.2), S(0.4), S(-0.3)));
    Eigen::Matrix<S, 7, 1> y;
    y << st.w_b, st.R_w_b.coeffs();
    return y;
  };
  using X = Eigen::Matrix<double, 6, 1>;
  X x;
  x << 1.0, -2.0, 0.5, 2.0, 3.0, 4.0;
  const auto xj = seed<6>(x);

  // Kinetic energy 1/2 m |v|^2 + 1/2 w^T I w: d/dw = I w, d/dI_ii = w_i^2 / 2.
  const Jet6 e = body_of(xj).kinetic_energy(state_of(xj));
  const Eigen::Matrix3d I = body_of(x).inertia();
  const Eigen::Vector3d w = x.head<3>();
  EXPECT_LT(rel(e.v.head<3>(), I * w), 1e-15);
  EXPECT_LT(rel(e.v.tail<3>(), Eigen::Vector3d(w.cwiseProduct(w) / 2)), 1e-15);

  // The step against long double central differences of the same step.
  const Eigen::Matrix<double, 7, 6> jet = jacobian<7, 6>(step(xj));
  const Eigen::Matrix<Ref, 7, 6> ref = central<7, 6>(
      [&](const Eigen::Matrix<Ref, 6, 1>& a) { return step(a); }, x.cast<Ref>(), Ref(1e-6));
  EXPECT_LT(rel(jet, ref), 1e-9);
  // The Jet value is the double step's.
  Eigen::Matrix<double, 7, 1> values;
  for (int i = 0; i < 7; ++i) values(i) = step(xj)(i).a;
  EXPECT_LT(rel(values, step(x)), 1e-15);

  // A Jet inertia that is not one is rejected as for double.
  X bad = x;
  bad(5) = 6.0;  // 2 + 3 < 6: the triangle inequality fails
  EXPECT_THROW(body_of(seed<6>(bad)), std::invalid_argument);
  EXPECT_THROW(body_of(bad), std::invalid_argument);
  EXPECT_FALSE(rigid::is_valid_inertia(body_of(x).inertia() - 3 * Eigen::Matrix3d::Identity()));
}

// ---------------------------------------------------------------------------------------------
// principal_axes: the values from the decomposition in double, the derivatives by first-order
// perturbation theory (rigid_body.hpp), against long double differences of the double path
// ---------------------------------------------------------------------------------------------

using P6 = Eigen::Matrix<double, 6, 1>;
using P6L = Eigen::Matrix<Ref, 6, 1>;

/// The symmetric tensor of the parameters p = (I11, I22, I33, I12, I13, I23): a unit step in
/// one of them is a symmetric dS of spectral norm 1.
template <class S>
rigid::Matrix3<S> inertia_of(const Eigen::Matrix<S, 6, 1>& p) {
  rigid::Matrix3<S> I;
  I << p(0), p(3), p(4), p(3), p(1), p(5), p(4), p(5), p(2);
  return I;
}

/// The parameters of R diag(m) R^T, rounded to double.
P6 params_of(const rigid::SO3d& R, const Eigen::Vector3d& m) {
  const Eigen::Matrix3d I = R.matrix() * m.asDiagonal() * R.matrix().transpose();
  P6 p;
  p << I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2);
  return p;
}

/// The moments, then the three axes (the columns of R_b_p), as 12 values.
template <class S>
Eigen::Matrix<S, 12, 1> principal_values(const rigid::PrincipalInertia<S>& pa) {
  const rigid::Matrix3<S> v = pa.R_b_p.matrix();
  Eigen::Matrix<S, 12, 1> y;
  y << pa.moments, v.col(0), v.col(1), v.col(2);
  return y;
}

/// principal_values of the long double path at p, each axis's sign matched to `axes`' column
/// (the branch through the values being differentiated; the eigensolver picks signs freely).
Eigen::Matrix<Ref, 12, 1> principal_reference(const P6L& p, const Eigen::Matrix3d& axes) {
  Eigen::Matrix<Ref, 12, 1> y = principal_values(rigid::principal_axes(inertia_of(p)));
  for (int c = 0; c < 3; ++c)
    if (y.segment<3>(3 + 3 * c).dot(axes.col(c).cast<Ref>()) < 0)
      y.segment<3>(3 + 3 * c) = -y.segment<3>(3 + 3 * c);
  return y;
}

/// The Jet's values equal the double path's bit for bit (moments and stored quaternion).
template <int N>
void expect_values_of_double_path(const rigid::PrincipalInertia<ceres::Jet<double, N>>& pj,
                                  const rigid::PrincipalInertia<double>& pd) {
  for (int i = 0; i < 3; ++i) EXPECT_EQ(pj.moments(i).a, pd.moments(i)) << i;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(pj.R_b_p.coeffs()(i).a, pd.R_b_p.coeffs()(i)) << i;
}

/// principal_axes at the parameters p in double and with a Jet6 seed on each parameter: the
/// Jet's values checked to be the double path's and its derivatives finite.
struct PrincipalAtPoint {
  P6 p;
  rigid::PrincipalInertia<double> pd;
  rigid::PrincipalInertia<Jet6> pj;
  /// The derivatives of principal_values(pj) along the six seeds.
  Eigen::Matrix<double, 12, 6> jet;
  /// The axes of the double path (the columns of pd.R_b_p).
  Eigen::Matrix3d axes;
  /// Long double central differences of principal_reference at p with step h.
  Eigen::Matrix<Ref, 12, 6> central_reference(Ref h) const {
    return central<12, 6>([&](const P6L& x) { return principal_reference(x, axes); }, p.cast<Ref>(),
                          h);
  }
};

PrincipalAtPoint principal_at(const P6& p) {
  PrincipalAtPoint r{p,
                     rigid::principal_axes(inertia_of(p)),
                     rigid::principal_axes(inertia_of(seed<6>(p))),
                     {},
                     {}};
  expect_values_of_double_path(r.pj, r.pd);
  r.jet = jacobian<12, 6>(principal_values(r.pj));
  EXPECT_TRUE(r.jet.allFinite());
  r.axes = r.pd.R_b_p.matrix();
  return r;
}

TEST(AutodiffPrincipalAxes, SeparatedMomentsMatchCentralDifferencesAndReconstruct) {
  auto rng = rigid_test::make_rng(31);
  std::uniform_real_distribution<double> u(0.0, 0.2);
  Worst worst{"principal_axes, separated moments"};
  for (int n = 0; n < 4; ++n) {
    // Moments 0.4 or more apart (gap g >= 0.4), at most 2.4 (|I| <= 2.4), triangle inequality.
    const Eigen::Vector3d m(1.0 + u(rng), 1.6 + u(rng), 2.2 + u(rng));
    const PrincipalAtPoint at = principal_at(params_of(rigid::SO3d::random(rng), m));
    // Central differences with h = 1e-6: truncation h^2 |f'''|/6, where for a unit dS the third
    // derivatives of eigenvalues and eigenvectors are bounded by about 6/g^2 and 6/g^3 (< 94
    // at g = 0.4): below 2e-11; rounding eps_ld |I|/(g h) < 1e-12. The Jet's own error,
    // eps |I|/g^2, is 1e-15. Bound 1e-9: the sum with a factor of 50 for the constants of the
    // perturbation series that the estimate leaves out.
    const double c = rel(at.jet, at.central_reference(1e-6L));
    EXPECT_LT(c, 1e-9) << "tensor " << n;
    // R diag(m) R^T through the Jets has the derivative dS of the seeds (an identity of the
    // perturbation formulas that needs no reference): off by the eigenvectors' error
    // eps |I|/g times the rotation rate 1/g times |I|, a few roundings each: 32 eps (|I|/g)^2.
    const rigid::Matrix3<Jet6> r = at.pj.R_b_p.matrix();
    const rigid::Matrix3<Jet6> back = r * at.pj.moments.asDiagonal() * r.transpose();
    double a = 0;
    for (int k = 0; k < 6; ++k) {
      P6 e = P6::Zero();
      e(k) = 1;
      const Eigen::Matrix3d dS = inertia_of(e);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a = std::max(a, std::abs(back(i, j).v(k) - dS(i, j)));
    }
    EXPECT_LT(a, 32 * rigid_test::eps<double>() * (2.4 / 0.4) * (2.4 / 0.4)) << "tensor " << n;
    worst.update(a, c);
  }
}

TEST(AutodiffPrincipalAxes, CloseMomentsKeepTheValueAndTheDerivatives) {
  // Moments 1 and 1 + 1e-6 (above the repeated threshold sqrt(eps) |I|, so distinct): the
  // axes of the pair turn at a rate of about 1/g = 1e6 per unit dS, and the Jet carries it.
  auto rng = rigid_test::make_rng(32);
  const double g = 1e-6;
  const PrincipalAtPoint at =
      principal_at(params_of(rigid::SO3d::random(rng), Eigen::Vector3d(1.0, 1.0 + g, 1.7)));
  const Eigen::Matrix<double, 12, 6>& jet = at.jet;
  // h = 1e-10, far inside the radius g of the expansion: truncation h^2 6/g^3 /6 = 1e-2
  // against derivatives of 1e6 (1e-8 relative); rounding eps_ld |I|/(g h) = 2e-3 (2e-9
  // relative). The double eigensolver's axes of the pair are off by eps |I|/g = 4e-10, which
  // moves the moments' derivatives by twice that and the axes' by eps |I|/g^2 (4e-10
  // relative). Bound 1e-7 relative to the largest derivative, for both.
  const Eigen::Matrix<Ref, 12, 6> ref = at.central_reference(1e-10L);
  EXPECT_GT(jet.bottomRows<9>().cwiseAbs().maxCoeff(), 0.1 / g);
  EXPECT_LT(rel(jet.bottomRows<9>(), ref.bottomRows<9>()), 1e-7);
  EXPECT_LT(rel(jet.topRows<3>(), ref.topRows<3>()), 1e-7);
}

TEST(AutodiffPrincipalAxes, RepeatedMomentsAreDefinedAndExactWhereDifferentiable) {
  // An axisymmetric body, diag(1, 1, 1.5) turned and rounded to double: the pair is repeated
  // to rounding (moments within tol |I|).
  auto rng = rigid_test::make_rng(33);
  const P6 p = params_of(rigid::SO3d::random(rng), Eigen::Vector3d(1.0, 1.0, 1.5));
  const PrincipalAtPoint at = principal_at(p);
  const Eigen::Matrix<double, 12, 6>& jet = at.jet;
  const Eigen::Matrix3d& axes = at.axes;
  // The moments: for each seed k the one-sided derivative along +e_k, against a forward
  // difference in long double with h = 1e-7: error h |l''|/2 <= h |dS|^2/g (g = 0.5, the gap
  // to the third moment) = 2e-7, plus the pair's split in double (3e-16) over h. Bound 1e-6.
  const Eigen::Matrix<Ref, 12, 1> y0 = principal_reference(p.cast<Ref>(), axes);
  for (int k = 0; k < 6; ++k) {
    P6L x = p.cast<Ref>();
    x(k) += 1e-7L;
    const Eigen::Matrix<Ref, 3, 1> d = (principal_reference(x, axes) - y0).head<3>() / 1e-7L;
    EXPECT_LT(rel(jet.col(k).head<3>(), d), 1e-6) << "seed " << k;
  }
  // The third axis is differentiable (its eigenvalue is simple): central differences as for
  // separated moments (g = 0.5), bound 1e-9.
  EXPECT_LT(rel(jet.bottomRows<3>(), at.central_reference(1e-6L).bottomRows<3>()), 1e-9);
  // Within the repeated pair the axes do not turn: (R^T dR)(1, 0) = 0 for every seed (to the
  // rounding of R^T dR, a few eps of its largest entry).
  const rigid::Matrix3<Jet6> r = at.pj.R_b_p.matrix();
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix3d dR;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) dR(i, j) = r(i, j).v(k);
    const Eigen::Matrix3d omega = axes.transpose() * dR;
    EXPECT_LE(std::abs(omega(1, 0)), 8 * rigid_test::eps<double>() * omega.cwiseAbs().maxCoeff())
        << "seed " << k;
  }
}

TEST(AutodiffPrincipalAxes, SphericalTopHasTheEigenvaluesOfDsAndFixedAxes) {
  // I = 2 I_3 exactly: every moment repeated. The moments' one-sided derivatives along a
  // diagonal seed e_i e_i^T are the eigenvalues (0, 0, 1) of dS, along an off-diagonal one
  // (-1, 0, 1); the axes do not turn.
  P6 p;
  p << 2, 2, 2, 0, 0, 0;
  const rigid::PrincipalInertia<Jet6> pj = rigid::principal_axes(inertia_of(seed<6>(p)));
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector3d expected = k < 3 ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(-1, 0, 1);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(pj.moments(i).a, 2.0);
      EXPECT_NEAR(pj.moments(i).v(k), expected(i), 4 * rigid_test::eps<double>()) << k << i;
    }
    for (int i = 0; i < 4; ++i) EXPECT_EQ(pj.R_b_p.coeffs()(i).v(k), 0.0) << k << i;
  }
}

TEST(AutodiffPrincipalAxes, AutoDiffScalarAgreesWithJet) {
  // Only the diagonal seeded (AutoDiffScalar constants off the diagonal, with empty
  // derivative vectors), the same three seeds in a Jet3, and the fixed-size Ad6 with all six:
  // the same arithmetic on the same values, so the same numbers.
  auto rng = rigid_test::make_rng(34);
  const P6 p = params_of(rigid::SO3d::random(rng), Eigen::Vector3d(1.1, 1.5, 2.3));
  rigid::Matrix3<AdX> ia = inertia_of(p).cast<AdX>();
  rigid::Matrix3<Jet3> ij = inertia_of(p).cast<Jet3>();
  for (int i = 0; i < 3; ++i) {
    ia(i, i) = AdX(p(i), 3, i);
    ij(i, i) = Jet3(p(i), i);
  }
  const rigid::PrincipalInertia<AdX> pa = rigid::principal_axes(ia);
  const rigid::PrincipalInertia<Jet3> pj = rigid::principal_axes(ij);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(pa.moments(i).value(), pj.moments(i).a);
    EXPECT_LT(rel(pa.moments(i).derivatives(), pj.moments(i).v), 1e-15);
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(pa.R_b_p.coeffs()(i).value(), pj.R_b_p.coeffs()(i).a);
    EXPECT_LT(rel(pa.R_b_p.coeffs()(i).derivatives(), pj.R_b_p.coeffs()(i).v), 1e-15);
  }
  const auto xj = seed<6>(p);
  rigid::Matrix3<Ad6> i6 = inertia_of(p).cast<Ad6>();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) i6(r, c).derivatives() = inertia_of(xj)(r, c).v;
  const rigid::PrincipalInertia<Ad6> p6 = rigid::principal_axes(i6);
  const rigid::PrincipalInertia<Jet6> pj6 = rigid::principal_axes(inertia_of(xj));
  for (int i = 0; i < 3; ++i) EXPECT_LT(rel(p6.moments(i).derivatives(), pj6.moments(i).v), 1e-15);
  for (int i = 0; i < 4; ++i)
    EXPECT_LT(rel(p6.R_b_p.coeffs()(i).derivatives(), pj6.R_b_p.coeffs()(i).v), 1e-15);
  // RigidBody::principal_axes is the same decomposition of the body's tensor.
  const rigid::RigidBody<Jet6> body(Jet6(2.0), inertia_of(xj));
  const rigid::PrincipalInertia<Jet6> pb = body.principal_axes();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(pb.moments(i).a, pj6.moments(i).a);
    EXPECT_LT(rel(pb.moments(i).v, pj6.moments(i).v), 1e-15);
  }
  // A tensor that is not one is rejected as for double.
  EXPECT_THROW(rigid::principal_axes(rigid::Matrix3<Jet6>(-inertia_of(xj))), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Directional derivatives (one infinitesimal) through every branch, against the analytic
// Jacobians and long double differences
// ---------------------------------------------------------------------------------------------

using Jet1 = ceres::Jet<double, 1>;
template <class T>
using V3 = rigid::Vector3<T>;
template <class T>
using M3 = rigid::Matrix3<T>;
using Vector6L = Eigen::Matrix<Ref, 6, 1>;

/// a + b e: the value a, the derivative b along the one infinitesimal.
Jet1 dual(double a, double b) { return Jet1(a, Eigen::Matrix<double, 1, 1>(b)); }

/// v uniform in [-1, 1]^3, w = angle u with u uniform on the sphere and angle uniform in
/// [0, max_angle].
rigid::Vector6<double> random_twist(std::mt19937& gen, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> a(0.0, max_angle);
  const Eigen::Vector3d w = rigid_test::random_unit<double>(gen) * a(gen);
  rigid::Vector6<double> xi;
  xi << u(gen), u(gen), u(gen), w(0), w(1), w(2);
  return xi;
}

// exp, log, matrix, products and the Jacobians of SO3 under Jet: the derivatives match long
// double central differences on both sides of every series branch.
TEST(SO3AutoDiff, DerivativesThroughEveryBranch) {
  using D = rigid::SO3<Jet1>;
  using RR = rigid::SO3<Ref>;
  auto g = rigid_test::make_rng(18);
  for (double mag : {0.0, 1e-9, 1e-3, 0.5, 2.0, 3.1}) {
    const V3<double> w0 = rigid_test::random_unit<double>(g) * mag;
    const V3<double> dir = rigid_test::random_unit<double>(g);
    const V3<double> p = rigid_test::random_vec<double, 3>(g);
    // f(s) = log(exp(w0 + s dir) * exp(p)) * p, differentiated at s = 0.
    V3<Jet1> w;
    for (int i = 0; i < 3; ++i) w(i) = dual(w0(i), dir(i));
    const V3<Jet1> pd = p.cast<Jet1>();
    const D r = D::exp(w) * D::exp(pd);
    const Jet1 f =
        r.log().dot(pd) + (r * pd).sum() + r.matrix().trace() + (D::left_jacobian(w) * pd).sum();
    auto f_ref = [&](Ref s) {
      const V3<Ref> wr = w0.cast<Ref>() + s * dir.cast<Ref>();
      const V3<Ref> pr = p.cast<Ref>();
      const RR x = RR::exp(wr) * RR::exp(pr);
      return x.log().dot(pr) + (x * pr).sum() + x.matrix().trace() +
             (RR::left_jacobian(wr) * pr).sum();
    };
    const Ref h = rigid_test::ref_step();
    const Ref df = (f_ref(h) - f_ref(-h)) / (2 * h);
    EXPECT_NEAR(f.a, double(f_ref(0)), 1e-13) << "|w| = " << mag;
    EXPECT_NEAR(f.v[0], double(df), 1e-11 * (1 + std::abs(double(df)))) << "|w| = " << mag;
  }
}

/// Forward mode under Jet (which also proves that every Jacobian compiles for it): for
/// X (+) eps d, the derivative parts of log, of the rotated point and of exp(w + eps d) (-)
/// exp(w) are J d, with J from the double calls. Same arithmetic to rounding: 64 eps of double.
TEST(JacobiansSO3AutoDiff, ForwardModeMatchesJacobians) {
  using D = rigid::SO3<Jet1>;
  auto g = rigid_test::make_rng(607);
  const Ref tol = 64 * Ref(rigid_test::eps<double>());
  for (int n = 0; n < 20; ++n) {
    const rigid::SO3d X = rigid::SO3d::random(g);
    const V3<double> d = rigid_test::random_vec<double, 3>(g),
                     p = rigid_test::random_vec<double, 3>(g);
    const V3<double> w = X.log();
    V3<Jet1> de;
    for (int i = 0; i < 3; ++i) de(i) = dual(0.0, d(i));
    const D Xd = D(X.cast<Jet1>()) * D::exp(de);
    M3<double> Jlog, Jact, Jexp;
    X.log(Jlog);
    X.act(p, Jact);
    rigid::SO3d::exp(w, Jexp);
    const V3<Jet1> lw = Xd.log();
    const V3<Jet1> rp = Xd * p.cast<Jet1>();
    V3<Jet1> wd;
    for (int i = 0; i < 3; ++i) wd(i) = dual(w(i), d(i));
    const V3<Jet1> ew = (D(rigid::SO3d::exp(w).cast<Jet1>()).inverse() * D::exp(wd)).log();
    V3<double> dl, dr, de2;
    for (int i = 0; i < 3; ++i) dl(i) = lw(i).v[0], dr(i) = rp(i).v[0], de2(i) = ew(i).v[0];
    EXPECT_LE(rigid_test::rel_err(dl, V3<double>(Jlog * d)), tol);
    EXPECT_LE(rigid_test::rel_err(dr, V3<double>(Jact * d)), tol * 10);  // |p| up to sqrt(3)
    EXPECT_LE(rigid_test::rel_err(de2, V3<double>(Jexp * d)), tol);
  }
  // Every Jacobian entry point instantiates for Jet.
  const D A = D::exp(V3<Jet1>(Jet1(0.1), Jet1(0.2), Jet1(0.3)));
  const V3<Jet1> ones = V3<Jet1>::Constant(Jet1(1.0));
  M3<Jet1> J1, J2;
  Eigen::Matrix<Jet1, 9, 3> Jm;
  A.inverse(J1);
  A.compose(A, J1, J2);
  A.act(ones, J1, J2);
  A.log(J1);
  D::exp(ones, J1);
  A.plus(ones, J1, J2);
  A.minus(A, J1, J2);
  A.between(A, J1, J2);
  A.apply_adjoint(ones, J1, J2);
  A.lplus(ones, J1, J2);
  A.lminus(A, J1, J2);
  A.matrix(Jm);
  interpolate(A, A, Jet1(0.5), J1, J2);
  Eigen::Matrix<Jet1, 3, 4> Jq;
  A.quaternion().rotate(ones, J1, J2, Jq);
  EXPECT_NEAR(J2(0, 0).a, A.matrix()(0, 0).a, 1e-15);  // J_v = R
}

/// SE3 under Jet goes through exp, log, products, inverse, the point map and the four
/// Jacobians, on both sides of every series branch (|w|^2 against eps, 1, 4 and 10); its
/// derivative matches a long double 5-point difference of the same function.
TEST(SE3AutoDiff, DerivativesThroughEveryBranch) {
  using D = rigid::SE3<Jet1>;
  using GL = rigid::SE3<Ref>;
  std::mt19937 gen(15);
  const auto wide = [](const auto& m) { return m.template cast<Ref>().eval(); };
  for (double mag : {0.0, 1e-9, 1e-3, 0.9, 1.1, 1.9, 2.1, 3.0, 3.2}) {
    rigid::Vector6<double> xi0 = random_twist(gen, 1.0);
    xi0.tail<3>() = rigid_test::random_unit<double>(gen) * mag;
    const rigid::Vector6<double> dir = random_twist(gen, 1.0);
    const rigid::Vector6<double> eta = random_twist(gen, 0.5);
    const rigid::Vector3<double> p(0.3, -1.2, 0.7);
    rigid::Vector6<Jet1> xi;
    for (int i = 0; i < 6; ++i) xi(i) = dual(xi0(i), dir(i));
    const rigid::Vector6<Jet1> eta_d = eta.cast<Jet1>();
    const D g = D::exp(xi) * D::exp(eta_d);
    const Jet1 f = g.log().dot(eta_d) + (g.inverse() * p.cast<Jet1>()).sum() +
                   (D::right_jacobian(xi) * eta_d).sum() + (D::left_jacobian(xi) * eta_d).sum() +
                   (D::right_jacobian_inverse(xi) * eta_d).sum() +
                   (D::left_jacobian_inverse(xi) * eta_d).sum();
    const auto f_ref = [&](Ref s) {
      const Vector6L x = wide(xi0) + s * wide(dir);
      const Vector6L e = wide(eta);
      const GL r = GL::exp(x) * GL::exp(e);
      return r.log().dot(e) + (r.inverse() * wide(p)).sum() + (GL::right_jacobian(x) * e).sum() +
             (GL::left_jacobian(x) * e).sum() + (GL::right_jacobian_inverse(x) * e).sum() +
             (GL::left_jacobian_inverse(x) * e).sum();
    };
    const Ref h = std::ldexp(1.0L, -12);
    const Ref df = (-f_ref(2 * h) + 8 * f_ref(h) - 8 * f_ref(-h) + f_ref(-2 * h)) / (12 * h);
    EXPECT_NEAR(f.a, double(f_ref(0)), 1e-13 * (1 + std::abs(double(f_ref(0))))) << mag;
    EXPECT_NEAR(f.v[0], double(df), 1e-12 * (1 + std::abs(double(df)))) << mag;
  }
}

TEST(AutodiffDerivatives, AutoDiffScalarLogNearPiMatchesInverseRightJacobian) {
  // The same check as for Jet with Eigen's AutoDiffScalar (dynamic derivative vector).
  auto rng = rigid_test::make_rng(15);
  for (const double angle : {0.0, 1e-6, 1.0, 3.141592}) {
    const Eigen::Vector3d u = rigid_test::random_unit<double>(rng);
    const rigid::SO3d r = rigid::SO3d::exp(Eigen::Vector3d(angle * u));
    Eigen::Matrix3d jinv;
    r.log(jinv);
    rigid::Vector3<AdX> d;
    for (int i = 0; i < 3; ++i) d(i) = AdX(0.0, 3, i);
    const rigid::SO3<AdX> ra =
        rigid::SO3<AdX>::from_quaternion_unchecked(rigid::Quaternion<AdX>::from_xyzw(
            AdX(r.coeffs()(0)), AdX(r.coeffs()(1)), AdX(r.coeffs()(2)), AdX(r.coeffs()(3))));
    const rigid::Vector3<AdX> l = (ra * rigid::SO3<AdX>::exp(d)).log();
    Eigen::Matrix3d jl;
    for (int i = 0; i < 3; ++i) jl.row(i) = l(i).derivatives().transpose();
    EXPECT_LT(rel(jl, jinv), 1e-13) << "angle " << angle;
  }
}

}  // namespace
