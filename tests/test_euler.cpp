// Tests of rigid::Euler (include/rigid/euler.hpp) and its kernels (rigid/detail/simd/trig.hpp).
//
// Expected values come from mathematics (elementary rotations and Hamilton products in long
// double, the lecture notes' closed forms, finite differences in long double) or from SciPy
// (tests/data/euler_scipy.csv), never from the code under test. Tolerances are multiples of
// the scalar's epsilon, stated per test.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <rigid/euler.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_util.hpp"

#ifndef RIGID_TEST_DATA_DIR
#define RIGID_TEST_DATA_DIR "tests/data"
#endif

// Explicit instantiation: every non-template member of every sequence and scalar compiles.
template class rigid::Euler<double, 0, 1, 2>;
template class rigid::Euler<double, 0, 2, 1>;
template class rigid::Euler<double, 1, 0, 2>;
template class rigid::Euler<double, 1, 2, 0>;
template class rigid::Euler<double, 2, 0, 1>;
template class rigid::Euler<double, 2, 1, 0>;
template class rigid::Euler<double, 0, 1, 0>;
template class rigid::Euler<double, 0, 2, 0>;
template class rigid::Euler<double, 1, 0, 1>;
template class rigid::Euler<double, 1, 2, 1>;
template class rigid::Euler<double, 2, 0, 2>;
template class rigid::Euler<double, 2, 1, 2>;
template class rigid::Euler<float, 0, 1, 2>;
template class rigid::Euler<float, 0, 2, 1>;
template class rigid::Euler<float, 1, 0, 2>;
template class rigid::Euler<float, 1, 2, 0>;
template class rigid::Euler<float, 2, 0, 1>;
template class rigid::Euler<float, 2, 1, 0>;
template class rigid::Euler<float, 0, 1, 0>;
template class rigid::Euler<float, 0, 2, 0>;
template class rigid::Euler<float, 1, 0, 1>;
template class rigid::Euler<float, 1, 2, 1>;
template class rigid::Euler<float, 2, 0, 2>;
template class rigid::Euler<float, 2, 1, 2>;
template class rigid::Euler<long double, 2, 0, 1>;  // the scalar of the reference computations
template class rigid::detail::EulerRollPitchYaw<rigid::EulerZXYd, double, 1, 2, 0>;
template class rigid::detail::EulerRollPitchYaw<rigid::EulerZYXd, double, 2, 1, 0>;
template class rigid::detail::EulerRollPitchYaw<rigid::EulerZXYf, float, 1, 2, 0>;
template class rigid::detail::EulerRollPitchYaw<rigid::EulerZYXf, float, 2, 1, 0>;

namespace {

using rigid::detail::EulerAxes;

// The axis algebra: invalid sequences are recognised (the class itself static_asserts), and
// the parity is that of the permutation (i, j, k).
static_assert(!EulerAxes<0, 0, 1>::valid && !EulerAxes<1, 2, 2>::valid &&
              !EulerAxes<0, 3, 1>::valid);
static_assert(EulerAxes<0, 1, 2>::valid && EulerAxes<2, 1, 2>::valid);
static_assert(EulerAxes<0, 1, 2>::parity == 1 && EulerAxes<1, 2, 0>::parity == 1 &&
              EulerAxes<2, 0, 1>::parity == 1);
static_assert(EulerAxes<0, 2, 1>::parity == -1 && EulerAxes<2, 1, 0>::parity == -1 &&
              EulerAxes<1, 0, 2>::parity == -1);
static_assert(EulerAxes<0, 1, 0>::k == 2 && EulerAxes<2, 1, 2>::k == 0 &&
              EulerAxes<2, 1, 2>::parity == -1);

using LD = long double;
using M3L = Eigen::Matrix<LD, 3, 3>;
using V3L = Eigen::Matrix<LD, 3, 1>;
using V4L = Eigen::Matrix<LD, 4, 1>;  // (w, x, y, z)

const LD kPi = 3.141592653589793238462643383279502884L;

template <class T>
double eps() {
  return double(std::numeric_limits<T>::epsilon());
}

/// Rot(axis, t) of the lecture notes, in long double.
M3L rot(int axis, LD t) {
  const LD c = std::cos(t), s = std::sin(t);
  M3L m = M3L::Identity();
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  m(a, a) = c;
  m(a, b) = -s;
  m(b, a) = s;
  m(b, b) = c;
  return m;
}

/// Hamilton product of (w, x, y, z) quaternions, in long double.
V4L hamilton(const V4L& p, const V4L& q) {
  const V3L pv = p.tail<3>(), qv = q.tail<3>();
  V4L r;
  r[0] = p[0] * q[0] - pv.dot(qv);
  r.tail<3>() = p[0] * qv + q[0] * pv + pv.cross(qv);
  return r;
}

V4L half_turn_quaternion(int axis, LD t) {
  V4L q(std::cos(t / 2), 0, 0, 0);
  q[1 + axis] = std::sin(t / 2);
  return q;
}

/// The reference rotation of the intrinsic sequence of E: R_A0(a0) R_A1(a1) R_A2(a2).
template <class E>
M3L reference_matrix(LD a0, LD a1, LD a2) {
  return rot(E::axis0, a0) * rot(E::axis1, a1) * rot(E::axis2, a2);
}
template <class E>
V4L reference_quaternion(LD a0, LD a1, LD a2) {
  return hamilton(hamilton(half_turn_quaternion(E::axis0, a0), half_turn_quaternion(E::axis1, a1)),
                  half_turn_quaternion(E::axis2, a2));
}

template <class T>
V4L wxyz_ld(const rigid::Quaternion<T>& q) {
  return V4L(LD(q.w()), LD(q.x()), LD(q.y()), LD(q.z()));
}

/// max|q1 - q2| or max|q1 + q2|, whichever is smaller (q and -q are one rotation).
double quaternion_distance(const V4L& a, const V4L& b) {
  return double(std::min((a - b).cwiseAbs().maxCoeff(), (a + b).cwiseAbs().maxCoeff()));
}

template <class D>
double max_abs(const Eigen::MatrixBase<D>& m) {
  return double(m.cwiseAbs().maxCoeff());
}

/// a - b wrapped into (-pi, pi].
double angle_difference(double a, double b) {
  double d = std::remainder(a - b, 2.0 * double(kPi));
  return d;
}

/// vee of the skew part, long double.
V3L vee_ld(const M3L& m) {
  return V3L(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) / 2;
}

/// Calls f(E{}) for each of the 12 sequences with scalar T.
template <class T, class F>
void for_each_sequence(F&& f) {
  f(rigid::EulerXYZ<T>());
  f(rigid::EulerXZY<T>());
  f(rigid::EulerYXZ<T>());
  f(rigid::EulerYZX<T>());
  f(rigid::EulerZXY<T>());
  f(rigid::EulerZYX<T>());
  f(rigid::EulerXYX<T>());
  f(rigid::EulerXZX<T>());
  f(rigid::EulerYXY<T>());
  f(rigid::EulerYZY<T>());
  f(rigid::EulerZXZ<T>());
  f(rigid::EulerZYZ<T>());
}

/// The middle-angle values at which a sequence locks.
template <class E>
std::vector<LD> lock_values() {
  if (E::is_proper) return {LD(0), kPi};
  return {-kPi / 2, kPi / 2};
}

/// |cos be| or |sin be| in long double: the lock distance of the reference angles.
template <class E>
LD lock_distance_ld(LD be) {
  return E::is_proper ? std::abs(std::sin(be)) : std::abs(std::cos(be));
}

// ----------------------------------------------------------------------------------------
// SciPy reference data.
// ----------------------------------------------------------------------------------------
struct ScipyRow {
  std::string seq;
  double a[3];
  double r[9];
  double q[4];  // w, x, y, z with w >= 0
  double p[3];
  bool near_lock;
};

std::vector<ScipyRow> load_scipy() {
  const std::string path = std::string(RIGID_TEST_DATA_DIR) + "/euler_scipy.csv";
  std::ifstream in(path);
  std::vector<ScipyRow> rows;
  if (!in) return rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    ScipyRow row;
    std::string tok;
    std::getline(ss, row.seq, ',');
    std::vector<double> v;
    while (std::getline(ss, tok, ',')) v.push_back(std::stod(tok));
    if (v.size() != 20) continue;
    for (std::size_t n = 0; n < 3; ++n) row.a[n] = v[n];
    for (std::size_t n = 0; n < 9; ++n) row.r[n] = v[3 + n];
    for (std::size_t n = 0; n < 4; ++n) row.q[n] = v[12 + n];
    for (std::size_t n = 0; n < 3; ++n) row.p[n] = v[16 + n];
    row.near_lock = v[19] != 0;
    rows.push_back(row);
  }
  return rows;
}

const std::vector<ScipyRow>& scipy_rows() {
  static const std::vector<ScipyRow> rows = load_scipy();
  return rows;
}

template <class T>
class EulerTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(EulerTest, Scalars);

// ----------------------------------------------------------------------------------------
// Z-X-Y, the headline sequence.
// ----------------------------------------------------------------------------------------

// R = Rz(psi) Rx(phi) Ry(theta), the notes' explicit matrix element by element (4 eps).
TYPED_TEST(EulerTest, ZxyMatchesTheNotesExplicitMatrix) {
  using T = TypeParam;
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  for (int n = 0; n < 500; ++n) {
    const T psi = T(u(gen)), phi = T(u(gen) / 2), theta = T(u(gen));
    const auto e = rigid::EulerZXY<T>::from_roll_pitch_yaw(phi, theta, psi);
    const LD cf = std::cos(LD(phi)), sf = std::sin(LD(phi)), ct = std::cos(LD(theta)),
             st = std::sin(LD(theta)), cp = std::cos(LD(psi)), sp = std::sin(LD(psi));
    M3L notes;
    notes << cp * ct - sf * sp * st, -cf * sp, cp * st + ct * sf * sp,  //
        ct * sp + cp * sf * st, cf * cp, sp * st - cp * ct * sf,        //
        -cf * st, sf, cf * ct;
    const M3L got = e.matrix().template cast<LD>();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        ASSERT_NEAR(double(got(i, j)), double(notes(i, j)), 4 * eps<T>())
            << "entry (" << i << ", " << j << ") of " << e;
  }
}

TYPED_TEST(EulerTest, ZxyAccessorsFollowTheConvention) {
  using T = TypeParam;
  const T phi = T(0.3), theta = T(-0.7), psi = T(2.1);
  const auto e = rigid::EulerZXY<T>::from_roll_pitch_yaw(phi, theta, psi);
  EXPECT_EQ(e.yaw(), psi);
  EXPECT_EQ(e.roll(), phi);
  EXPECT_EQ(e.pitch(), theta);
  EXPECT_EQ(e.angles(), rigid::Vector3<T>(psi, phi, theta));  // stored in sequence order
  EXPECT_EQ(e.roll_pitch_yaw(), rigid::Vector3<T>(phi, theta, psi));
  EXPECT_EQ(e[0], psi);
  EXPECT_EQ(e[1], phi);
  EXPECT_EQ(e[2], theta);
  const M3L ref = rot(2, LD(psi)) * rot(0, LD(phi)) * rot(1, LD(theta));
  EXPECT_LE(max_abs(e.matrix().template cast<LD>() - ref), 4 * eps<T>());
  EXPECT_STREQ(rigid::EulerZXY<T>::name(), "ZXY");
  EXPECT_STREQ(rigid::EulerZXY<T>::extrinsic_name(), "yxz");
}

// Z-Y-X: yaw-pitch-roll, R = Rz(psi) Ry(theta) Rx(phi) (ROS's RPY).
TYPED_TEST(EulerTest, ZyxAccessorsFollowTheConvention) {
  using T = TypeParam;
  const T phi = T(-1.2), theta = T(0.4), psi = T(-2.8);
  const auto e = rigid::EulerZYX<T>::from_roll_pitch_yaw(phi, theta, psi);
  EXPECT_EQ(e.angles(), rigid::Vector3<T>(psi, theta, phi));
  EXPECT_EQ(e.yaw(), psi);
  EXPECT_EQ(e.pitch(), theta);
  EXPECT_EQ(e.roll(), phi);
  const M3L ref = rot(2, LD(psi)) * rot(1, LD(theta)) * rot(0, LD(phi));
  EXPECT_LE(max_abs(e.matrix().template cast<LD>() - ref), 4 * eps<T>());
  // Extrinsic x-y-z with angles (phi, theta, psi) is the same rotation.
  const auto x = rigid::EulerZYX<T>::from_extrinsic(phi, theta, psi);
  EXPECT_EQ(x.angles(), e.angles());
  EXPECT_EQ(x.to_extrinsic(), rigid::Vector3<T>(phi, theta, psi));
  EXPECT_STREQ(rigid::EulerZYX<T>::extrinsic_name(), "xyz");
}

// The notes' body-rate matrix in (roll, pitch, yaw) order:
// [[c th, 0, -c ph s th], [0, 1, s ph], [s th, 0, c ph c th]], determinant cos(phi).
TYPED_TEST(EulerTest, ZxyBodyRateMatrixMatchesTheNotes) {
  using T = TypeParam;
  std::mt19937 gen(12);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  for (int n = 0; n < 200; ++n) {
    const T phi = T(u(gen) / 2.1), theta = T(u(gen)), psi = T(u(gen));
    const auto e = rigid::EulerZXY<T>::from_roll_pitch_yaw(phi, theta, psi);
    const LD cf = std::cos(LD(phi)), sf = std::sin(LD(phi)), ct = std::cos(LD(theta)),
             st = std::sin(LD(theta));
    M3L notes;
    notes << ct, 0, -cf * st,  //
        0, 1, sf,              //
        st, 0, cf * ct;
    const M3L got = e.body_rate_matrix_rpy().template cast<LD>();
    ASSERT_LE(max_abs(got - notes), 2 * eps<T>()) << e;
    EXPECT_NEAR(double(got.determinant()), double(cf), 8 * eps<T>());
    // The same matrix with the columns in sequence order (psi, phi, theta).
    const rigid::Matrix3<T> eb = e.body_rate_matrix();
    EXPECT_EQ(eb.col(0), e.body_rate_matrix_rpy().col(2));
    EXPECT_EQ(eb.col(1), e.body_rate_matrix_rpy().col(0));
    EXPECT_EQ(eb.col(2), e.body_rate_matrix_rpy().col(1));
    const rigid::Vector3<T> rpy_rates(T(0.5), T(-1.5), T(0.25));
    const V3L w = notes * rpy_rates.template cast<LD>();
    EXPECT_LE(max_abs(e.body_angular_velocity_rpy(rpy_rates).template cast<LD>() - w),
              8 * eps<T>());
    // Inverse: |E^-1| grows as 1/cos(phi); |cos phi| >= 0.05 here.
    const rigid::Vector3<T> back = e.rpy_rates_from_body(e.body_angular_velocity_rpy(rpy_rates));
    EXPECT_LE(max_abs(back - rpy_rates), 64 * eps<T>() / std::abs(double(cf)));
  }
}

// ----------------------------------------------------------------------------------------
// Every sequence: closed forms against products of elementary rotations.
// ----------------------------------------------------------------------------------------

// Matrix within 4 eps, quaternion within 2 eps (up to sign) of the long-double product, for
// angles anywhere in (-3 pi, 3 pi) (not necessarily principal).
TYPED_TEST(EulerTest, ClosedFormsMatchProductsOfElementaryRotations) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    std::mt19937 gen(13);
    std::uniform_real_distribution<double> u(-9.0, 9.0);
    double worst_m = 0, worst_q = 0;
    for (int n = 0; n < 1000; ++n) {
      const E e(T(u(gen)), T(u(gen)), T(u(gen)));
      const LD a0 = e[0], a1 = e[1], a2 = e[2];
      worst_m = std::max(worst_m,
                         max_abs(e.matrix().template cast<LD>() - reference_matrix<E>(a0, a1, a2)));
      worst_q = std::max(worst_q, quaternion_distance(wxyz_ld(e.to_quaternion()),
                                                      reference_quaternion<E>(a0, a1, a2)));
      // to_quaternion is the smooth product itself, not canonicalised.
      EXPECT_LE(double((wxyz_ld(e.to_quaternion()) - reference_quaternion<E>(a0, a1, a2))
                           .cwiseAbs()
                           .maxCoeff()),
                2 * eps<T>());
    }
    EXPECT_LE(worst_m, 4 * eps<T>());
    EXPECT_LE(worst_q, 2 * eps<T>());
    // to_so3 holds the same quaternion.
    const E e(T(0.4), T(-1.1), T(2.5));
    EXPECT_EQ(e.to_so3().quaternion().xyzw(), e.to_quaternion().xyzw());
  });
}

// Extrinsic sequence (fixed axes A2, A1, A0): each step multiplies on the left.
TYPED_TEST(EulerTest, ExtrinsicFactoryComposesAboutFixedAxes) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    const T e0 = T(0.7), e1 = T(-0.4), e2 = T(2.2);
    const E e = E::from_extrinsic(e0, e1, e2);
    M3L r = rot(E::axis2, LD(e0));  // first about the fixed axis A2
    r = rot(E::axis1, LD(e1)) * r;  // then about the fixed axis A1
    r = rot(E::axis0, LD(e2)) * r;  // then about the fixed axis A0
    EXPECT_LE(max_abs(e.matrix().template cast<LD>() - r), 4 * eps<T>());
    EXPECT_EQ(e.to_extrinsic(), rigid::Vector3<T>(e0, e1, e2));
    const std::string name = E::name(), ext = E::extrinsic_name();
    ASSERT_EQ(ext.size(), 3U);
    for (std::size_t n = 0; n < 3; ++n) EXPECT_EQ(ext[n], char(name[2 - n] - 'X' + 'x'));
  });
}

// ----------------------------------------------------------------------------------------
// SciPy (scipy.spatial.transform.Rotation 1.10, upper-case = intrinsic sequences).
// ----------------------------------------------------------------------------------------

// Angles -> rotation: the CSV's matrix within 8 eps (ours < 4 eps plus SciPy's own rounding),
// the quaternion within 4 eps up to sign (float: plus the effect of rounding the angles).
TYPED_TEST(EulerTest, AnglesToRotationMatchScipy) {
  using T = TypeParam;
  ASSERT_EQ(scipy_rows().size(), 843U) << "cannot read " RIGID_TEST_DATA_DIR "/euler_scipy.csv";
  int seen = 0;
  for_each_sequence<T>([&seen](auto tag) {
    using E = decltype(tag);
    for (const ScipyRow& row : scipy_rows()) {
      if (row.seq != E::name()) continue;
      ++seen;
      const E e(T(row.a[0]), T(row.a[1]), T(row.a[2]));
      // In float the angles themselves are rounded: an entry of R moves by at most
      // sum |da_n| (|dR/da_n| <= 1), a quaternion component by half of it.
      double da = 0;
      for (int n = 0; n < 3; ++n) da += std::abs(row.a[n] - double(e[n]));
      M3L r;
      for (int n = 0; n < 9; ++n) r(n / 3, n % 3) = row.r[n];
      const V4L q(row.q[0], row.q[1], row.q[2], row.q[3]);
      ASSERT_LE(max_abs(e.matrix().template cast<LD>() - r), 8 * eps<T>() + da) << e;
      ASSERT_LE(quaternion_distance(wxyz_ld(e.to_quaternion()), q), 4 * eps<T>() + da / 2) << e;
    }
  });
  EXPECT_EQ(seen, 843);
}

// The CSV itself agrees with the long-double reference (SciPy's convention is ours).
TEST(EulerScipy, ReferenceDataFollowsTheConvention) {
  for_each_sequence<double>([](auto tag) {
    using E = decltype(tag);
    for (const ScipyRow& row : scipy_rows()) {
      if (row.seq != E::name()) continue;
      M3L r;
      for (int n = 0; n < 9; ++n) r(n / 3, n % 3) = row.r[n];
      ASSERT_LE(max_abs(r - reference_matrix<E>(row.a[0], row.a[1], row.a[2])), 8 * eps<double>());
    }
  });
}

// Rotation -> principal angles, from the matrix and from the quaternion. Regular rows: the
// CSV's angles, to within 8 eps (1 + 1/lock_distance) (the first and third angles are
// ill-conditioned near the lock: d(angles)/dR grows as 1/|cos be| or 1/|sin be|; both SciPy
// and rigid are accurate to that). near_lock rows (SciPy locked, with its 1e-7 window, or
// ill-conditioned): the rotation of our angles must be the CSV's rotation (6 eps).
TYPED_TEST(EulerTest, RotationToAnglesMatchScipy) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    for (const ScipyRow& row : scipy_rows()) {
      if (row.seq != E::name()) continue;
      rigid::Matrix3<T> r;
      for (int n = 0; n < 9; ++n) r(n / 3, n % 3) = T(row.r[n]);
      const auto q =
          rigid::Quaternion<T>::from_wxyz(T(row.q[0]), T(row.q[1]), T(row.q[2]), T(row.q[3]));
      const E from_r = E::from_matrix(r);
      const E from_q = E::from_quaternion(q);
      for (const E& e : {from_r, from_q}) {
        // Principal ranges.
        const double p = double(rigid::pi<T>());
        for (int n : {0, 2}) {
          ASSERT_GT(double(e[n]), -p) << e;
          ASSERT_LE(double(e[n]), p) << e;
        }
        if (E::is_proper) {
          ASSERT_GE(double(e[1]), 0.0) << e;
          ASSERT_LE(double(e[1]), p) << e;
        } else {
          ASSERT_LE(std::abs(double(e[1])), p / 2) << e;
        }
        if (!row.near_lock) {
          const double ld = double(lock_distance_ld<E>(row.p[1]));
          const double tol = 8 * eps<T>() * (1 + 1 / ld);
          for (int n = 0; n < 3; ++n)
            ASSERT_LE(std::abs(angle_difference(double(e[n]), row.p[n])), tol)
                << e << " vs SciPy (" << row.p[0] << ", " << row.p[1] << ", " << row.p[2] << ")";
        }
        M3L rr;
        for (int n = 0; n < 9; ++n) rr(n / 3, n % 3) = LD(T(row.r[n]));
        ASSERT_LE(max_abs(e.matrix().template cast<LD>() - rr), 6 * eps<T>()) << e;
      }
    }
  });
}

// At an exact lock both SciPy and rigid set ga = 0 and put the free angle into al.
TEST(EulerScipy, ExactLockRowsMatchScipysChoice) {
  int locked_rows = 0;
  for_each_sequence<double>([&locked_rows](auto tag) {
    using E = decltype(tag);
    for (const ScipyRow& row : scipy_rows()) {
      if (row.seq != E::name() || !row.near_lock) continue;
      rigid::Matrix3<double> r;
      for (int n = 0; n < 9; ++n) r(n / 3, n % 3) = row.r[n];
      const E e = E::from_matrix(r);
      if (!e.is_gimbal_locked()) continue;  // 1e-7 and 1e-10 from the lock: regular here
      ++locked_rows;
      SCOPED_TRACE(E::name());
      EXPECT_EQ(e[2], 0.0);
      EXPECT_EQ(row.p[2], 0.0);
      EXPECT_NEAR(angle_difference(e[0], row.p[0]), 0.0, 8 * eps<double>()) << e;
      const E f =
          E::from_quaternion(rigid::Quaterniond::from_wxyz(row.q[0], row.q[1], row.q[2], row.q[3]));
      EXPECT_TRUE(f.is_gimbal_locked()) << f;
      EXPECT_EQ(f[2], 0.0);
      EXPECT_NEAR(angle_difference(f[0], row.p[0]), 0.0, 8 * eps<double>()) << f;
    }
  });
  EXPECT_GE(locked_rows, 12);  // at least one exact lock per sequence
}

// SciPy's published intrinsic Z-X-Y cases, (30, 60, 45), (30, 60, 30), (45, 30, 60) degrees,
// the last three rows of the CSV.
TYPED_TEST(EulerTest, ScipyPublishedZxyCases) {
  using T = TypeParam;
  const double deg = double(kPi) / 180;
  const double cases[3][3] = {{30, 60, 45}, {30, 60, 30}, {45, 30, 60}};
  const auto& rows = scipy_rows();
  ASSERT_GE(rows.size(), 3U);
  for (int c = 0; c < 3; ++c) {
    const ScipyRow& row = rows[rows.size() - 3 + std::size_t(c)];
    ASSERT_EQ(row.seq, "ZXY");
    for (int n = 0; n < 3; ++n) ASSERT_NEAR(row.a[n], cases[c][n] * deg, 1e-15);
    const rigid::EulerZXY<T> e(T(cases[c][0] * deg), T(cases[c][1] * deg), T(cases[c][2] * deg));
    for (int n = 0; n < 9; ++n)
      EXPECT_NEAR(double(e.matrix()(n / 3, n % 3)), row.r[n], 4 * eps<T>());
    rigid::Matrix3<T> r;
    for (int n = 0; n < 9; ++n) r(n / 3, n % 3) = T(row.r[n]);
    const auto back = rigid::EulerZXY<T>::from_matrix(r);
    // Far from the lock (cos 60 deg = 0.5 at worst): within 8 eps (1 + 1/0.5).
    for (int n = 0; n < 3; ++n) EXPECT_NEAR(double(back[n]), cases[c][n] * deg, 24 * eps<T>());
    for (int n = 0; n < 3; ++n) EXPECT_NEAR(double(back[n]), row.p[n], 24 * eps<T>());
  }
}

// ----------------------------------------------------------------------------------------
// The notes' Z-Y-Z rules.
// ----------------------------------------------------------------------------------------

// |R33| < 1: two solutions, theta = +-arccos(R33), phi = atan2(+-R23, +-R13),
// psi = atan2(+-R32, -+R31); the principal one has theta in (0, pi).
TYPED_TEST(EulerTest, ZyzHasTwoSolutionsAwayFromTheLock) {
  using T = TypeParam;
  std::mt19937 gen(14);
  std::uniform_real_distribution<double> u(-3.1, 3.1), ut(0.05, 3.09);
  for (int n = 0; n < 300; ++n) {
    const LD phi = u(gen), theta = ut(gen), psi = u(gen);
    const M3L rl = rot(2, phi) * rot(1, theta) * rot(2, psi);
    const rigid::Matrix3<T> r = rl.cast<T>();
    const auto e = rigid::EulerZYZ<T>::from_matrix(r);
    const auto alt = e.alternative();
    // 1-based R_ij of the notes = r(i-1, j-1).
    const LD th = std::acos(LD(r(2, 2)));  // away from |R33| = 1, acos is well conditioned
    const double ld = double(std::sin(th));
    const double tol = 8 * eps<T>() * (1 + 1 / ld);
    EXPECT_NEAR(double(e[1]), double(th), tol);
    EXPECT_NEAR(angle_difference(double(e[0]), double(std::atan2(LD(r(1, 2)), LD(r(0, 2))))), 0.0,
                tol);
    EXPECT_NEAR(angle_difference(double(e[2]), double(std::atan2(LD(r(2, 1)), -LD(r(2, 0))))), 0.0,
                tol);
    EXPECT_NEAR(double(alt[1]), double(-th), tol);
    EXPECT_NEAR(angle_difference(double(alt[0]), double(std::atan2(-LD(r(1, 2)), -LD(r(0, 2))))),
                0.0, tol);
    EXPECT_NEAR(angle_difference(double(alt[2]), double(std::atan2(-LD(r(2, 1)), LD(r(2, 0))))),
                0.0, tol);
    EXPECT_LE(max_abs(e.matrix() - r), 6 * eps<T>());
    EXPECT_LE(max_abs(alt.matrix() - r), 6 * eps<T>());
    EXPECT_FALSE(e.is_gimbal_locked());
  }
}

// R33 = +1: R = Rz(phi + psi), only phi + psi is determined; R33 = -1: R = Rz(phi - psi) Ry(pi),
// only phi - psi is. The type returns (phi + psi, 0, 0) or (phi - psi, pi, 0), wrapped, and says
// it is locked; every other split of the sum (difference) is the same rotation.
TYPED_TEST(EulerTest, ZyzFamilyAtTheLock) {
  using T = TypeParam;
  using E = rigid::EulerZYZ<T>;
  std::mt19937 gen(15);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  for (int n = 0; n < 100; ++n) {
    const LD phi = LD(T(u(gen))), psi = LD(T(u(gen)));
    // Exact matrices: R33 = +1 and R33 = -1 (R13 = R23 = R31 = R32 = 0).
    const M3L up = rot(2, phi + psi);
    M3L down = rot(2, phi - psi);
    down.col(0) = -down.col(0);
    down.col(2) = -down.col(2);  // Rz(phi - psi) Ry(pi) = Rz(phi - psi) diag(-1, 1, -1)
    for (int s = 0; s < 2; ++s) {
      const M3L& rl = s == 0 ? up : down;
      const rigid::Matrix3<T> r = rl.cast<T>();
      const double free_angle = double(s == 0 ? phi + psi : phi - psi);
      const E from_r = E::from_matrix(r);
      const E from_q = E::from_so3(rigid::SO3<T>::from_matrix(r));
      for (const E& e : {from_r, from_q}) {
        EXPECT_TRUE(e.is_gimbal_locked()) << e;
        EXPECT_EQ(e[2], T(0)) << e;
        EXPECT_NEAR(double(e[1]), s == 0 ? 0.0 : double(kPi), 4 * eps<T>()) << e;
        EXPECT_NEAR(angle_difference(double(e[0]), free_angle), 0.0, 8 * eps<T>()) << e;
        EXPECT_LE(max_abs(e.matrix() - r), 6 * eps<T>());
      }
      // The family: any split of the free angle is the same rotation.
      for (LD split : {LD(-2.0), LD(0.3), LD(1.7)}) {
        const LD other = s == 0 ? LD(free_angle) - split : split - LD(free_angle);
        const E member(T(split), s == 0 ? T(0) : rigid::pi<T>(), T(other));
        EXPECT_LE(max_abs(member.matrix().template cast<LD>() - rl), 8 * eps<T>());
      }
    }
  }
}

// ----------------------------------------------------------------------------------------
// Gimbal lock: round trips, detection at the ulp level.
// ----------------------------------------------------------------------------------------

// Angles 1e-3 ... 1e-12 rad from each lock (both sides) and at it, random al and ga, for every
// sequence: angles -> rotation -> angles -> rotation reproduces the rotation (quaternion path
// 4 eps up to sign; matrix path 6 eps; a matrix made from the quaternion by SO3, whose entries
// carry absolute rounding, 8 eps). The middle angle keeps its lock distance to 4 eps (be = 2
// atan2(..) - pi/2 is rounded at the scale of pi: half an ulp of pi is 2 eps); cases farther than 2
// lock tolerances from the lock are regular, at the lock they are locked with ga = 0; everywhere ga
// = 0 exactly when is_gimbal_locked().
TYPED_TEST(EulerTest, RoundTripsNearTheLockAreAccurate) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    std::mt19937 gen(16);
    std::uniform_real_distribution<double> u(-3.1, 3.1);
    double worst_q = 0, worst_m = 0, worst_f = 0;
    int regular = 0, regular_near = 0, locked = 0;
    for (LD lock : lock_values<E>()) {
      for (int decade = 3; decade <= 13; ++decade) {
        const LD dist = decade == 13 ? LD(0) : std::pow(LD(10), -LD(decade));
        for (int side : {-1, 1}) {
          for (int n = 0; n < 20; ++n) {
            const E e(T(u(gen)), T(lock + side * dist), T(u(gen)));
            const auto q = e.to_quaternion();
            const E eq = E::from_quaternion(q);
            worst_q =
                std::max(worst_q, quaternion_distance(wxyz_ld(eq.to_quaternion()), wxyz_ld(q)));
            const rigid::Matrix3<T> m = e.matrix();
            const E em = E::from_matrix(m);
            worst_m = std::max(worst_m, max_abs(em.matrix() - m));
            const rigid::Matrix3<T> f = e.to_so3().matrix();
            const E ef = E::from_matrix(f);
            worst_f = std::max(worst_f, max_abs(ef.matrix() - f));
            const auto so3 = e.to_so3();
            const E es = E::from_so3(so3);
            worst_q = std::max(worst_q, quaternion_distance(wxyz_ld(es.to_quaternion()),
                                                            wxyz_ld(so3.quaternion())));
            const double d = double(e.lock_distance());
            const bool expect_regular = d > 2 * double(E::lock_tolerance());
            for (const E& back : {eq, em}) {
              EXPECT_NEAR(double(back.lock_distance()), d, 4 * eps<T>()) << e << " -> " << back;
              // The returned solution has ga = 0 exactly when it says it is locked.
              EXPECT_EQ(back.is_gimbal_locked(), back[2] == T(0)) << e << " -> " << back;
              if (expect_regular) {
                EXPECT_FALSE(back.is_gimbal_locked()) << e << " -> " << back;
                ++regular;
                if (decade <= 12) ++regular_near;
              }
            }
            if (decade == 13) {
              for (const E& back : {eq, em}) {
                EXPECT_TRUE(back.is_gimbal_locked()) << e << " -> " << back;
                EXPECT_EQ(back[2], T(0)) << e << " -> " << back;
                ++locked;
              }
            }
          }
        }
      }
    }
    EXPECT_LE(worst_q, 4 * eps<T>());
    EXPECT_LE(worst_m, 6 * eps<T>());
    EXPECT_LE(worst_f, 8 * eps<T>());
    // double: 1e-3 ... 1e-12 are all regular; float: 1e-3 ... 1e-5 (1e-7 is below float's ulp
    // of pi/2, 1e-6 is 8 eps).
    if (std::is_same_v<T, double>) {
      EXPECT_EQ(regular_near, 2 * 2 * 10 * 2 * 20);
    } else {
      EXPECT_GE(regular_near, 2 * 2 * 3 * 2 * 20);
    }
    EXPECT_EQ(locked, 2 * 2 * 2 * 20);
  });
}

// The lock is the ulp level only: in double, 1e-7 and 1e-10 from the lock are regular (SciPy
// would call them locked), 1e-16 is locked; in float 1e-5 is regular, the float nearest the lock
// is locked.
TYPED_TEST(EulerTest, LockIsDetectedAtTheUlpLevelOnly) {
  using T = TypeParam;
  const std::vector<LD> regular_distances =
      std::is_same_v<T, double> ? std::vector<LD>{1e-7L, 1e-10L, 1e-14L} : std::vector<LD>{1e-5L};
  const LD locked_distance = std::is_same_v<T, double> ? 1e-16L : 1e-8L;
  for_each_sequence<T>([&](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    for (LD lock : lock_values<E>()) {
      for (LD d : regular_distances) {
        const T be = T(lock <= 0 ? lock + d : lock - d);  // inside the principal range
        const E e(T(0.9), be, T(-2.0));
        for (const E& back : {E::from_quaternion(e.to_quaternion()), E::from_matrix(e.matrix())}) {
          EXPECT_FALSE(back.is_gimbal_locked()) << double(d) << ": " << back;
          // ga is kept (to the conditioning 16 eps / distance of the third angle).
          EXPECT_NEAR(double(back[2]), -2.0, 16 * eps<T>() / double(d))
              << double(d) << ": " << back;
          EXPECT_LE(quaternion_distance(wxyz_ld(back.to_quaternion()), wxyz_ld(e.to_quaternion())),
                    4 * eps<T>());
        }
      }
      const E e(T(0.9), T(lock <= 0 ? lock + locked_distance : lock - locked_distance), T(-2.0));
      for (const E& back : {E::from_quaternion(e.to_quaternion()), E::from_matrix(e.matrix())}) {
        EXPECT_TRUE(back.is_gimbal_locked()) << back;
        EXPECT_EQ(back[2], T(0)) << back;
        // al carries the whole free angle: the rotation is reproduced.
        EXPECT_LE(quaternion_distance(wxyz_ld(back.to_quaternion()), wxyz_ld(e.to_quaternion())),
                  4 * eps<T>());
      }
    }
  });
  EXPECT_DOUBLE_EQ(double(rigid::EulerZXY<T>::lock_tolerance()), 4 * eps<T>());
}

// ----------------------------------------------------------------------------------------
// The second solution and the principal ranges.
// ----------------------------------------------------------------------------------------

TYPED_TEST(EulerTest, AlternativeIsTheOtherSolution) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    std::mt19937_64 gen(17);
    const double p = double(rigid::pi<T>());
    for (int n = 0; n < 300; ++n) {
      const auto r = rigid::SO3<T>::random(gen);
      const E e = E::from_so3(r);
      if (e.lock_distance() < T(1e-2)) continue;
      const E alt = e.alternative();
      EXPECT_LE(quaternion_distance(wxyz_ld(alt.to_quaternion()), wxyz_ld(r.quaternion())),
                4 * eps<T>());
      // Expected from the formulas, computed independently in long double.
      const LD b = E::is_proper ? -LD(e[1]) : kPi - LD(e[1]);
      const LD expect[3] = {LD(e[0]) + kPi, b, LD(e[2]) + kPi};
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(angle_difference(double(alt[k]), double(expect[k])), 0.0, 4 * eps<T>());
        EXPECT_GT(double(alt[k]), -p);
        EXPECT_LE(double(alt[k]), p);
      }
      // Outside the principal range of be: it is the other solution, not the same one.
      if (E::is_proper) {
        EXPECT_LT(double(alt[1]), 0.0);
      } else {
        EXPECT_GT(std::abs(double(alt[1])), p / 2);
      }
      const E twice = alt.alternative();
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(angle_difference(double(twice[k]), double(e[k])), 0.0, 8 * eps<T>());
    }
  });
}

// from_matrix and from_quaternion agree (regular rotations; 8 eps (1 + 1/lock_distance)).
TYPED_TEST(EulerTest, MatrixAndQuaternionPathsAgree) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    std::mt19937_64 gen(18);
    for (int n = 0; n < 500; ++n) {
      const auto r = rigid::SO3<T>::random(gen);
      const E a = E::from_so3(r);
      const E b = E::from_matrix(r.matrix());
      const double tol = 8 * eps<T>() * (1 + 1 / double(a.lock_distance()));
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(angle_difference(double(a[k]), double(b[k])), 0.0, tol) << a << " " << b;
      // Eigen's quaternion type gives the same angles.
      EXPECT_EQ(E::from_quaternion(r.quaternion().to_eigen()).angles(), a.angles());
    }
  });
}

// A quaternion of any non-zero finite norm, and its negative, give the same angles.
TYPED_TEST(EulerTest, QuaternionScaleAndSignDoNotMatter) {
  using T = TypeParam;
  using E = rigid::EulerZXY<T>;
  const auto q = rigid::Quaternion<T>::from_wxyz(T(0.5), T(-0.1), T(0.7), T(0.4)).normalized();
  const E e = E::from_quaternion(q);
  const T big = std::is_same_v<T, double> ? T(1e300) : T(1e30);
  const T tiny = std::is_same_v<T, double> ? T(1e-300) : T(1e-30);
  for (T s : {T(-1), T(3), big, tiny, T(-tiny)}) {
    const E f = E::from_quaternion(q * s);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(double(f[k]), double(e[k]), 4 * eps<T>()) << s;
  }
}

// ----------------------------------------------------------------------------------------
// Angle-rate kinematics.
// ----------------------------------------------------------------------------------------

/// Rdot of R(a + t rates) at t = 0 by the 4th-order central difference in long double
/// (h = 1e-4: truncation ~h^4 |R^(5)|/30 < 1e-17, rounding ~1e-19/h = 1e-15).
template <class E>
M3L rdot_ld(const V3L& a, const V3L& rates) {
  const LD h = 1e-4L;
  auto r = [&](LD t) {
    const V3L x = a + t * rates;
    return reference_matrix<E>(x[0], x[1], x[2]);
  };
  return (8 * (r(h) - r(-h)) - (r(2 * h) - r(-2 * h))) / (12 * h);
}

// w_b = vee(R^T Rdot) and w_s = vee(Rdot R^T) of the long-double reference rotation, by
// finite differences, against E_b rates and E_s rates (16 eps |rates| + 4e-15 for the
// difference quotient); E_s = R E_b; det E = +-lock_distance.
TYPED_TEST(EulerTest, RateMatricesMatchFiniteDifferences) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    std::mt19937 gen(19);
    std::uniform_real_distribution<double> u(-3.1, 3.1), ur(-2.0, 2.0);
    for (int n = 0; n < 100; ++n) {
      const E e(T(u(gen)), T(u(gen)), T(u(gen)));
      const rigid::Vector3<T> rates(T(ur(gen)), T(ur(gen)), T(ur(gen)));
      const V3L a = e.angles().template cast<LD>();
      const V3L rl = rates.template cast<LD>();
      const M3L r = reference_matrix<E>(a[0], a[1], a[2]);
      const M3L rd = rdot_ld<E>(a, rl);
      const V3L wb = vee_ld(r.transpose() * rd);
      const V3L ws = vee_ld(rd * r.transpose());
      const double tol = 16 * eps<T>() * double(rl.norm()) + 4e-15;
      ASSERT_LE(max_abs(e.body_angular_velocity(rates).template cast<LD>() - wb), tol) << e;
      ASSERT_LE(max_abs(e.spatial_angular_velocity(rates).template cast<LD>() - ws), tol) << e;
      ASSERT_LE(max_abs((e.body_rate_matrix() * rates).template cast<LD>() - wb), tol) << e;
      ASSERT_LE(max_abs((e.spatial_rate_matrix() * rates).template cast<LD>() - ws), tol) << e;
      EXPECT_LE(max_abs((r * e.body_rate_matrix().template cast<LD>()) -
                        e.spatial_rate_matrix().template cast<LD>()),
                8 * eps<T>());
      EXPECT_NEAR(std::abs(double(e.body_rate_matrix().template cast<LD>().determinant())),
                  double(lock_distance_ld<E>(a[1])), 8 * eps<T>());
      EXPECT_NEAR(std::abs(double(e.spatial_rate_matrix().template cast<LD>().determinant())),
                  double(lock_distance_ld<E>(a[1])), 8 * eps<T>());
    }
  });
}

// The closed-form inverses: E^-1 (E rates) = rates, to 32 eps / lock_distance (|E^-1| grows
// as 1/lock_distance); regular angles only.
TYPED_TEST(EulerTest, AngleRatesInvertTheRateMaps) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    std::mt19937 gen(20);
    std::uniform_real_distribution<double> u(-3.1, 3.1), ur(-2.0, 2.0);
    for (int n = 0; n < 200; ++n) {
      const E e(T(u(gen)), T(u(gen)), T(u(gen)));
      if (e.lock_distance() < T(1e-3)) continue;
      const rigid::Vector3<T> rates(T(ur(gen)), T(ur(gen)), T(ur(gen)));
      const double tol = 32 * eps<T>() * double(rates.norm()) / double(e.lock_distance());
      EXPECT_LE(max_abs(e.angle_rates_from_body(e.body_angular_velocity(rates)) - rates), tol);
      EXPECT_LE(max_abs(e.angle_rates_from_spatial(e.spatial_angular_velocity(rates)) - rates),
                tol);
    }
  });
}

// w_dot = E a_ddot + E_dot a_dot against the time derivative of w(t) along
// a(t) = a + t a_dot + t^2/2 a_ddot (4th-order difference in long double, the angular velocity
// checked above); and the inverse maps.
TYPED_TEST(EulerTest, AngularAccelerationMatchesFiniteDifferences) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    using EL = rigid::Euler<LD, E::axis0, E::axis1, E::axis2>;
    SCOPED_TRACE(E::name());
    std::mt19937 gen(21);
    std::uniform_real_distribution<double> u(-3.1, 3.1), ur(-2.0, 2.0);
    for (int n = 0; n < 100; ++n) {
      const E e(T(u(gen)), T(u(gen)), T(u(gen)));
      if (e.lock_distance() < T(1e-2)) continue;
      const rigid::Vector3<T> rates(T(ur(gen)), T(ur(gen)), T(ur(gen)));
      const rigid::Vector3<T> acc(T(ur(gen)), T(ur(gen)), T(ur(gen)));
      const V3L a = e.angles().template cast<LD>(), ad = rates.template cast<LD>(),
                add = acc.template cast<LD>();
      const LD h = 1e-4L;
      auto w = [&](LD t, bool body) -> V3L {
        const EL el(V3L(a + t * ad + t * t / 2 * add));
        const V3L rt = ad + t * add;
        return body ? el.body_angular_velocity(rt) : el.spatial_angular_velocity(rt);
      };
      for (bool body : {true, false}) {
        const V3L wd =
            (8 * (w(h, body) - w(-h, body)) - (w(2 * h, body) - w(-2 * h, body))) / (12 * h);
        const rigid::Vector3<T> got = body ? e.body_angular_acceleration(rates, acc)
                                           : e.spatial_angular_acceleration(rates, acc);
        const double scale = double(ad.squaredNorm() + add.norm());
        ASSERT_LE(max_abs(got.template cast<LD>() - wd), 32 * eps<T>() * scale + 4e-15)
            << e << (body ? " body" : " spatial");
        const rigid::Vector3<T> back = body ? e.angle_accelerations_from_body(rates, got)
                                            : e.angle_accelerations_from_spatial(rates, got);
        EXPECT_LE(max_abs(back - acc), 64 * eps<T>() * scale / double(e.lock_distance()));
      }
    }
  });
}

// At the lock the rate matrices are singular: the inverses throw std::domain_error naming the
// sequence, the middle angle and the tolerance; a caller's tolerance widens the test.
TYPED_TEST(EulerTest, SingularRateMatrixThrowsDomainError) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    const rigid::Vector3<T> w(T(0.1), T(0.2), T(0.3));
    for (LD lock : lock_values<E>()) {
      const E at(T(0.4), T(lock), T(0.0));
      EXPECT_TRUE(at.is_gimbal_locked());
      EXPECT_LE(std::abs(double(at.body_rate_matrix().template cast<LD>().determinant())),
                4 * eps<T>());
      try {
        (void)at.angle_rates_from_body(w);
        ADD_FAILURE() << "no domain_error at " << at;
      } catch (const std::domain_error& ex) {
        const std::string msg = ex.what();
        EXPECT_NE(msg.find(std::string("Euler") + E::name()), std::string::npos) << msg;
        EXPECT_NE(msg.find("angle_rates_from_body"), std::string::npos) << msg;
        EXPECT_NE(msg.find("middle angle"), std::string::npos) << msg;
        EXPECT_NE(msg.find(std::string("(about ") + char('x' + E::axis1) + ")"), std::string::npos)
            << msg;
        EXPECT_NE(msg.find("tolerance"), std::string::npos) << msg;
      }
      EXPECT_THROW((void)at.angle_rates_from_spatial(w), std::domain_error);
      EXPECT_THROW((void)at.angle_accelerations_from_body(w, w), std::domain_error);
      EXPECT_THROW((void)at.angle_accelerations_from_spatial(w, w), std::domain_error);
      // 1e-3 from the lock: regular by default, singular within a caller's 1e-2.
      const E near(T(0.4), T(lock == 0 ? LD(1e-3) : lock - LD(1e-3)), T(0.5));
      EXPECT_FALSE(near.is_gimbal_locked());
      EXPECT_TRUE(near.is_gimbal_locked(T(1e-2)));
      EXPECT_NO_THROW((void)near.angle_rates_from_body(w));
      EXPECT_NO_THROW((void)near.angle_rates_from_spatial(w));
      EXPECT_THROW((void)near.angle_rates_from_body(w, T(1e-2)), std::domain_error);
      EXPECT_THROW((void)near.angle_rates_from_spatial(w, T(1e-2)), std::domain_error);
    }
  });
  // Z-X-Y names roll, singular at roll = +-pi/2 as the notes say.
  const auto e = rigid::EulerZXY<T>::from_roll_pitch_yaw(rigid::pi<T>() / 2, T(0.3), T(0.2));
  try {
    (void)e.rpy_rates_from_body(rigid::Vector3<T>(T(1), T(0), T(0)));
    ADD_FAILURE() << "no domain_error";
  } catch (const std::domain_error& ex) {
    EXPECT_NE(std::string(ex.what()).find("roll (about x)"), std::string::npos) << ex.what();
  }
}

// ----------------------------------------------------------------------------------------
// Bad input.
// ----------------------------------------------------------------------------------------

TYPED_TEST(EulerTest, NonFiniteOrInvalidInputThrowsInvalidArgument) {
  using T = TypeParam;
  using E = rigid::EulerZXY<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  EXPECT_THROW(E(nan, T(0), T(0)), std::invalid_argument);
  EXPECT_THROW(E(T(0), inf, T(0)), std::invalid_argument);
  EXPECT_THROW(E(T(0), T(0), -inf), std::invalid_argument);
  EXPECT_THROW(E(rigid::Vector3<T>(T(0), nan, T(0))), std::invalid_argument);
  EXPECT_THROW(E::from_roll_pitch_yaw(T(0), T(0), nan), std::invalid_argument);
  EXPECT_THROW(E::from_extrinsic(inf, T(0), T(0)), std::invalid_argument);
  EXPECT_THROW(rigid::EulerZYZ<T>(T(0), nan, T(1)), std::invalid_argument);

  const rigid::Matrix3<T> good = E(T(0.3), T(0.2), T(0.1)).matrix();
  for (int k = 0; k < 9; ++k) {
    for (T bad : {nan, inf, T(-inf)}) {
      rigid::Matrix3<T> m = good;
      m(k / 3, k % 3) = bad;
      EXPECT_THROW(E::from_matrix(m), std::invalid_argument);
    }
  }
  EXPECT_THROW(E::from_matrix(rigid::Matrix3<T>(T(1.01) * good)), std::invalid_argument);
  EXPECT_THROW(E::from_matrix(rigid::Matrix3<T>(-good)), std::invalid_argument);  // reflection
  EXPECT_THROW(E::from_matrix(rigid::Matrix3<T>::Zero()), std::invalid_argument);
  try {
    (void)E::from_matrix(rigid::Matrix3<T>(-good));
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("EulerZXY::from_matrix"), std::string::npos);
    EXPECT_NE(std::string(ex.what()).find("det R"), std::string::npos);
  }
  EXPECT_NO_THROW(E::from_matrix(good));

  using Q = rigid::Quaternion<T>;
  EXPECT_THROW(E::from_quaternion(Q::from_wxyz(T(0), T(0), T(0), T(0))), std::invalid_argument);
  EXPECT_THROW(E::from_quaternion(Q::from_wxyz(nan, T(0), T(0), T(0))), std::invalid_argument);
  EXPECT_THROW(E::from_quaternion(Q::from_wxyz(T(1), T(0), inf, T(0))), std::invalid_argument);
  EXPECT_THROW(E::from_quaternion(Q::from_wxyz(T(1), T(0), T(0), -inf)), std::invalid_argument);
}

TYPED_TEST(EulerTest, TryFactoriesAgreeWithTheThrowingOnes) {
  using T = TypeParam;
  for_each_sequence<T>([](auto tag) {
    using E = decltype(tag);
    using Q = rigid::Quaternion<T>;
    using M3 = rigid::Matrix3<T>;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const M3 good = E(T(0.3), T(1.2), T(-0.4)).matrix();
    M3 with_nan = good;
    with_nan(1, 1) = nan;
    for (const M3& m : {good, M3(-good), M3(T(1.01) * good), with_nan}) {
      bool threw = false;
      rigid::Vector3<T> thrown = rigid::Vector3<T>::Zero();
      try {
        thrown = E::from_matrix(m).angles();
      } catch (const std::invalid_argument&) {
        threw = true;
      }
      const auto tried = E::try_from_matrix(m);
      ASSERT_EQ(tried.has_value(), !threw) << E::name() << "\n" << m;
      if (tried) {
        EXPECT_EQ(tried->angles(), thrown) << E::name();
      }
    }
    EXPECT_TRUE(E::try_from_matrix(good).has_value()) << E::name();
    EXPECT_FALSE(E::try_from_matrix(M3(-good)).has_value()) << E::name();
    const Q q = rigid::SO3<T>::from_matrix(good).quaternion();
    const T big = std::numeric_limits<T>::max() / 2;
    for (const Q& p : {q, Q(q * T(1e20)), Q::from_wxyz(0, big, big, 0), Q::from_wxyz(0, 0, 0, 0),
                       Q::from_wxyz(0, nan, 0, 0)}) {
      bool threw = false;
      rigid::Vector3<T> thrown = rigid::Vector3<T>::Zero();
      try {
        thrown = E::from_quaternion(p).angles();
      } catch (const std::invalid_argument&) {
        threw = true;
      }
      const auto tried = E::try_from_quaternion(p);
      ASSERT_EQ(tried.has_value(), !threw) << E::name() << " " << p;
      if (tried) {
        EXPECT_EQ(tried->angles(), thrown) << E::name();
      }
    }
    EXPECT_TRUE(E::try_from_quaternion(q).has_value()) << E::name();
    EXPECT_FALSE(E::try_from_quaternion(Q::from_wxyz(0, 0, 0, 0)).has_value()) << E::name();
    // Finite components whose norm overflows (sqrt(2) max) are the rotation of (0, 1, 1, 0),
    // the half turn about (x + y)/sqrt(2). Compared through the matrices (some sequences are
    // locked here, where the angles are not unique): both reproduce the rotation to a few ulp,
    // 16 eps relative in the Frobenius norm leaves room for the two roundings of each.
    const T mx = std::numeric_limits<T>::max();
    const auto huge = E::try_from_quaternion(Q::from_wxyz(0, mx, mx, 0));
    const T h = std::sqrt(T(0.5));
    const E unit = E::from_quaternion(Q::from_wxyz(0, h, h, 0));
    ASSERT_TRUE(huge.has_value()) << E::name();
    EXPECT_TRUE(huge->matrix().isApprox(unit.matrix(), T(16 * eps<T>()))) << E::name();
  });
}

// ----------------------------------------------------------------------------------------
// Names, printing, cast.
// ----------------------------------------------------------------------------------------

// ---------------------------------------------------------------------------------------------
// Jacobians: to_so3's E_b and from_so3's E_b^-1, for all 12 sequences, against long double
// central differences in the tangent space of SO3 (right perturbations R exp(d), differences
// log(R0^-1 R)).
// ---------------------------------------------------------------------------------------------

/// Central-difference step: h = 1e-7 balances truncation h^2 |f'''|/6 < 1e-14 |f'''| and
/// rounding eps_ld |f|/h ~ 1.1e-12 |f|: with |f'''|, |f| at most ~10 on these functions, below
/// 2e-11 relative to Jacobians of norm >= 1.
const LD kJacobianStep = 1e-7L;

/// Tolerance of an analytic Jacobian in T against the reference (relative Frobenius error):
/// a few products of quantities correct to a few ulp, so <= ~20 eps of T; 64 eps leaves 3x
/// headroom. Plus 2e-11 for the reference (see kJacobianStep).
template <class T>
LD jacobian_tolerance() {
  return 64 * LD(eps<T>()) + LD(2e-11);
}

TYPED_TEST(EulerTest, JacobiansAgainstCentralDifferences) {
  using T = TypeParam;
  // |E_b^-1| <= 1/lock_distance <= 1/cos(1.3) = 3.7 here: 4x the base tolerance.
  const LD tol = 4 * jacobian_tolerance<T>();
  for_each_sequence<T>([&](auto tag) {
    using E = decltype(tag);
    using EL = rigid::Euler<LD, E::axis0, E::axis1, E::axis2>;
    using SO3L = rigid::SO3<LD>;
    using V3L3 = rigid::Vector3<LD>;
    SCOPED_TRACE(E::name());
    auto g = rigid_test::make_rng(605);
    // Principal angles away from the wrap at +-pi and from the lock.
    std::uniform_real_distribution<double> outer(-2.8, 2.8);
    std::uniform_real_distribution<double> mid =
        E::is_proper ? std::uniform_real_distribution<double>(0.27, 2.87)
                     : std::uniform_real_distribution<double>(-1.3, 1.3);
    for (int n = 0; n < 10; ++n) {
      const E e(T(outer(g)), T(mid(g)), T(outer(g)));
      rigid::Matrix3<T> Jto, Jfrom;
      const rigid::SO3<T> R = e.to_so3(Jto);
      const EL eL(V3L3(e.angles().template cast<LD>()));
      const SO3L R0 = eL.to_so3();
      const M3L ref_to = rigid_test::numeric_jacobian<3, 3>(
          [&](const V3L3& da) {
            return V3L3((R0.inverse() * EL(V3L3(eL.angles() + da)).to_so3()).log());
          },
          V3L3(V3L3::Zero()), kJacobianStep);
      EXPECT_LE(rigid_test::rel_err(Jto, ref_to), tol);

      const E back = E::from_so3(R, Jfrom);
      EXPECT_LE(rigid_test::max_abs_diff(back.angles(), e.angles()), 64 * LD(eps<T>()));
      const SO3L RL = R.template cast<LD>();
      const M3L ref_from = rigid_test::numeric_jacobian<3, 3>(
          [&](const V3L3& d) { return V3L3(EL::from_so3(SO3L(RL * SO3L::exp(d))).angles()); },
          V3L3(V3L3::Zero()), kJacobianStep);
      EXPECT_LE(rigid_test::rel_err(Jfrom, ref_from), tol);
      EXPECT_LE(rigid_test::max_abs_diff(Jfrom * Jto, rigid::Matrix3<T>::Identity()),
                64 * LD(eps<T>()));
      // The same matrix as the rate inversion.
      for (int c = 0; c < 3; ++c) {
        EXPECT_LE(rigid_test::max_abs_diff(
                      back.body_rate_matrix_inverse().col(c),
                      back.angle_rates_from_body(rigid::Vector3<T>(rigid::Vector3<T>::Unit(c)))),
                  8 * LD(eps<T>()));
      }
    }
  });
}

TYPED_TEST(EulerTest, JacobiansAtAndNearGimbalLock) {
  using T = TypeParam;
  for_each_sequence<T>([&](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    const T lock = E::is_proper ? T(0) : rigid::pi<T>() / T(2);
    const rigid::SO3<T> R = E(T(0.4), lock, T(-0.7)).to_so3();
    ASSERT_TRUE(E::from_so3(R).is_gimbal_locked());
    rigid::Matrix3<T> J = rigid::Matrix3<T>::Zero();
    // The Jacobian does not exist at the lock: a domain_error naming the sequence and the
    // call, and J untouched; without a Jacobian the conversion succeeds.
    rigid_test::expect_throws_with<std::domain_error>(
        [&] { E::from_so3(R, J); }, std::string("rigid::Euler") + E::name() + "::from_so3");
    EXPECT_EQ(J, rigid::Matrix3<T>::Zero());
    EXPECT_NO_THROW(E::from_so3(R, nullptr));
    rigid::Matrix3<T> Jto;
    E::from_so3(R).to_so3(Jto);  // angles -> SO3 exists everywhere (rank 2 here)
    EXPECT_TRUE(Jto.allFinite());

    // 1e-3 from the lock: finite, about 1/1e-3 in size, and the inverse of E_b; the product's
    // error grows with |E_b^-1| ~ 1e3.
    const T off = E::is_proper ? T(1e-3) : T(lock - T(1e-3));
    const E near(T(0.4), off, T(-0.7));
    const rigid::SO3<T> Rn = near.to_so3(Jto);
    const E back = E::from_so3(Rn, J);
    ASSERT_FALSE(back.is_gimbal_locked());
    EXPECT_TRUE(J.allFinite());
    EXPECT_LE(rigid_test::max_abs_diff(J * back.body_rate_matrix(), rigid::Matrix3<T>::Identity()),
              LD(64e3) * LD(eps<T>()));
  });
}

TEST(EulerMisc, NamesPrintingAndCast) {
  EXPECT_STREQ(rigid::EulerXYZd::name(), "XYZ");
  EXPECT_STREQ(rigid::EulerXZYd::name(), "XZY");
  EXPECT_STREQ(rigid::EulerYXZd::name(), "YXZ");
  EXPECT_STREQ(rigid::EulerYZXd::name(), "YZX");
  EXPECT_STREQ(rigid::EulerZXYd::name(), "ZXY");
  EXPECT_STREQ(rigid::EulerZYXd::name(), "ZYX");
  EXPECT_STREQ(rigid::EulerXYXd::name(), "XYX");
  EXPECT_STREQ(rigid::EulerXZXd::name(), "XZX");
  EXPECT_STREQ(rigid::EulerYXYd::name(), "YXY");
  EXPECT_STREQ(rigid::EulerYZYd::name(), "YZY");
  EXPECT_STREQ(rigid::EulerZXZd::name(), "ZXZ");
  EXPECT_STREQ(rigid::EulerZYZd::name(), "ZYZ");
  EXPECT_STREQ(rigid::EulerZYZd::extrinsic_name(), "zyz");
  EXPECT_TRUE(rigid::EulerZYZd::is_proper);
  EXPECT_FALSE(rigid::EulerZXYd::is_proper);
  static_assert(std::is_same_v<rigid::Euler<double, rigid::axis::z, rigid::axis::x, rigid::axis::y>,
                               rigid::EulerZXYd>);
  std::ostringstream os;
  os << rigid::EulerZXYd(0.5, -0.25, 1);
  EXPECT_EQ(os.str(), "EulerZXY(al: 0.5, be: -0.25, ga: 1)");
  const rigid::EulerZXYd d;
  EXPECT_EQ(d.angles(), Eigen::Vector3d::Zero());
  EXPECT_EQ(d.matrix(), Eigen::Matrix3d::Identity());
  const rigid::EulerZXYf f = rigid::EulerZXYd(0.5, -0.25, 1).cast<float>();
  EXPECT_EQ(f.angles(), Eigen::Vector3f(0.5f, -0.25f, 1.0f));
}

// ----------------------------------------------------------------------------------------
// The three-at-once kernels of rigid/detail/simd/trig.hpp.
// ----------------------------------------------------------------------------------------

/// |v - ref| in units of the ulp of ref rounded to T.
template <class T>
double ulps(T v, LD ref) {
  const T r = T(ref);
  if (r == T(0)) return v == T(0) ? 0.0 : 1e30;
  const T up = std::nextafter(std::abs(r), std::numeric_limits<T>::infinity()) - std::abs(r);
  return double(std::abs(LD(v) - ref) / LD(up));
}

// sin and cos within 1 ulp (double: fdlibm kernels, measured 0.83; float: the double result
// rounded) on |x| < 1e5, and the std fallback beyond.
TYPED_TEST(EulerTest, Trig3SinCosAreAccurate) {
  using T = TypeParam;
  std::mt19937_64 gen(22);
  double worst = 0;
  for (double range : {0.8, 4.0, 100.0, 9e4, 1e7}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int n = 0; n < 20000; ++n) {
      const T x[3] = {T(u(gen)), T(u(gen)), T(u(gen))};
      T s[3], c[3];
      rigid::detail::sincos3(x, s, c);
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, ulps(s[k], std::sin(LD(x[k]))));
        worst = std::max(worst, ulps(c[k], std::cos(LD(x[k]))));
      }
    }
  }
  EXPECT_LE(worst, 1.0);
  const T x[3] = {T(0), T(-0.0), rigid::pi<T>()};
  T s[3], c[3];
  rigid::detail::sincos3(x, s, c);
  EXPECT_EQ(s[0], T(0));
  EXPECT_EQ(c[0], T(1));
  EXPECT_TRUE(std::signbit(s[1]));
  EXPECT_EQ(c[2], T(-1));
  EXPECT_LE(ulps(s[2], std::sin(LD(rigid::pi<T>()))), 1.0);  // relative accuracy near zeros
}

// atan2 within 2 ulp (double measured 1.52; float 0.5) over ratios 1e-30 ... 1e30 and the
// signs of zero as std::atan2.
TYPED_TEST(EulerTest, Trig3Atan2IsAccurate) {
  using T = TypeParam;
  std::mt19937_64 gen(23);
  std::uniform_real_distribution<double> u(-1, 1), e(-30, 30);
  double worst = 0;
  for (int n = 0; n < 60000; ++n) {
    T y[3], x[3], r[3];
    for (int k = 0; k < 3; ++k) {
      const int mode = (n + k) % 3;
      const double s = std::pow(10.0, e(gen));
      y[k] = T(mode == 1 ? u(gen) * s : u(gen));
      x[k] = T(mode == 2 ? u(gen) * s : u(gen));
    }
    rigid::detail::atan2_3(y, x, r);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, ulps(r[k], std::atan2(LD(y[k]), LD(x[k]))));
  }
  EXPECT_LE(worst, 2.0);
  const T zs[][2] = {{T(0), T(0)},  {T(-0.0), T(0)},  {T(0), T(-0.0)}, {T(-0.0), T(-0.0)},
                     {T(1), T(0)},  {T(-1), T(-0.0)}, {T(0), T(-1)},   {T(-0.0), T(-1)},
                     {T(1), T(-1)}, {T(-1), T(1)}};
  for (const auto& z : zs) {
    const T y[3] = {z[0], T(1), T(1)}, x[3] = {z[1], T(1), T(1)};
    T r[3];
    rigid::detail::atan2_3(y, x, r);
    const T ref = std::atan2(z[0], z[1]);
    EXPECT_EQ(r[0], ref) << z[0] << ", " << z[1];
    EXPECT_EQ(std::signbit(r[0]), std::signbit(ref)) << z[0] << ", " << z[1];
  }
}

// Small angles through the quaternion path keep their relative precision: all three angles of
// one magnitude m (m times +-[1, 2)), the quaternion of the angles (long double) rounded to T;
// each returned angle within a few ulp of itself. Proper sequences at the lock (tiny be)
// return al + ga and ga = 0. The rounding of the input quaternion moves the angles by about
// 1 ulp, the extraction by about 2.
TYPED_TEST(EulerTest, SmallAnglesKeepTheirRelativePrecisionThroughTheQuaternion) {
  using T = TypeParam;
  const std::vector<double> mags =
      std::is_same_v<T, float> ? std::vector<double>{1e-36, 1e-20, 1e-12, 2e-10, 1e-6, 1e-4}
                               : std::vector<double>{1e-300, 1e-20, 1e-12, 2e-10, 1e-6, 1e-4};
  for_each_sequence<T>([&mags](auto tag) {
    using E = decltype(tag);
    SCOPED_TRACE(E::name());
    std::mt19937 gen(29);
    std::uniform_real_distribution<double> u(1.0, 2.0);
    const LD tol = LD(8) * LD(std::numeric_limits<T>::epsilon());
    auto rel = [](LD y, LD r) { return std::abs(y - r) / std::abs(r); };
    for (const double m : mags) {
      for (int n = 0; n < 20; ++n) {
        LD a[3];
        for (LD& x : a) x = LD(m) * LD(u(gen)) * (u(gen) < 1.5 ? -1 : 1);
        if (E::is_proper) a[1] = std::abs(a[1]);  // the principal be of a proper sequence
        const V4L r = reference_quaternion<E>(a[0], a[1], a[2]);
        const auto q = rigid::Quaternion<T>::from_wxyz(T(r[0]), T(r[1]), T(r[2]), T(r[3]));
        for (const E& e : {E::from_quaternion(q), E::from_so3(rigid::SO3<T>::from_quaternion(q))}) {
          EXPECT_LE(rel(e[1], a[1]), tol) << "m = " << m << ": " << e;
          if (E::is_proper && e.is_gimbal_locked()) {
            EXPECT_LE(rel(e[0], a[0] + a[2]), tol) << "m = " << m << ": " << e;
            EXPECT_EQ(e[2], T(0));
          } else {
            EXPECT_LE(rel(e[0], a[0]), tol) << "m = " << m << ": " << e;
            EXPECT_LE(rel(e[2], a[2]), tol) << "m = " << m << ": " << e;
          }
        }
      }
    }
  });
}

// Extrinsic (lower-case) sequences against SciPy 1.10 at and near gimbal lock
// (tests/data/euler_scipy_extrinsic.csv, made by tests/data/make_scipy_vectors.py): at the lock
// SciPy zeroes the last angle of the sequence as written and to_extrinsic() must too. From
// SciPy's matrix, its quaternion and its input angles. Tolerances: 16 eps for the rebuilt
// rotation, the middle angle at the lock and the free angle there; near it the outer angles are
// determined to eps / lock_distance only (both libraries round the same rotation differently), so
// 16 eps / lock_distance there.
TEST(EulerScipy, ExtrinsicSequencesMatchScipyAtAndNearTheLock) {
  const auto csv =
      rigid_test::read_csv(std::string(RIGID_TEST_DATA_DIR) + "/euler_scipy_extrinsic.csv");
  int rows = 0, locked_rows = 0;
  const double eps = std::numeric_limits<double>::epsilon();
  for (const auto& row : csv) {
    const std::string& seq = row.key;
    const auto& v = row.values;
    ASSERT_EQ(v.size(), 20u) << seq;
    const bool at_lock = v[19] != 0;
    const rigid::Vector3<double> p(v[16], v[17], v[18]);
    Eigen::Matrix3d m;
    m << v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11];
    const auto q = rigid::Quaterniond::from_wxyz(v[12], v[13], v[14], v[15]);
    bool matched = false;
    for_each_sequence<double>([&](auto tag) {
      using E = decltype(tag);
      if (seq != E::extrinsic_name()) return;
      matched = true;
      SCOPED_TRACE(seq + " (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " +
                   std::to_string(v[2]) + ")");
      const E from_inputs = E::from_extrinsic(v[0], v[1], v[2]);
      for (const E& e :
           {E::from_matrix(m), E::from_quaternion(q), E::from_so3(from_inputs.to_so3())}) {
        const rigid::Vector3<double> x = e.to_extrinsic();
        EXPECT_EQ(e.is_gimbal_locked(), at_lock) << e;
        // SciPy 1.10's middle angle near the lock is only good to ~sqrt(eps) (2.1e-8 measured):
        // ours within that of SciPy's, and at the lock within 16 eps of the input angle.
        EXPECT_NEAR(x[1], p[1], 4 * std::sqrt(eps));
        if (at_lock) {
          EXPECT_NEAR(x[1], v[1], 16 * eps);
        }
        // The extrinsic angles reproduce the rotation.
        const auto back = E::from_extrinsic(x[0], x[1], x[2]).to_so3();
        EXPECT_LE(max_abs(back.matrix() - from_inputs.matrix()), 16 * eps);
        if (at_lock) {
          EXPECT_EQ(p[2], 0.0);
          EXPECT_EQ(x[2], 0.0);
          EXPECT_NEAR(angle_difference(x[0], p[0]), 0.0, 16 * eps);
        } else {
          const double tol = 16 * eps / double(e.lock_distance());
          EXPECT_NEAR(angle_difference(x[0], p[0]), 0.0, tol);
          EXPECT_NEAR(angle_difference(x[2], p[2]), 0.0, tol);
        }
      }
    });
    EXPECT_TRUE(matched) << seq;
    ++rows;
    locked_rows += at_lock;
  }
  EXPECT_EQ(rows, 204);
  EXPECT_EQ(locked_rows, 96);
}

}  // namespace
