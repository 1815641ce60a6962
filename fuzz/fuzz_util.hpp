// Shared pieces of the libFuzzer harnesses: bytes to numbers, and the validity checks that
// every accepted result must pass. A failed check prints what failed and traps, which
// libFuzzer reports as a crash (with the input saved as crash-<hash>).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include "rigid/common.hpp"

// Variadic: a condition with a template argument list (a, b<3, 1>()) is one argument.
#define RIGID_FUZZ_CHECK(...)                                                               \
  do {                                                                                      \
    if (!(__VA_ARGS__)) {                                                                   \
      std::fprintf(stderr, "rigid fuzz check failed: %s (%s:%d)\n", #__VA_ARGS__, __FILE__, \
                   __LINE__);                                                               \
      __builtin_trap();                                                                     \
    }                                                                                       \
  } while (false)

namespace rigid_fuzz {

using LD = long double;

/// Reads the fuzzer's bytes front to back; past the end every read gives zero bytes, so
/// every input decodes to something.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  std::uint8_t byte() noexcept {
    std::uint8_t b = 0;
    read(&b, 1);
    return b;
  }

  /// A number of type T (float or double) from the next bytes. The selector byte picks the
  /// way, so that the fuzzer reaches both raw bit patterns and the values that matter:
  ///   0-3: the raw bits of a T (every NaN payload, inf, subnormals, huge and tiny values);
  ///   4:   a special value from a table (signed zeros, +-1, +-pi, +-pi/2, epsilon, min,
  ///        denorm_min, max, inf, NaN, 1 +- eps, sqrt(1/2));
  ///   5:   a small value k / 64 for a signed byte k (exact: rotations by +-pi/2 and such
  ///        appear as entries 0 and +-1);
  ///   6:   one of the table values nudged by a few ulp (k ulp for a signed byte k);
  ///   7:   the raw bits of a double, rounded to T (the float path sees double values).
  template <class T>
  T scalar() noexcept {
    switch (byte() % 8) {
      case 4:
        return special<T>(byte());
      case 5:
        return T(static_cast<std::int8_t>(byte())) / T(64);
      case 6: {
        T x = special<T>(byte());
        const int k = static_cast<std::int8_t>(byte());
        const T toward =
            k > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
        for (int i = 0; i < (k > 0 ? k : -k) && i < 16; ++i) x = std::nextafter(x, toward);
        return x;
      }
      case 7: {
        double d = 0;
        read(&d, sizeof d);
        return static_cast<T>(d);
      }
      default: {
        T x = 0;
        read(&x, sizeof x);
        return x;
      }
    }
  }

  std::size_t remaining() const noexcept { return size_; }

 private:
  void read(void* out, std::size_t n) noexcept {
    std::memset(out, 0, n);
    const std::size_t k = n < size_ ? n : size_;
    if (k > 0) std::memcpy(out, data_, k);
    data_ += k;
    size_ -= k;
  }

  template <class T>
  static T special(std::uint8_t i) noexcept {
    using L = std::numeric_limits<T>;
    const T table[] = {T(0),
                       T(1),
                       rigid::pi<T>(),
                       rigid::pi<T>() / T(2),
                       L::epsilon(),
                       L::min(),
                       L::denorm_min(),
                       L::max(),
                       L::infinity(),
                       L::quiet_NaN(),
                       T(1) - L::epsilon(),
                       T(1) + L::epsilon(),
                       std::sqrt(T(0.5)),
                       T(0.5),
                       std::sqrt(L::min()),
                       std::sqrt(L::max())};
    constexpr unsigned n = sizeof table / sizeof table[0];
    const T x = table[i % n];
    return (i / n) % 2 ? -x : x;
  }

  const std::uint8_t* data_;
  std::size_t size_;
};

/// |q| in long double (no overflow for any finite float or double q).
template <class D>
LD norm_ld(const Eigen::MatrixBase<D>& v) {
  LD s = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += LD(v(i)) * LD(v(i));
  return std::sqrt(s);
}

/// A unit quaternion to 4 ulp: finite, and ||q| - 1| <= 4 eps of T, |q| measured in long
/// double so that the check itself does not round at the level it tests.
template <class T, class D>
void check_unit_quaternion(const Eigen::MatrixBase<D>& q) {
  RIGID_FUZZ_CHECK(q.allFinite());
  RIGID_FUZZ_CHECK(std::abs(norm_ld(q) - LD(1)) <= LD(4) * LD(rigid::epsilon<T>()));
}

/// The rotation matrix of a quaternion that passed check_unit_quaternion is orthonormal:
/// |R^T R - I|max <= 8 ||q| - 1| + 16 eps. Why: SO3::matrix() uses the form
/// I + 2w[v]x + 2[v]x^2, exact for |q| = 1; for |q|^2 = 1 + 2d it is off by at most 8 |d|
/// in R^T R (e.g. q = (x, 0, 0, 0) gives diag(1, -1 - 4d, -1 - 4d)). Each entry rounds a
/// couple of times (<= 2 eps absolute for entries <= 1), and an entry of R^T R sums three
/// such products: 3 * 2 * 2 eps = 12 eps, bounded by 16 eps.
template <class T, class DQ, class DR>
void check_rotation_matrix(const Eigen::MatrixBase<DQ>& q, const Eigen::MatrixBase<DR>& r) {
  RIGID_FUZZ_CHECK(r.allFinite());
  const Eigen::Matrix<LD, 3, 3> rl = r.template cast<LD>();
  const LD err = (rl.transpose() * rl - Eigen::Matrix<LD, 3, 3>::Identity()).cwiseAbs().maxCoeff();
  const LD d = std::abs(norm_ld(q) - LD(1));
  RIGID_FUZZ_CHECK(err <= LD(8) * d + LD(16) * LD(rigid::epsilon<T>()));
  RIGID_FUZZ_CHECK(rl.determinant() > LD(0));
}

}  // namespace rigid_fuzz
