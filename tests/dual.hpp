// A minimal forward-mode dual number a + b e (e^2 = 0), standing in for ceres::Jet: it proves
// that rigid's templates compile with a non-builtin scalar whose functions are found by ADL
// (`using std::sin;` + unqualified calls), and that the derivatives through every branch are
// right. Only what rigid needs is defined.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <ostream>
#include <type_traits>

namespace rigid_test {

struct Dual {
  double a = 0;  // value
  double b = 0;  // derivative
  Dual() = default;
  Dual(double v) : a(v) {}  // NOLINT: implicit, as Jet's scalar constructor is used
  // The library writes its constants as long double literals and casts them to T; for a
  // double-based dual that cast must round, explicitly (-Wconversion).
  explicit Dual(long double v) : a(static_cast<double>(v)) {}
  template <class I, std::enable_if_t<std::is_integral<I>::value, int> = 0>
  Dual(I v) : a(static_cast<double>(v)) {}  // NOLINT: implicit, like the double constructor
  Dual(double v, double d) : a(v), b(d) {}
  explicit operator double() const { return a; }
  explicit operator float() const { return float(a); }
  Dual& operator+=(const Dual& o) { return *this = *this + o; }
  Dual& operator-=(const Dual& o) { return *this = *this - o; }
  Dual& operator*=(const Dual& o) { return *this = *this * o; }
  Dual& operator/=(const Dual& o) { return *this = *this / o; }
  friend Dual operator+(const Dual& x, const Dual& y) { return {x.a + y.a, x.b + y.b}; }
  friend Dual operator-(const Dual& x, const Dual& y) { return {x.a - y.a, x.b - y.b}; }
  friend Dual operator-(const Dual& x) { return {-x.a, -x.b}; }
  friend Dual operator*(const Dual& x, const Dual& y) { return {x.a * y.a, x.a * y.b + x.b * y.a}; }
  friend Dual operator/(const Dual& x, const Dual& y) {
    return {x.a / y.a, (x.b * y.a - x.a * y.b) / (y.a * y.a)};
  }
  friend bool operator<(const Dual& x, const Dual& y) { return x.a < y.a; }
  friend bool operator>(const Dual& x, const Dual& y) { return x.a > y.a; }
  friend bool operator<=(const Dual& x, const Dual& y) { return x.a <= y.a; }
  friend bool operator>=(const Dual& x, const Dual& y) { return x.a >= y.a; }
  friend bool operator==(const Dual& x, const Dual& y) { return x.a == y.a; }
  friend bool operator!=(const Dual& x, const Dual& y) { return x.a != y.a; }
  friend std::ostream& operator<<(std::ostream& os, const Dual& x) {
    return os << x.a << "+" << x.b << "e";
  }
};

inline Dual sqrt(const Dual& x) {
  const double s = std::sqrt(x.a);
  return {s, x.b / (2 * s)};
}
inline Dual sin(const Dual& x) { return {std::sin(x.a), x.b * std::cos(x.a)}; }
inline Dual cos(const Dual& x) { return {std::cos(x.a), -x.b * std::sin(x.a)}; }
inline Dual exp(const Dual& x) { return {std::exp(x.a), x.b * std::exp(x.a)}; }
inline Dual log(const Dual& x) { return {std::log(x.a), x.b / x.a}; }
inline Dual atan(const Dual& x) { return {std::atan(x.a), x.b / (1 + x.a * x.a)}; }
inline Dual atan2(const Dual& y, const Dual& x) {
  return {std::atan2(y.a, x.a), (x.a * y.b - y.a * x.b) / (x.a * x.a + y.a * y.a)};
}
inline Dual abs(const Dual& x) { return x.a < 0 ? -x : x; }
inline bool isfinite(const Dual& x) { return std::isfinite(x.a) && std::isfinite(x.b); }

}  // namespace rigid_test

namespace std {
template <>
struct numeric_limits<rigid_test::Dual> : numeric_limits<double> {
  static rigid_test::Dual epsilon() { return numeric_limits<double>::epsilon(); }
  static rigid_test::Dual min() { return numeric_limits<double>::min(); }
  static rigid_test::Dual max() { return numeric_limits<double>::max(); }
  static rigid_test::Dual infinity() { return numeric_limits<double>::infinity(); }
};
}  // namespace std

namespace Eigen {
template <>
struct NumTraits<rigid_test::Dual> : NumTraits<double> {
  using Real = rigid_test::Dual;
  using NonInteger = rigid_test::Dual;
  using Nested = rigid_test::Dual;
  using Literal = rigid_test::Dual;
  enum { IsComplex = 0, RequireInitialization = 1, ReadCost = 2, AddCost = 2, MulCost = 4 };
  static rigid_test::Dual epsilon() { return NumTraits<double>::epsilon(); }
  static rigid_test::Dual dummy_precision() { return NumTraits<double>::dummy_precision(); }
  static rigid_test::Dual highest() { return NumTraits<double>::highest(); }
  static rigid_test::Dual lowest() { return NumTraits<double>::lowest(); }
  static int digits10() { return NumTraits<double>::digits10(); }
};
}  // namespace Eigen
