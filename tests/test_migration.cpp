// The conversions of the migration guides (docs/from-eigen.md, from-sophus.md, from-manif.md,
// from-gtsam.md, from-scipy.md): where a peer library's convention differs from rigid's, the
// conversion the guide gives reproduces the peer's own value.
//
// Expected values come from the peers: Eigen's own calls (Eigen is rigid's dependency, so they
// run here), the formulas and figures of Sophus's, manif's and GTSAM's sources and unit tests
// (cited at each test, by repository, file and commit), and SciPy 1.10 through
// tests/data/migration_scipy.csv, written by tests/data/make_migration_scipy.py.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rigid/rigid.hpp"
#include "test_util.hpp"

namespace {

using rigid::SE3d;
using rigid::SO3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

constexpr double kEps = std::numeric_limits<double>::epsilon();
const double kPi = rigid::pi<double>();

/// a - b wrapped into (-pi, pi].
double angle_difference(double a, double b) { return std::remainder(a - b, 2 * kPi); }

/// Swaps the 3-vector halves: GTSAM's Pose3 tangent (w, v) to rigid's (v, w) and back.
Vector6d swap_halves(const Vector6d& xi) {
  Vector6d out;
  out << xi.tail<3>(), xi.head<3>();
  return out;
}

/// A 6x6 Jacobian between (v, w) tangents as one between (w, v) tangents: P J P with
/// P = [[0, I], [I, 0]] (P is its own inverse).
Matrix6d swap_blocks(const Matrix6d& j) {
  Matrix6d out;
  out << j.bottomRightCorner<3, 3>(), j.bottomLeftCorner<3, 3>(), j.topRightCorner<3, 3>(),
      j.topLeftCorner<3, 3>();
  return out;
}

// ---------------------------------------------------------------------------------------------
// Eigen
// ---------------------------------------------------------------------------------------------

// Eigen's Quaternion(w, x, y, z) takes the scalar first, while coeffs() and memory are
// (x, y, z, w) (Eigen/src/Geometry/Quaternion.h): rigid's from_wxyz takes the constructor's
// order, and SO3 stores Eigen's memory order.
TEST(MigrationEigen, QuaternionConstructorOrderAndMemory) {
  const Eigen::Quaterniond e(0.5, 0.5, -0.5, 0.5);  // w, x, y, z
  EXPECT_EQ(e.coeffs(), Eigen::Vector4d(0.5, -0.5, 0.5, 0.5));
  const auto q = rigid::Quaterniond::from_wxyz(0.5, 0.5, -0.5, 0.5);
  EXPECT_EQ(q.xyzw(), e.coeffs());
  const SO3d r = SO3d::from_quaternion(e);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r.data()[i], e.coeffs().data()[i]);
  const Eigen::Vector3d v(0.3, -1.2, 2.0);
  EXPECT_LE((r * v - e * v).norm(), 4 * kEps * v.norm());
}

// AngleAxisd(angle, axis) puts the angle first; SO3::from_axis_angle(axis, angle) the axis.
TEST(MigrationEigen, AngleAxisArgumentOrder) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const Eigen::Matrix3d eigen = Eigen::AngleAxisd(0.8, axis).toRotationMatrix();
  EXPECT_LE((SO3d::from_axis_angle(axis, 0.8).matrix() - eigen).cwiseAbs().maxCoeff(), 4 * kEps);
}

// Eigen 3.4's eulerAngles(2, 0, 1) returns Rz(a0) Rx(a1) Ry(a2) with a0 in [0, pi] and a1, a2 in
// [-pi, pi] (Eigen/src/Geometry/EulerAngles.h); rigid's principal Z-X-Y solution has a0 in
// (-pi, pi] and the roll a1 in [-pi/2, pi/2]. Every rotation away from the lock has exactly two
// solutions, (a0, a1, a2) and (a0 + pi, pi - a1, a2 + pi): Eigen's is the one whose first angle
// is in [0, pi], and rigid's the one whose middle angle is in [-pi/2, pi/2].
TEST(MigrationEigen, EulerAnglesZxyMapsToThePrincipalSolution) {
  std::mt19937 gen(24);
  int compared = 0;
  for (int n = 0; n < 500; ++n) {
    const SO3d r = SO3d::random(gen);
    const rigid::EulerZXYd e = rigid::EulerZXYd::from_so3(r);
    // A first angle within 1e-6 of 0 or pi sits on the edge of Eigen's range, where rounding
    // decides which of the two solutions Eigen returns.
    if (std::abs(std::sin(e[0])) < 1e-6) continue;
    const Eigen::Vector3d ea = r.matrix().eulerAngles(2, 0, 1);
    ASSERT_GE(ea[0], 0.0);
    ASSERT_LE(ea[0], kPi);
    // Eigen's angles from rigid's: the alternative solution when the first angle is negative.
    const rigid::EulerZXYd as_eigen = e[0] >= 0 ? e : e.alternative();
    // Both are accurate to a few eps over the conditioning of the outer angles, 1/cos(roll).
    const double tol = 16 * kEps * (1 + 1 / double(e.lock_distance()));
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(angle_difference(as_eigen[i], ea[i]), 0.0, tol) << "angle " << i << ", " << e;
    // rigid's from Eigen's: the alternative when Eigen's roll is outside [-pi/2, pi/2].
    const rigid::EulerZXYd from_eigen(ea);
    const rigid::EulerZXYd principal =
        std::abs(ea[1]) <= kPi / 2 ? from_eigen : from_eigen.alternative();
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(angle_difference(principal[i], e[i]), 0.0, tol) << "angle " << i << ", " << e;
    ++compared;
  }
  EXPECT_GT(compared, 490);
}

// At the Z-X-Y lock (roll = +-pi/2) only a0 + a2 (or a0 - a2) is determined. Eigen returns one
// of the splits with no flag; rigid puts the whole free angle into the yaw, sets the pitch to 0
// and says so. Both reproduce the rotation: Rz(0.4) Rx(pi/2) Ry(0.3) = Rz(0.7) Rx(pi/2).
TEST(MigrationEigen, EulerAnglesZxyAtTheLock) {
  const SO3d r = SO3d::rot_z(0.4) * SO3d::rot_x(kPi / 2) * SO3d::rot_y(0.3);
  const rigid::EulerZXYd e = rigid::EulerZXYd::from_so3(r);
  EXPECT_TRUE(e.is_gimbal_locked());
  EXPECT_EQ(e[2], 0.0);
  EXPECT_NEAR(e[0], 0.7, 16 * kEps);
  EXPECT_NEAR(e[1], kPi / 2, 16 * kEps);
  const Eigen::Vector3d ea = r.matrix().eulerAngles(2, 0, 1);
  const Eigen::Matrix3d eigen_back = (Eigen::AngleAxisd(ea[0], Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(ea[1], Eigen::Vector3d::UnitX()) *
                                      Eigen::AngleAxisd(ea[2], Eigen::Vector3d::UnitY()))
                                         .toRotationMatrix();
  EXPECT_LE((eigen_back - r.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((e.to_so3().matrix() - r.matrix()).cwiseAbs().maxCoeff(), 16 * kEps);
}

// Eigen::umeyama(src, dst) fits with scaling unless told otherwise (its third argument defaults
// to true, Eigen/src/Geometry/Umeyama.h); rigid::align_points fits a rigid motion unless
// with_scale is true. With the flag spelled out they agree.
TEST(MigrationEigen, UmeyamaScalesByDefault) {
  std::mt19937 gen(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  const SO3d r = SO3d::random(gen);
  const Eigen::Vector3d t(0.5, -2.0, 1.0);
  const double s = 1.7;
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  Eigen::Matrix3Xd a(3, 20);
  Eigen::Matrix3Xd b(3, 20);
  for (int i = 0; i < 20; ++i) {
    a.col(i) = Eigen::Vector3d(coordinate(gen), coordinate(gen), coordinate(gen));
    b.col(i) = s * (r * a.col(i)) + t + Eigen::Vector3d(noise(gen), noise(gen), noise(gen));
  }
  const Eigen::Matrix4d eigen = Eigen::umeyama(a, b);  // with scaling
  const auto fit = rigid::align_points(a, b, {}, true);
  EXPECT_LE((fit.scale * fit.pose.rotation().matrix() - eigen.topLeftCorner<3, 3>())
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  EXPECT_LE((fit.pose.translation() - eigen.topRightCorner<3, 1>()).cwiseAbs().maxCoeff(), 1e-12);
  // Without the flag, rigid's fit is rigid: scale 1, and not Eigen's default result.
  EXPECT_EQ(rigid::align_points(a, b).scale, 1.0);
}

// Isometry3d holds [[R, t], [0, 1]] unchecked; SE3::from_isometry validates R, to_isometry
// returns the same matrix.
TEST(MigrationEigen, Isometry3dRoundTrip) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  iso.pretranslate(Eigen::Vector3d(1, 2, 3));
  const SE3d t = SE3d::from_isometry(iso);
  const Eigen::Vector3d p(0.5, -0.25, 2.0);
  EXPECT_LE((t * p - iso * p).norm(), 32 * kEps);
  EXPECT_LE((t.to_isometry().matrix() - iso.matrix()).cwiseAbs().maxCoeff(), 4 * kEps);
  Eigen::Isometry3d reflection = Eigen::Isometry3d::Identity();
  reflection.linear()(2, 2) = -1;
  EXPECT_THROW((void)SE3d::from_isometry(reflection), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Sophus
// ---------------------------------------------------------------------------------------------

// At exactly a half turn (w = 0) Sophus's SO3::logAndTheta takes its |w| < eps branch with
// two_atan_nbyw_by_n = -pi / |v| for w = +0 (it tests w > 0), so log = -pi v/|v| for the stored v
// (strasdat/Sophus sophus/so3.hpp, commit b081b24). rigid's log chooses the axis whose first
// non-zero component is positive, for either stored sign. Both are the same rotation.
TEST(MigrationSophus, LogAtAHalfTurn) {
  const auto q =
      rigid::Quaterniond::from_xyzw(0.0, 0.6, 0.8, 0.0);  // the half turn about (0, .6, .8)
  const SO3d r = SO3d::from_quaternion(q);
  const Eigen::Vector3d sophus = -kPi * Eigen::Vector3d(0.0, 0.6, 0.8);
  const Eigen::Vector3d w = r.log();
  EXPECT_LE((w + sophus).norm(), 4 * kEps * kPi);
  EXPECT_TRUE(SO3d::exp(sophus).is_approx(r, 4 * kEps));
  EXPECT_TRUE(SO3d::exp(w).is_approx(r, 4 * kEps));
}

// Sophus's SE3 stores (qx, qy, qz, qw, tx, ty, tz) (SE3::params(), data(): the SO3 quaternion,
// then the translation; sophus/se3.hpp), rigid's layout: an Eigen::Map<SE3d> reads a Sophus
// buffer as it is. The tangent is (upsilon, omega), linear first in both, and SE3::exp's
// translation is SO3::leftJacobian(omega) * upsilon (Sophus's V matrix) in both.
TEST(MigrationSophus, Se3MemoryAndExp) {
  const double buffer[7] = {0.0, 0.0, std::sin(0.15), std::cos(0.15), 1.0, 2.0, 3.0};
  const Eigen::Map<const SE3d> t(buffer);
  EXPECT_TRUE(t.rotation().is_approx(SO3d::rot_z(0.3), 4 * kEps));
  EXPECT_EQ(t.translation(), Eigen::Vector3d(1, 2, 3));
  Vector6d xi;
  xi << 0.4, -0.2, 1.5, 0.3, -0.6, 0.9;  // (upsilon, omega)
  const Eigen::Vector3d omega = xi.tail<3>();
  const double th = omega.norm();
  const Eigen::Matrix3d w = rigid::hat(omega);
  const Eigen::Matrix3d v = Eigen::Matrix3d::Identity() + (1 - std::cos(th)) / (th * th) * w +
                            (th - std::sin(th)) / (th * th * th) * w * w;
  EXPECT_LE((SE3d::exp(xi).translation() - v * xi.head<3>()).norm(), 16 * kEps);
  EXPECT_LE((SO3d::left_jacobian(omega) - v).cwiseAbs().maxCoeff(), 16 * kEps);
}

// Sophus's SO3(R) asserts orthogonality (SOPHUS_ENSURE: a message and abort by default) and
// fitToSO3(M) projects with an SVD (makeRotationMatrix, sophus/rotation_matrix.hpp:
// U diag(1, 1, det(U V^T)) V^T). rigid's from_matrix throws std::invalid_argument instead,
// try_from_matrix returns an empty optional, and project is the SVD projection.
TEST(MigrationSophus, FromMatrixThrowsAndProjectIsFitToSo3) {
  Eigen::Matrix3d m = SO3d::rot_x(0.4).matrix();
  m(0, 1) += 1e-3;
  EXPECT_THROW((void)SO3d::from_matrix(m), std::invalid_argument);
  EXPECT_FALSE(SO3d::try_from_matrix(m).has_value());
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d d(1, 1, (svd.matrixU() * svd.matrixV().transpose()).determinant());
  const Eigen::Matrix3d fit = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
  EXPECT_LE((SO3d::project(m).matrix() - fit).cwiseAbs().maxCoeff(), 16 * kEps);
}

// ---------------------------------------------------------------------------------------------
// manif
// ---------------------------------------------------------------------------------------------

/// A manif::SE3d's coeffs() (tx, ty, tz, qx, qy, qz, qw: translation first,
/// artivis/manif include/manif/impl/se3/SE3_base.h, translation() = coeffs().head<3>()) as an SE3.
SE3d from_manif_coeffs(const Eigen::Matrix<double, 7, 1>& c) {
  return SE3d(SO3d::from_quaternion(rigid::Quaterniond::from_xyzw(c[3], c[4], c[5], c[6])),
              c.head<3>());
}

TEST(MigrationManif, Se3CoefficientsPutTheTranslationFirst) {
  Eigen::Matrix<double, 7, 1> c;
  c << 1.0, 2.0, 3.0, 0.0, std::sin(0.25), 0.0, std::cos(0.25);  // t, then q of rot_y(0.5)
  const SE3d t = from_manif_coeffs(c);
  EXPECT_EQ(t.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(t.rotation().is_approx(SO3d::rot_y(0.5), 4 * kEps));
  // rigid's own 7 scalars are the quaternion first.
  EXPECT_NEAR(t.data()[3], c[6], 2 * kEps);
  EXPECT_EQ(t.data()[4], c[0]);
}

// manif's SO3Base::log at w = 0 takes atan2(|v|, 0) = pi/2 (cos_angle < 0 is false), so the
// result is pi v/|v| for the stored v, whose sign is the caller's (artivis/manif
// include/manif/impl/so3/SO3_base.h, commit 62e9a5f). For the stored q = (-1, 0, 0, 0), manif
// gives (-pi, 0, 0); rigid (pi, 0, 0), the same rotation.
TEST(MigrationManif, LogAtAHalfTurnFollowsTheStoredSign) {
  const SO3d r = SO3d::from_quaternion(rigid::Quaterniond::from_xyzw(-1, 0, 0, 0));
  const Eigen::Vector3d manif(-kPi, 0, 0);
  EXPECT_EQ(r.log(), Eigen::Vector3d(kPi, 0, 0));
  EXPECT_TRUE(SO3d::exp(manif).is_approx(r, 4 * kEps));
}

// manif's SO3(roll, pitch, yaw) is AngleAxis(yaw, z) * AngleAxis(pitch, y) * AngleAxis(roll, x)
// (include/manif/impl/so3/SO3.h, commit 87d1ea8): rigid's Z-Y-X sequence.
TEST(MigrationManif, RollPitchYawConstructorIsZyx) {
  const double roll = 0.3, pitch = -0.7, yaw = 2.1;
  const Eigen::Quaterniond manif = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  const SO3d r = rigid::EulerZYXd::from_roll_pitch_yaw(roll, pitch, yaw).to_so3();
  EXPECT_TRUE(r.is_approx(SO3d::from_quaternion(manif), 8 * kEps));
  const auto back = rigid::EulerZYXd::from_so3(r);
  EXPECT_NEAR(back.roll(), roll, 16 * kEps);
  EXPECT_NEAR(back.pitch(), pitch, 16 * kEps);
  EXPECT_NEAR(back.yaw(), yaw, 16 * kEps);
}

// manif's SE3 act(v, J_vout_m, J_vout_v) gives J_vout_m = [R, -R hat(v)], J_vout_v = R, and
// adj() = [[R, hat(t) R], [0, R]] (SE3_base.h): the same tangent order and right Jacobians as
// rigid, so manif code keeps its blocks.
TEST(MigrationManif, ActJacobianAndAdjointNeedNoConversion) {
  const SE3d t(SO3d::exp(Eigen::Vector3d(0.2, -0.4, 0.9)), Eigen::Vector3d(1.0, -2.0, 0.5));
  const Eigen::Vector3d p(0.3, 0.7, -1.1);
  Eigen::Matrix<double, 3, 6> j_x;
  Eigen::Matrix3d j_p;
  (void)t.act(p, j_x, j_p);
  const Eigen::Matrix3d r = t.rotation().matrix();
  Eigen::Matrix<double, 3, 6> manif_j_x;
  manif_j_x << r, -r * rigid::hat(p);
  EXPECT_LE((j_x - manif_j_x).cwiseAbs().maxCoeff(), 16 * kEps);
  EXPECT_LE((j_p - r).cwiseAbs().maxCoeff(), 4 * kEps);
  Matrix6d manif_adj = Matrix6d::Zero();
  manif_adj.topLeftCorner<3, 3>() = r;
  manif_adj.bottomRightCorner<3, 3>() = r;
  manif_adj.topRightCorner<3, 3>() = rigid::hat(t.translation()) * r;
  EXPECT_LE((t.adjoint() - manif_adj).cwiseAbs().maxCoeff(), 16 * kEps);
}

// ---------------------------------------------------------------------------------------------
// GTSAM: Pose3's tangent is (w, v), rotation first (gtsam/geometry/Pose3.h: Expmap of
// [R_x, R_y, R_z, T_x, T_y, T_z]); rigid's is (v, w). Figures from borglab/gtsam
// gtsam/geometry/tests/testPose3.cpp (commit dabd860).
// ---------------------------------------------------------------------------------------------

// testPose3.cpp, expmap_a_full: Expmap((0.3, 0, 0, 0.2, 0.394742, -2.08998)) is
// Pose3(Rot3::Rodrigues(0.3, 0, 0), Point3(0.2, 0.7, -2)) to GTSAM's 1e-5 (six-digit figures).
TEST(MigrationGtsam, ExpmapOfARotationFirstTwist) {
  Vector6d xi_gtsam;
  xi_gtsam << 0.3, 0, 0, 0.2, 0.394742, -2.08998;
  const SE3d t = SE3d::exp(swap_halves(xi_gtsam));
  EXPECT_TRUE(t.rotation().is_approx(SO3d::rot_x(0.3), 4 * kEps));
  EXPECT_LE((t.translation() - Eigen::Vector3d(0.2, 0.7, -2)).cwiseAbs().maxCoeff(), 1e-5);
}

// testPose3.cpp, screwPose3 / expmap_c_full: Expmap((0, 0, 0.3, 0.3, 0, 1)) has R = Rz(0.3) and
// t = (0.29552, 0.0446635, 1), to GTSAM's 1e-6; Logmap returns the twist.
TEST(MigrationGtsam, ExpmapAndLogmapOfTheScrewMotion) {
  Vector6d xi_gtsam;
  xi_gtsam << 0, 0, 0.3, 0.3, 0, 1;
  const SE3d t = SE3d::exp(swap_halves(xi_gtsam));
  EXPECT_TRUE(t.rotation().is_approx(SO3d::rot_z(0.3), 4 * kEps));
  EXPECT_LE((t.translation() - Eigen::Vector3d(0.29552, 0.0446635, 1)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LE((swap_halves(t.log()) - xi_gtsam).cwiseAbs().maxCoeff(), 16 * kEps);
}

/// GTSAM's Pose3::AdjointMap() for its (w, v) order: [[R, 0], [hat(t) R, R]]
/// (gtsam/geometry/Pose3.cpp).
Matrix6d gtsam_adjoint_map(const SE3d& t) {
  const Eigen::Matrix3d r = t.rotation().matrix();
  Matrix6d adj;
  adj << r, Eigen::Matrix3d::Zero(), rigid::hat(t.translation()) * r, r;
  return adj;
}

// testPose3.cpp, compose2 and inverse: the derivative of T1 * T2 w.r.t. T1 is
// T2.inverse().AdjointMap() and that of T.inverse() is -T.AdjointMap(), with T1 =
// Pose3(Rodrigues(0.3, 0, 0), (3.5, -8.2, 4.2)), T2 = Pose3(Rodrigues(0.3, 0.2, 0.1), (3.5,
// -8.2, 4.2)). rigid's Jacobians, blocks swapped, are GTSAM's.
TEST(MigrationGtsam, ComposeAndInverseJacobiansSwapBlocks) {
  const Eigen::Vector3d p2(3.5, -8.2, 4.2);
  const SE3d t1(SO3d::exp(Eigen::Vector3d(0.3, 0, 0)), p2);
  const SE3d t2(SO3d::exp(Eigen::Vector3d(0.3, 0.2, 0.1)), p2);
  Matrix6d j1, j2, j_inv;
  (void)t1.compose(t2, j1, j2);
  EXPECT_LE((swap_blocks(j1) - gtsam_adjoint_map(t2.inverse())).cwiseAbs().maxCoeff(), 64 * kEps);
  EXPECT_EQ(swap_blocks(j2), Matrix6d::Identity());
  (void)t1.inverse(j_inv);
  EXPECT_LE((swap_blocks(j_inv) + gtsam_adjoint_map(t1)).cwiseAbs().maxCoeff(), 64 * kEps);
  // between(T, H1, H2): H1 = -AdjointMap of (this^-1 T)^-1, H2 = I, likewise.
  Matrix6d h1, h2;
  const SE3d d = t1.between(t2, h1, h2);
  EXPECT_LE((swap_blocks(h1) + gtsam_adjoint_map(d.inverse())).cwiseAbs().maxCoeff(), 64 * kEps);
  EXPECT_EQ(swap_blocks(h2), Matrix6d::Identity());
}

// Pose3::transformFrom(p, Hself, Hpoint): Hself = [R hat(-p), R] (gtsam/geometry/Pose3.cpp),
// the derivative along GTSAM's retract T Expmap(xi), xi = (w, v). rigid's act Jacobian
// [R, -R hat(p)] with its column blocks swapped; checked here against central differences
// along GTSAM's retract as well.
TEST(MigrationGtsam, TransformFromJacobianSwapsColumns) {
  const SE3d t(SO3d::exp(Eigen::Vector3d(0.3, 0.2, 0.1)), Eigen::Vector3d(3.5, -8.2, 4.2));
  const Eigen::Vector3d p(0.2, 0.7, -2);
  Eigen::Matrix<double, 3, 6> j;
  (void)t.act(p, j);
  Eigen::Matrix<double, 3, 6> h_self;
  h_self << j.rightCols<3>(), j.leftCols<3>();
  const Eigen::Matrix3d r = t.rotation().matrix();
  Eigen::Matrix<double, 3, 6> gtsam;
  gtsam << r * rigid::hat(Eigen::Vector3d(-p)), r;
  EXPECT_LE((h_self - gtsam).cwiseAbs().maxCoeff(), 16 * kEps);
  // Central differences, step h: truncation h^2 |f'''| / 6 ~ 1e-13 here, rounding eps |f| / h.
  const double h = 1e-5;
  for (int i = 0; i < 6; ++i) {
    const Vector6d d = Vector6d::Unit(i) * h;
    const Eigen::Vector3d num =
        ((t * SE3d::exp(swap_halves(d))) * p - (t * SE3d::exp(swap_halves(Vector6d(-d)))) * p) /
        (2 * h);
    EXPECT_LE((num - gtsam.col(i)).cwiseAbs().maxCoeff(), 1e-8) << "column " << i;
  }
}

// Rot3::Ypr(y, p, r) = RzRyRx(r, p, y) = Rz(y) Ry(p) Rx(r) (gtsam/geometry/Rot3.h): rigid's Z-Y-X
// sequence in the same order; Rot3::Quaternion(w, x, y, z) takes the scalar first.
TEST(MigrationGtsam, YprIsZyxAndQuaternionIsScalarFirst) {
  const double y = 0.1, p = 0.2, r = 0.3;
  const SO3d gtsam = SO3d::rot_z(y) * SO3d::rot_y(p) * SO3d::rot_x(r);
  const SO3d rig = rigid::EulerZYXd(y, p, r).to_so3();
  EXPECT_TRUE(rig.is_approx(gtsam, 8 * kEps));
  const auto back = rigid::EulerZYXd::from_so3(gtsam);
  EXPECT_LE((back.angles() - Eigen::Vector3d(y, p, r)).cwiseAbs().maxCoeff(), 16 * kEps);
  const auto q = gtsam.quaternion();
  const SO3d from_wxyz =
      SO3d::from_quaternion(rigid::Quaterniond::from_wxyz(q.w(), q.x(), q.y(), q.z()));
  EXPECT_TRUE(from_wxyz.is_approx(gtsam, 4 * kEps));
}

// ---------------------------------------------------------------------------------------------
// SciPy (tests/data/migration_scipy.csv): as_quat is (x, y, z, w); upper-case sequences are
// intrinsic, rigid's Euler types; lower-case ones extrinsic, an intrinsic type with the letters
// reversed and to_extrinsic(): "zxy" is EulerYXZ.
// ---------------------------------------------------------------------------------------------

/// Compares principal angles with SciPy's. Regular: within 8 eps (1 + 1/lock_distance), the
/// conditioning of the outer angles. At the lock: the third angle exactly 0 in both, the free
/// angle within 16 eps, and the middle angle within 4 sqrt(eps) of SciPy's, whose middle angle
/// near the lock is good to about sqrt(eps) (2.1e-8 measured, see test_euler.cpp), and within
/// 16 eps of +-pi/2.
void expect_scipy_angles(const Eigen::Vector3d& ours, const Eigen::Vector3d& scipy, bool locked,
                         double lock_distance, const std::string& what) {
  SCOPED_TRACE(what);
  if (locked) {
    EXPECT_EQ(ours[2], 0.0);
    EXPECT_EQ(scipy[2], 0.0);
    EXPECT_NEAR(angle_difference(ours[0], scipy[0]), 0.0, 16 * kEps);
    EXPECT_NEAR(ours[1], scipy[1], 4 * std::sqrt(kEps));
    EXPECT_NEAR(std::abs(ours[1]), kPi / 2, 16 * kEps);
  } else {
    const double tol = 8 * kEps * (1 + 1 / lock_distance);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(angle_difference(ours[i], scipy[i]), 0.0, tol) << i;
  }
}

TEST(MigrationScipy, QuaternionEulerCaseAndRotvec) {
  const auto csv = rigid_test::read_csv(std::string(RIGID_TEST_DATA_DIR) + "/migration_scipy.csv");
  int rows = 0, locked_upper = 0, locked_lower = 0;
  for (const auto& row : csv) {
    const auto& v = row.values;
    ASSERT_EQ(v.size(), 13u) << row.key;
    SCOPED_TRACE(row.key + " row " + std::to_string(rows));
    // Rotation.from_quat(q) is scalar last, as from_xyzw.
    const SO3d r = SO3d::from_quaternion(rigid::Quaterniond::from_xyzw(v[0], v[1], v[2], v[3]));
    const Eigen::Vector3d upper(v[4], v[5], v[6]), lower(v[7], v[8], v[9]),
        rotvec(v[10], v[11], v[12]);

    // as_euler("ZXY"): intrinsic, rigid::EulerZXY.
    const auto e = rigid::EulerZXYd::from_so3(r);
    EXPECT_EQ(e.is_gimbal_locked(), row.key == "lock_ZXY");
    expect_scipy_angles(e.angles(), upper, e.is_gimbal_locked(), double(e.lock_distance()), "ZXY");
    locked_upper += e.is_gimbal_locked();
    // from_euler("ZXY", a) is EulerZXY(a); at the lock SciPy's middle angle is good to
    // sqrt(eps) only, and rigid's angles reproduce the rotation to rounding.
    EXPECT_TRUE(rigid::EulerZXYd(upper).to_so3().is_approx(
        r, e.is_gimbal_locked() ? 4 * std::sqrt(kEps) : 16 * kEps));
    EXPECT_TRUE(e.to_so3().is_approx(r, 16 * kEps));

    // as_euler("zxy"): extrinsic z, then x, then y about the fixed axes = intrinsic Y-X-Z.
    const auto x = rigid::EulerYXZd::from_so3(r);
    EXPECT_EQ(x.is_gimbal_locked(), row.key == "lock_zxy");
    expect_scipy_angles(x.to_extrinsic(), lower, x.is_gimbal_locked(), double(x.lock_distance()),
                        "zxy");
    locked_lower += x.is_gimbal_locked();
    // from_euler("zxy", a) is EulerYXZ::from_extrinsic(a0, a1, a2).
    EXPECT_TRUE(rigid::EulerYXZd::from_extrinsic(lower[0], lower[1], lower[2])
                    .to_so3()
                    .is_approx(r, x.is_gimbal_locked() ? 4 * std::sqrt(kEps) : 16 * kEps));
    const Eigen::Vector3d ex = x.to_extrinsic();
    EXPECT_TRUE(
        rigid::EulerYXZd::from_extrinsic(ex[0], ex[1], ex[2]).to_so3().is_approx(r, 16 * kEps));
    // The same letters in the other case are another rotation.
    if (row.key == "random") {
      EXPECT_GT((upper - lower).cwiseAbs().maxCoeff(), 1e-3);
    }

    // as_rotvec(): log, |w| in [0, pi].
    EXPECT_LE((r.log() - rotvec).cwiseAbs().maxCoeff(), 16 * kEps);
    ++rows;
  }
  EXPECT_EQ(rows, 17);
  EXPECT_EQ(locked_upper, 1);
  EXPECT_EQ(locked_lower, 1);
}

}  // namespace
