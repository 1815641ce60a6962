// rigid/fmt.hpp: the same text form as operator<<, the format spec applied to every scalar, and
// the empty spec's shortest form reading back bit for bit (built where fmt is found).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <sstream>
#include <string>

#include "rigid/fmt.hpp"
#include "rigid/io.hpp"
#include "rigid/se2.hpp"
#include "rigid/se23.hpp"
#include "rigid/sim3.hpp"
#include "rigid/so2.hpp"

namespace {

TEST(Fmt, FormatsTheTextFormWithTheSpecOnEveryScalar) {
  // rot_z(1) = (cos 0.5, 0, 0, sin 0.5) = (0.8775825619, 0, 0, 0.4794255386).
  const rigid::SO3d r = rigid::SO3d::rot_z(1.0);
  EXPECT_EQ(fmt::format("{:.3f}", r), "SO3(w: 0.878, x: 0.000, y: 0.000, z: 0.479)");
  EXPECT_EQ(fmt::format("{:+.1e}", rigid::EulerZXYd(0.5, -0.25, 1)),
            "EulerZXY(al: +5.0e-01, be: -2.5e-01, ga: +1.0e+00)");
  EXPECT_EQ(fmt::format("{:>5}", rigid::Quaternion<float>::from_wxyz(1, 2, 3, 4)),
            "Quaternion(w:     1, x:     2, y:     3, z:     4)");
  EXPECT_EQ(fmt::format("{}", rigid::SE3d(rigid::SO3d(), Eigen::Vector3d(1, 2, -3.5))),
            "SE3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 1, ty: 2, tz: -3.5)");
  EXPECT_EQ(fmt::format("{:.2f}", rigid::AxisAngle<double>{Eigen::Vector3d(0, 0, 1), 0.5}),
            "AxisAngle(x: 0.00, y: 0.00, z: 1.00, angle: 0.50)");
  Eigen::Vector4d storage = r.coeffs();
  EXPECT_EQ(fmt::format("{:.3f}", Eigen::Map<const rigid::SO3d>(storage.data())),
            fmt::format("{:.3f}", r));
}

TEST(Fmt, AgreesWithTheStreamAndReadsBackBitForBit) {
  std::mt19937 gen(7);
  for (int i = 0; i < 200; ++i) {
    const rigid::SE3d g = rigid::SE3d::random(gen, 10.0);
    std::ostringstream os;
    os.precision(6);
    os << g;
    EXPECT_EQ(fmt::format("{:.6g}", g), os.str());
    const rigid::SE3d back = rigid::from_string<rigid::SE3d>(fmt::format("{}", g));
    EXPECT_EQ(std::memcmp(back.data(), g.data(), 7 * sizeof(double)), 0) << fmt::format("{}", g);
    const rigid::SO3f f = rigid::SO3f::random(gen);
    const rigid::SO3f fb = rigid::from_string<rigid::SO3f>(fmt::format("{}", f));
    EXPECT_EQ(std::memcmp(fb.data(), f.data(), 4 * sizeof(float)), 0) << fmt::format("{}", f);
  }
}

TEST(Fmt, FormatsAndReadsBackThePlanarAndExtendedGroups) {
  // exp(0.5) = (cos 0.5, sin 0.5) = (0.8775825619, 0.4794255386); log 2 = 0.6931471806.
  EXPECT_EQ(fmt::format("{:.3f}", rigid::SO2d::exp(0.5)), "SO2(c: 0.878, s: 0.479)");
  EXPECT_EQ(fmt::format("{:.4f}", rigid::Sim3d(rigid::SO3d(), Eigen::Vector3d(1, 2, 3), 2.0)),
            "Sim3(qw: 1.0000, qx: 0.0000, qy: 0.0000, qz: 0.0000, tx: 1.0000, ty: 2.0000, "
            "tz: 3.0000, s: 2.0000, sigma: 0.6931)");
  std::mt19937 gen(11);
  for (int i = 0; i < 100; ++i) {
    const rigid::SE2d a = rigid::SE2d::random(gen, 10.0);
    const rigid::Sim3d b = rigid::Sim3d::random(gen, 10.0, 3.0);
    const rigid::SE23d c = rigid::SE23d::random(gen, 10.0);
    EXPECT_EQ(rigid::from_string<rigid::SE2d>(fmt::format("{}", a)).coeffs(), a.coeffs());
    EXPECT_EQ(rigid::from_string<rigid::Sim3d>(fmt::format("{}", b)).coeffs(), b.coeffs());
    EXPECT_EQ(rigid::from_string<rigid::SE23d>(fmt::format("{}", c)).coeffs(), c.coeffs());
  }
}

}  // namespace
