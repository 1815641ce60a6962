// Tests of rigid::Slerp (include/rigid/slerp.hpp): keyframe interpolation against SciPy 1.10's
// Slerp(times, rotations)(t) (tests/data/slerp_scipy.csv, made by
// tests/data/make_scipy_vectors.py), and the validation of its keyframes and times.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "rigid/slerp.hpp"
#include "test_util.hpp"

#ifndef RIGID_TEST_DATA_DIR
#define RIGID_TEST_DATA_DIR "tests/data"
#endif

namespace {

using SO3d = rigid::SO3<double>;

TEST(Slerp, MatchesScipyKeyframeSlerp) {
  const auto rows = rigid_test::read_csv(std::string(RIGID_TEST_DATA_DIR) + "/slerp_scipy.csv");
  std::vector<double> times, ts;
  std::vector<SO3d> keys, expected;
  for (const auto& row : rows) {
    const auto& v = row.values;
    ASSERT_EQ(v.size(), 5u) << row.key;
    const SO3d r = SO3d::from_quaternion(rigid::Quaterniond::from_xyzw(v[1], v[2], v[3], v[4]));
    (row.key == "key" ? times : ts).push_back(v[0]);
    (row.key == "key" ? keys : expected).push_back(r);
  }
  ASSERT_EQ(times.size(), 5u);
  ASSERT_EQ(ts.size(), 45u);
  const rigid::Slerp<double> slerp(times, keys);
  const double eps = std::numeric_limits<double>::epsilon();
  for (std::size_t n = 0; n < ts.size(); ++n)
    EXPECT_LE(distance(slerp(ts[n]), expected[n]), 16 * eps) << "t = " << ts[n];
  // At the keyframe times the keyframes themselves.
  for (std::size_t i = 0; i < times.size(); ++i)
    EXPECT_EQ(slerp(times[i]).coeffs(), keys[i].coeffs()) << i;
}

TEST(Slerp, ValidatesKeyframesAndTimes) {
  const std::vector<SO3d> two = {SO3d(), SO3d::rot_x(0.5)};
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using V = std::vector<double>;
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] {
        rigid::Slerp<double>(V{0, 1, 2}, two);
      },
      "3 times but 2 rotations");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] { rigid::Slerp<double>(V{0}, std::vector<SO3d>{SO3d()}); }, "expected at least 2");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] {
        rigid::Slerp<double>(V{1, 1}, two);
      },
      "strictly increasing");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] {
        rigid::Slerp<double>(V{1, 0}, two);
      },
      "strictly increasing");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] {
        rigid::Slerp<double>(V{0, inf}, two);
      },
      "not finite");
  rigid_test::expect_throws_with<std::invalid_argument>(
      [&] {
        rigid::Slerp<double>(V{nan, 1}, two);
      },
      "not finite");
  const rigid::Slerp<double> s(V{0, 2}, two);
  rigid_test::expect_throws_with<std::invalid_argument>([&] { s(-0.5); }, "outside");
  rigid_test::expect_throws_with<std::invalid_argument>([&] { s(2.5); }, "outside");
  rigid_test::expect_throws_with<std::invalid_argument>([&] { s(nan); }, "outside");
  // Constant rate: half-way in time is half the angle.
  EXPECT_LE(distance(s(1.0), SO3d::rot_x(0.25)), 4 * std::numeric_limits<double>::epsilon());
}

}  // namespace
