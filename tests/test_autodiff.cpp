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

namespace {

using Jet6 = ceres::Jet<double, 6>;
using Jet3 = ceres::Jet<double, 3>;
using AdX = Eigen::AutoDiffScalar<Eigen::VectorXd>;
using Ad6 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
using Ref = long double;

template <class T>
constexpr bool is_jet = false;
template <int N>
constexpr bool is_jet<ceres::Jet<double, N>> = true;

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
  // RigidBody: its validating constructor runs Eigen's SelfAdjointEigenSolver, which does not
  // compile for ceres::Jet (its comma initializers take int, Jet's constructor is explicit).
  if constexpr (!is_jet<T>) {
    rigid::Matrix3<T> I = rigid::Matrix3<T>::Identity();
    I(0, 0) = T(2);
    const rigid::RigidBody<T> body(T(1.5), I);
    rigid::RigidBodyState<T> st;
    st.w_b = w;
    const auto st2 = body.step(st, T(0.01), p, w);
    s += st2.p_w(0) + st2.R_w_b.coeffs()(0) + body.kinetic_energy(st2);
  }
  return value(s);
}

TEST(Autodiff, WholeApiCompilesAndAgreesWithDouble) {
  const double ref = exercise<double>();
  // The double run includes the RigidBody terms the Jet run skips; compare like with like.
  EXPECT_NEAR(exercise<AdX>(), ref, 1e-12 * std::abs(ref));
  EXPECT_NEAR(exercise<Ad6>(), ref, 1e-12 * std::abs(ref));
  const double jet = exercise<Jet6>();
  EXPECT_TRUE(std::isfinite(jet));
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
