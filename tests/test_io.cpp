// The text form of rigid/io.hpp: what operator<< writes (expected strings from exact values),
// the stream's precision and flags, the bit-exact round trip at max_digits10 on random and edge
// values (-0, subnormals, 1e300, long chains), and the parser's validation of bad text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rigid/euler.hpp"
#include "rigid/io.hpp"
#include "rigid/quaternion.hpp"
#include "rigid/se2.hpp"
#include "rigid/se23.hpp"
#include "rigid/se3.hpp"
#include "rigid/sim3.hpp"
#include "rigid/so2.hpp"
#include "rigid/so3.hpp"
#include "test_util.hpp"

namespace {

using rigid::from_string;
using rigid::to_string;
using rigid::try_from_string;

using IoTypes = ::testing::Types<float, double, long double>;

template <class T>
class IoTest : public ::testing::Test {};
TYPED_TEST_SUITE(IoTest, IoTypes);

// The bytes that hold T's value: x86's 80-bit long double leaves the rest of its 16 as padding.
template <class T>
constexpr std::size_t value_bytes() {
  return std::numeric_limits<T>::digits == 64 ? 10 : sizeof(T);
}

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, value_bytes<T>()) == 0;
}

// Same bits (so -0 differs from +0), over the stored coefficients.
template <class A, class B>
bool same_coeff_bits(const A& a, const B& b) {
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

template <class T>
rigid::SO3<T> unchecked_so3(T x, T y, T z, T w) {
  return rigid::SO3<T>::from_quaternion_unchecked(rigid::Quaternion<T>::from_xyzw(x, y, z, w));
}

template <class G>
void expect_round_trip(const G& g) {
  const std::string text = to_string(g);
  const G back = from_string<G>(text);
  EXPECT_TRUE(same_coeff_bits(g.coeffs(), back.coeffs()))
      << text << " read back as " << to_string(back);
}

TEST(Io, PrintsTheOneLabelledFormOfEveryType) {
  std::ostringstream os;
  os << rigid::SO3d() << "\n"
     << rigid::SE3d(rigid::SO3d(), Eigen::Vector3d(1, 2, -3.5)) << "\n"
     << rigid::Quaternion<double>::from_wxyz(1, 2, 3, 4) << "\n"
     << rigid::EulerZXYd(0.5, -0.25, 1) << "\n"
     << rigid::EulerZYZf(0.5f, 0.25f, -1) << "\n"
     << rigid::AxisAngle<double>{Eigen::Vector3d(0, 0, 1), 0.5};
  EXPECT_EQ(os.str(),
            "SO3(w: 1, x: 0, y: 0, z: 0)\n"
            "SE3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 1, ty: 2, tz: -3.5)\n"
            "Quaternion(w: 1, x: 2, y: 3, z: 4)\n"
            "EulerZXY(al: 0.5, be: -0.25, ga: 1)\n"
            "EulerZYZ(al: 0.5, be: 0.25, ga: -1)\n"
            "AxisAngle(x: 0, y: 0, z: 1, angle: 0.5)");
}

TEST(Io, MapsPrintAsTheirGroup) {
  const rigid::SE3d g(rigid::SO3d::rot_z(0.5), Eigen::Vector3d(1, 2, 3));
  Eigen::Matrix<double, 7, 1> storage = g.coeffs();
  const Eigen::Map<const rigid::SE3d> m(storage.data());
  const Eigen::Map<rigid::SO3d> r(storage.data());
  EXPECT_EQ(to_string(m), to_string(g));
  EXPECT_EQ(to_string(r), to_string(g.rotation()));
  std::ostringstream a, b;
  a << m << r;
  b << g << rigid::SO3d(g.rotation());
  EXPECT_EQ(a.str(), b.str());
}

TEST(Io, UsesTheStreamsPrecisionFlagsAndWidth) {
  // rot_z(1) = (cos 0.5, 0, 0, sin 0.5) = (0.8775825619, 0, 0, 0.4794255386).
  std::ostringstream os;
  os << std::setprecision(3) << rigid::SO3d::rot_z(1.0);
  EXPECT_EQ(os.str(), "SO3(w: 0.878, x: 0, y: 0, z: 0.479)");
  std::ostringstream fixed;
  fixed << std::fixed << std::setprecision(2) << rigid::EulerZXYd(0.5, -0.25, 1);
  EXPECT_EQ(fixed.str(), "EulerZXY(al: 0.50, be: -0.25, ga: 1.00)");
  // The width applies to the whole text, like a scalar's, and is used up by it.
  std::ostringstream wide;
  wide << std::setw(30) << rigid::SO3d() << "|" << rigid::SO3d();
  EXPECT_EQ(wide.str(), "   SO3(w: 1, x: 0, y: 0, z: 0)|SO3(w: 1, x: 0, y: 0, z: 0)");
  EXPECT_EQ(to_string(rigid::SO3d::rot_z(1.0), 3), "SO3(w: 0.878, x: 0, y: 0, z: 0.479)");
}

TYPED_TEST(IoTest, RandomGroupsRoundTripBitForBit) {
  using T = TypeParam;
  std::mt19937 gen(2024);
  std::normal_distribution<double> n(0.0, 1.0);
  rigid::SO3<T> chain;
  for (int i = 0; i < 500; ++i) {
    const rigid::SO3<T> r = rigid::SO3<T>::random(gen);
    expect_round_trip(r);
    const rigid::SE3<T> g(r, rigid::Vector3<T>(T(n(gen)), T(1e3 * n(gen)), T(1e-3 * n(gen))));
    expect_round_trip(g);
    // A long product keeps the norm within a few epsilon of 1: read back exactly too.
    chain = chain * r;
    expect_round_trip(chain);
    const rigid::Quaternion<T> q =
        rigid::Quaternion<T>::from_wxyz(T(n(gen)), T(n(gen)), T(n(gen)), T(n(gen)));
    const auto qb = from_string<rigid::Quaternion<T>>(to_string(q));
    EXPECT_TRUE(same_coeff_bits(q.xyzw(), qb.xyzw()));
    const rigid::EulerZXY<T> e(T(4 * n(gen)), T(n(gen)), T(4 * n(gen)));
    EXPECT_TRUE(
        same_coeff_bits(e.angles(), from_string<rigid::EulerZXY<T>>(to_string(e)).angles()));
    const rigid::AxisAngle<T> aa = r.axis_angle();
    const auto ab = from_string<rigid::AxisAngle<T>>(to_string(aa));
    EXPECT_TRUE(same_coeff_bits(aa.axis, ab.axis));
    EXPECT_TRUE(same_bits(aa.angle, ab.angle));
  }
}

TYPED_TEST(IoTest, EdgeValuesRoundTripBitForBit) {
  using T = TypeParam;
  const T zero = T(0);
  const T den = std::numeric_limits<T>::denorm_min();
  const T tiny = std::numeric_limits<T>::min() / T(3);  // subnormal
  // -0 components: a half turn about z written with negative zeros.
  expect_round_trip(unchecked_so3(-zero, -zero, T(1), -zero));
  expect_round_trip(unchecked_so3(-zero, -zero, -zero, T(-1)));
  // Subnormal components beside 1 leave |q|^2 = 1 exactly.
  expect_round_trip(unchecked_so3(den, -tiny, zero, T(1)));
  const T big = std::is_same_v<T, float> ? T(1e30f) : T(1e300);
  expect_round_trip(
      rigid::SE3<T>(unchecked_so3(zero, -zero, zero, T(1)), rigid::Vector3<T>(big, -den, -zero)));
  expect_round_trip(rigid::SE3<T>(
      rigid::SO3<T>::rot_x(T(3)),
      rigid::Vector3<T>(std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest(), tiny)));
  // Quaternion takes any values, including inf and nan.
  const T inf = std::numeric_limits<T>::infinity();
  const auto q = from_string<rigid::Quaternion<T>>(to_string(
      rigid::Quaternion<T>::from_wxyz(inf, -inf, std::numeric_limits<T>::quiet_NaN(), -zero)));
  EXPECT_EQ(q.w(), inf);
  EXPECT_EQ(q.x(), -inf);
  EXPECT_TRUE(std::isnan(q.y()));
  EXPECT_TRUE(std::signbit(q.z()));
}

TEST(Io, ReadsHexfloatSignsAndSpaces) {
  std::ostringstream os;
  const rigid::SE3d g(rigid::SO3d::rot_y(0.3), Eigen::Vector3d(0.1, -1e-310, 7));
  os << std::hexfloat << g;
  EXPECT_NE(os.str().find("0x"), std::string::npos) << os.str();
  EXPECT_TRUE(same_coeff_bits(from_string<rigid::SE3d>(os.str()).coeffs(), g.coeffs())) << os.str();
  const auto r = from_string<rigid::SO3d>("  SO3 ( w : +1 ,x:-0,\ty: 0e5 , z :0.0 )\n");
  EXPECT_TRUE(same_coeff_bits(r.coeffs(), Eigen::Vector4d(-0.0, 0, 0, 1)));
  EXPECT_EQ(from_string<rigid::EulerZXYd>("EulerZXY(al: 1e-3, be: -2.5E+0, ga: .5)").angles(),
            Eigen::Vector3d(1e-3, -2.5, 0.5));
  // Below the smallest subnormal the nearest double is zero (with its sign): an underflow
  // reads as that value, not as an error.
  const auto u = from_string<rigid::SE3d>(
      "SE3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 1e-400, ty: -2e-330, tz: 4.9e-324)");
  EXPECT_TRUE(same_coeff_bits(
      u.translation(), Eigen::Vector3d(0.0, -0.0, std::numeric_limits<double>::denorm_min())));
}

TEST(Io, NormalisesAQuaternionCloseToUnitAndRejectsOthers) {
  // |q| = 1 + 2e-9: inside default_tolerance (1.5e-8), so normalised.
  const auto r = from_string<rigid::SO3d>("SO3(w: 1.000000002, x: 0, y: 0, z: 0)");
  EXPECT_EQ(r.coeffs(), Eigen::Vector4d(0, 0, 0, 1));
  const auto g =
      from_string<rigid::SE3d>("SE3(qw: 0.6, qx: 0.8000000001, qy: 0, qz: 0, tx: 1, ty: 2, tz: 3)");
  EXPECT_NEAR(g.rotation().coeffs().norm(), 1.0, 1e-16);
  // Four digits are too few for a unit quaternion: 2 * 0.7071^2 = 0.99998.
  EXPECT_FALSE(try_from_string<rigid::SO3d>("SO3(w: 0.7071, x: 0.7071, y: 0, z: 0)"));
  EXPECT_TRUE(try_from_string<rigid::SO3f>("SO3(w: 0.7071, x: 0.7071, y: 0, z: 0)"));
}

// The message of from_string<G>(text), which must throw std::invalid_argument.
template <class G>
std::string error_of(const std::string& text) {
  EXPECT_FALSE(try_from_string<G>(text)) << text;
  try {
    (void)from_string<G>(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument for " << text;
  return {};
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "\"" << part << "\" not in: " << message;
}

TEST(Io, BadTextThrowsNamingWhatWasWrongAndWhatWasExpected) {
  const std::string form = "expected SO3(w: <number>, x: <number>, y: <number>, z: <number>)";
  std::string m = error_of<rigid::SO3d>("SO2(w: 1, x: 0, y: 0, z: 0)");
  expect_contains(m, "rigid::from_string<SO3>: no 'SO3' at offset 0");
  expect_contains(m, form);
  expect_contains(error_of<rigid::SO3d>("SO3 w: 1, x: 0, y: 0, z: 0)"), "no '(' after the name");
  expect_contains(error_of<rigid::SO3d>("SO3(x: 0, w: 1, y: 0, z: 0)"), "no 'w:' at offset 4");
  expect_contains(error_of<rigid::SO3d>("SO3(w: 1 x: 0, y: 0, z: 0)"), "no ',' before 'x'");
  expect_contains(error_of<rigid::SO3d>("SO3(w: one, x: 0, y: 0, z: 0)"), "no number for 'w'");
  expect_contains(error_of<rigid::SO3d>("SO3(w: --1, x: 0, y: 0, z: 0)"), "a second sign for 'w'");
  expect_contains(error_of<rigid::SO3d>("SO3(w: 1, x: 0, y: 0, z: 0"),
                  "no ')' after the last value");
  expect_contains(error_of<rigid::SO3d>("SO3(w: 1, x: 0, y: 0, z: 0) x"), "text after ')'");
  expect_contains(error_of<rigid::SO3d>("SO3(w: 1, x: 0, y: 0, z: 0, q: 1)"), "no ')'");
  expect_contains(error_of<rigid::SO3d>(""), "no 'SO3' at offset 0 of \"\"");
  expect_contains(error_of<rigid::SE3d>("SE3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 1e400, ty: 0, tz: 0)"),
                  "a number out of the range of the scalar type for 'tx'");
  expect_contains(error_of<rigid::SO3f>("SO3(w: 1e39, x: 0, y: 0, z: 0)"), "out of the range");
}

TEST(Io, ValuesTheFactoriesRejectAreRejected) {
  for (const char* bad : {"inf", "-inf", "nan", "-nan"}) {
    const std::string v(bad);
    expect_contains(error_of<rigid::SO3d>("SO3(w: " + v + ", x: 0, y: 0, z: 0)"),
                    "rigid::SO3: a non-finite quaternion component; expected a unit quaternion");
    expect_contains(
        error_of<rigid::SE3d>("SE3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 0, ty: " + v + ", tz: 0)"),
        "rigid::SE3: a non-finite translation component; expected a finite translation");
    expect_contains(error_of<rigid::EulerZXYd>("EulerZXY(al: 0, be: " + v + ", ga: 0)"),
                    "rigid::EulerZXY: a non-finite angle");
    expect_contains(
        error_of<rigid::AxisAngle<double>>("AxisAngle(x: 1, y: 0, z: 0, angle: " + v + ")"),
        "rigid::AxisAngle: a non-finite value");
  }
  expect_contains(error_of<rigid::SO3d>("SO3(w: 0, x: 0, y: 0, z: 0)"),
                  "rigid::SO3: the quaternion has norm 0; expected a unit quaternion");
  expect_contains(error_of<rigid::SE3d>("SE3(qw: 2, qx: 0, qy: 0, qz: 0, tx: 0, ty: 0, tz: 0)"),
                  "rigid::SE3: the quaternion has norm 2");
  expect_contains(error_of<rigid::AxisAngle<double>>("AxisAngle(x: 1, y: 1, z: 0, angle: 1)"),
                  "rigid::AxisAngle: the axis has norm 1.41");
}

TEST(Io, StreamExtractionReadsOneFormAndFailsOnBadText) {
  std::istringstream in(
      "SO3(w: 1, x: 0, y: 0, z: 0)\n  EulerZXY(al: 1, be: 2, ga: 3) SO3(w: 2, x: 0, y: 0, z: 0)");
  rigid::SO3d r = rigid::SO3d::rot_x(1.0);
  rigid::EulerZXYd e;
  ASSERT_TRUE(in >> r >> e);
  EXPECT_EQ(r.coeffs(), Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_EQ(e.angles(), Eigen::Vector3d(1, 2, 3));
  const rigid::SO3d before = r;
  EXPECT_FALSE(in >> r);
  EXPECT_EQ(r.coeffs(), before.coeffs());
  std::istringstream empty("   ");
  EXPECT_FALSE(empty >> r);
}

TEST(Io, PrintsTheStoredFieldsOfThePlanarAndExtendedGroups) {
  std::ostringstream os;
  os << rigid::SO2d() << "\n"
     << rigid::SO2d::from_unit_complex_unchecked(-0.0, -1.0) << "\n"
     << rigid::SE2d(rigid::SO2d(), Eigen::Vector2d(1, -2.5)) << "\n"
     << rigid::Sim3d(rigid::SO3d(), Eigen::Vector3d(1, 2, 3), 1.0) << "\n"
     << rigid::SE23d(rigid::SO3d(), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, -6));
  EXPECT_EQ(os.str(),
            "SO2(c: 1, s: 0)\n"
            "SO2(c: -0, s: -1)\n"
            "SE2(c: 1, s: 0, tx: 1, ty: -2.5)\n"
            "Sim3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 1, ty: 2, tz: 3, s: 1, sigma: 0)\n"
            "SE23(qw: 1, qx: 0, qy: 0, qz: 0, vx: 1, vy: 2, vz: 3, px: 4, py: 5, pz: -6)");
  // s = 2, sigma = log 2 = 0.693147180559945...; six significant digits by default.
  std::ostringstream scaled;
  scaled << rigid::Sim3d(rigid::SO3d(), Eigen::Vector3d::Zero(), 2.0);
  EXPECT_EQ(scaled.str(),
            "Sim3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 0, ty: 0, tz: 0, s: 2, sigma: 0.693147)");
  // exp(0.5) = (cos 0.5, sin 0.5) = (0.8775825619, 0.4794255386).
  EXPECT_EQ(to_string(rigid::SO2d::exp(0.5), 4), "SO2(c: 0.8776, s: 0.4794)");
}

TEST(Io, MapsOfTheNewGroupsPrintAsTheirGroup) {
  const rigid::SE2d a(rigid::SO2d::exp(0.5), Eigen::Vector2d(1, 2));
  Eigen::Vector4d sa = a.coeffs();
  EXPECT_EQ(to_string(Eigen::Map<const rigid::SE2d>(sa.data())), to_string(a));
  EXPECT_EQ(to_string(Eigen::Map<rigid::SO2d>(sa.data())), to_string(a.so2()));
  const rigid::Sim3d b(rigid::SO3d::rot_x(0.3), Eigen::Vector3d(1, 2, 3), 1.5);
  Eigen::Matrix<double, 9, 1> sb = b.coeffs();
  EXPECT_EQ(to_string(Eigen::Map<rigid::Sim3d>(sb.data())), to_string(b));
  const rigid::SE23d c(rigid::SO3d::rot_y(0.3), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6));
  Eigen::Matrix<double, 10, 1> sc = c.coeffs();
  std::ostringstream x, y;
  x << Eigen::Map<const rigid::SE23d>(sc.data());
  y << c;
  EXPECT_EQ(x.str(), y.str());
}

TYPED_TEST(IoTest, RandomNewGroupsRoundTripBitForBit) {
  using T = TypeParam;
  std::mt19937 gen(7);
  rigid::SO2<T> so2_chain;
  rigid::SE2<T> se2_chain;
  rigid::Sim3<T> sim3_chain;
  rigid::SE23<T> se23_chain;
  int scale_fields_differ = 0;
  for (int i = 0; i < 500; ++i) {
    const auto r = rigid::SO2<T>::random(gen);
    const auto g = rigid::SE2<T>::random(gen, T(100));
    const auto s = rigid::Sim3<T>::random(gen, T(10), T(3));
    const auto x = rigid::SE23<T>::random(gen, T(10));
    expect_round_trip(r);
    expect_round_trip(g);
    expect_round_trip(s);
    expect_round_trip(x);
    expect_round_trip(s.inverse());
    // Long products: the stored norms drift by a few epsilon, and Sim3's s and sigma are each
    // rounded on their own, so exp(sigma) need not give the bits of s. Both read back exactly.
    so2_chain = so2_chain * r;
    se2_chain = se2_chain * g;
    // Steps with |sigma| <= 0.1 keep the product's scale within float's range.
    const auto step = rigid::Sim3<T>::random(gen, T(1), T(0.1));
    sim3_chain = sim3_chain * step.inverse() * step * step;
    se23_chain = se23_chain * x;
    expect_round_trip(so2_chain);
    expect_round_trip(se2_chain);
    expect_round_trip(sim3_chain);
    expect_round_trip(se23_chain);
    using std::exp;
    const auto c = sim3_chain.coeffs();
    if (!same_bits(T(exp(c[8])), c[7])) ++scale_fields_differ;
  }
  EXPECT_GT(scale_fields_differ, 0) << "the chain never exercised an s that exp(sigma) misses";
}

TYPED_TEST(IoTest, NewGroupsEdgeValuesRoundTripBitForBit) {
  using T = TypeParam;
  const T zero = T(0);
  const T den = std::numeric_limits<T>::denorm_min();
  const T tiny = std::numeric_limits<T>::min() / T(3);  // subnormal
  const T max = std::numeric_limits<T>::max();
  const T big = std::is_same_v<T, float> ? T(1e30f) : T(1e300);
  using SO2 = rigid::SO2<T>;
  expect_round_trip(SO2::from_unit_complex_unchecked(-zero, T(-1)));
  expect_round_trip(SO2::from_unit_complex_unchecked(T(-1), -zero));
  expect_round_trip(SO2::from_unit_complex_unchecked(T(1), den));
  expect_round_trip(SO2::from_unit_complex_unchecked(-tiny, T(1)));
  expect_round_trip(
      rigid::SE2<T>(SO2::from_unit_complex_unchecked(T(1), -zero), rigid::Vector2<T>(max, -den)));
  expect_round_trip(rigid::SE2<T>(SO2::exp(T(3)), rigid::Vector2<T>(-zero, -big)));
  // Scales from e^-80 to e^80 (within float's range), with a subnormal translation.
  for (const T sigma : {T(-80), T(-1e-30), -zero, T(1e-30), T(80)})
    expect_round_trip(rigid::Sim3<T>::from_log_scale(rigid::SO3<T>::rot_z(T(3)),
                                                     rigid::Vector3<T>(tiny, -zero, big), sigma));
  expect_round_trip(rigid::SE23<T>(unchecked_so3(-zero, -zero, T(1), -zero),
                                   rigid::Vector3<T>(max, std::numeric_limits<T>::lowest(), den),
                                   rigid::Vector3<T>(-zero, tiny, -big)));
}

TEST(Io, NewGroupsNormaliseNearUnitAndRejectWhatTheirFactoriesReject) {
  // |(c, s)| = 1 + 2e-9: inside default_tolerance (1.5e-8), so normalised.
  EXPECT_EQ(from_string<rigid::SO2d>("SO2(c: 1.000000002, s: 0)").coeffs(), Eigen::Vector2d(1, 0));
  EXPECT_NEAR(
      from_string<rigid::SE2d>("SE2(c: 0.6, s: 0.8000000001, tx: 0, ty: 0)").so2().coeffs().norm(),
      1.0, 1e-16);
  // Four digits are too few for a unit complex number: 2 * 0.7071^2 = 0.99998.
  EXPECT_FALSE(try_from_string<rigid::SO2d>("SO2(c: 0.7071, s: 0.7071)"));
  EXPECT_TRUE(try_from_string<rigid::SO2f>("SO2(c: 0.7071, s: 0.7071)"));
  expect_contains(error_of<rigid::SO2d>("SO2(c: 0, s: 0)"),
                  "rigid::SO2: the complex number (c, s) has norm 0; expected a unit complex");
  expect_contains(error_of<rigid::SE2d>("SE2(c: 0, s: 2, tx: 0, ty: 0)"),
                  "rigid::SE2: the complex number (c, s) has norm 2");
  expect_contains(error_of<rigid::Sim3d>("Sim3(qw: 2, qx: 0, qy: 0, qz: 0, tx: 0, ty: 0, tz: 0, "
                                         "s: 1, sigma: 0)"),
                  "rigid::Sim3: the quaternion has norm 2");
  expect_contains(error_of<rigid::SE23d>("SE23(qw: 0, qx: 0, qy: 0, qz: 0, vx: 0, vy: 0, vz: 0, "
                                         "px: 0, py: 0, pz: 0)"),
                  "rigid::SE23: the quaternion has norm 0");
  for (const std::string v : {"inf", "-inf", "nan"}) {
    expect_contains(error_of<rigid::SO2d>("SO2(c: 1, s: " + v + ")"),
                    "rigid::SO2: a non-finite complex component");
    expect_contains(
        error_of<rigid::SE2d>("SE2(c: 1, s: 0, tx: " + v + ", ty: 0)"),
        "rigid::SE2: a non-finite translation component; expected a finite translation");
    const std::string q = "qw: 1, qx: 0, qy: 0, qz: 0, ";
    expect_contains(
        error_of<rigid::Sim3d>("Sim3(" + q + "tx: 0, ty: 0, tz: " + v + ", s: 1, sigma: 0)"),
        "rigid::Sim3: a non-finite translation component");
    expect_contains(
        error_of<rigid::Sim3d>("Sim3(" + q + "tx: 0, ty: 0, tz: 0, s: " + v + ", sigma: 0)"),
        "rigid::Sim3: the scale s is");
    expect_contains(
        error_of<rigid::Sim3d>("Sim3(" + q + "tx: 0, ty: 0, tz: 0, s: 1, sigma: " + v + ")"),
        "rigid::Sim3: the log-scale sigma is");
    expect_contains(
        error_of<rigid::SE23d>("SE23(" + q + "vx: 0, vy: " + v + ", vz: 0, px: 0, py: 0, pz: 0)"),
        "rigid::SE23: a non-finite velocity component; expected a finite velocity");
    expect_contains(
        error_of<rigid::SE23d>("SE23(" + q + "vx: 0, vy: 0, vz: 0, px: 0, py: 0, pz: " + v + ")"),
        "rigid::SE23: a non-finite position component; expected a finite position");
  }
  const std::string q = "Sim3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 0, ty: 0, tz: 0, ";
  for (const char* s : {"0", "-0", "-2"})
    expect_contains(error_of<rigid::Sim3d>(q + "s: " + s + ", sigma: 0)"),
                    "; expected a finite s > 0");
  // sigma must be log s: log 2 = 0.69314718055994531 to 1.5e-8; four digits are too few.
  expect_contains(error_of<rigid::Sim3d>(q + "s: 2, sigma: 0.6931)"),
                  "rigid::Sim3: log s - sigma is 4.7");
  expect_contains(error_of<rigid::Sim3d>(q + "s: 2, sigma: 0)"), "expected sigma = log s");
  // Within the tolerance both fields are kept as written.
  const auto k = from_string<rigid::Sim3d>(q + "s: 2, sigma: 0.693147181)");
  EXPECT_EQ(k.coeffs()[7], 2.0);
  EXPECT_EQ(k.coeffs()[8], 0.693147181);
  // The name is matched whole: SE2 text is not SE23's and the reverse.
  expect_contains(error_of<rigid::SE2d>("SE23(c: 1, s: 0, tx: 0, ty: 0)"), "no '(' after the name");
  expect_contains(error_of<rigid::SE23d>("SE2(qw: 1)"), "no 'SE23' at offset 0");
  expect_contains(error_of<rigid::SO2d>("SO2(s: 0, c: 1)"),
                  "expected SO2(c: <number>, s: <number>)");
}

TEST(Io, StreamExtractionReadsTheNewGroups) {
  std::istringstream in(
      "SO2(c: 0, s: 1) SE2(c: -1, s: 0, tx: 2, ty: 3)\n"
      "Sim3(qw: 1, qx: 0, qy: 0, qz: 0, tx: 1, ty: 2, tz: 3, s: 1, sigma: 0) "
      "SE23(qw: 0, qx: 1, qy: 0, qz: 0, vx: 1, vy: 2, vz: 3, px: 4, py: 5, pz: 6) SO2(c: 2, s: 0)");
  rigid::SO2d r;
  rigid::SE2d g;
  rigid::Sim3d s;
  rigid::SE23d x;
  ASSERT_TRUE(in >> r >> g >> s >> x);
  EXPECT_EQ(r.coeffs(), Eigen::Vector2d(0, 1));
  EXPECT_EQ(g.coeffs(), Eigen::Vector4d(-1, 0, 2, 3));
  EXPECT_EQ(s.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(x.coeffs()[0], 1.0);
  EXPECT_EQ(x.coeffs()[9], 6.0);
  EXPECT_FALSE(in >> r);
  EXPECT_EQ(r.coeffs(), Eigen::Vector2d(0, 1));
}

}  // namespace
