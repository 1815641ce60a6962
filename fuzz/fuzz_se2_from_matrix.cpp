// libFuzzer harness: SO2::from_matrix / try_from_matrix (2x2) and SE2::from_matrix /
// try_from_matrix (3x3), float and double.
// Property: from_matrix either throws std::invalid_argument (and try_from_matrix is empty) or
// returns an element whose rotation is a unit complex number (4 ulp) within tol of the input's
// rotation block (its nearest rotation), with the translation the input's last column bit for
// bit, from an input with finite entries and (SE2) a bottom row within tol of (0, 0, 1). A
// rotation computed in T from a fuzzed angle is always accepted.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_util.hpp"
#include "rigid/se2.hpp"
#include "rigid/so2.hpp"

namespace {

using rigid_fuzz::Bytes;

/// The unit complex number z is unit to 4 ulp, and the 2x2 block r is within tol (plus
/// rounding) of its rotation.
template <class T, class D>
void check_rotation(const rigid::Vector2<T>& z, const Eigen::MatrixBase<D>& r, T tol) {
  using LD = long double;
  const LD n = std::sqrt(LD(z[0]) * LD(z[0]) + LD(z[1]) * LD(z[1]));
  RIGID_FUZZ_CHECK(std::abs(n - 1) <= 4 * LD(std::numeric_limits<T>::epsilon()));
  Eigen::Matrix<LD, 2, 2> m;
  m << LD(z[0]), -LD(z[1]), LD(z[1]), LD(z[0]);
  // The nearest rotation is at most |R^T R - I| (<= tol) from R in the Frobenius norm, to
  // first order; 4 tol leaves room for the second order at tol = 1e-3.
  const LD d = (m - r.template cast<LD>()).norm();
  RIGID_FUZZ_CHECK(d <= 4 * LD(tol) + 16 * LD(std::numeric_limits<T>::epsilon()));
}

template <class T>
void run(Bytes& in) {
  using SO2 = rigid::SO2<T>;
  using SE2 = rigid::SE2<T>;
  rigid::Matrix3<T> m = rigid::Matrix3<T>::Identity();
  const std::uint8_t mode = in.byte();
  bool exact = false;
  if (mode % 2) {
    // A rotation block computed in T from a fuzzed angle; a fuzzed translation.
    const T t = in.scalar<T>();
    using std::isfinite;
    if (isfinite(t)) {
      m.template topLeftCorner<2, 2>() = SO2::exp(t).matrix();
      exact = true;
    }
    for (Eigen::Index i = 0; i < 2; ++i) m(i, 2) = in.scalar<T>();
  } else {
    for (Eigen::Index k = 0; k < 6; ++k) m(k % 2, k / 2) = in.scalar<T>();
  }
  if (mode & 0x10) {  // a fuzzed bottom row entry
    m(2, in.byte() % 3) = in.scalar<T>();
    exact = false;
  }
  const T tol = (mode & 0x20) ? T(1e-3) : rigid::default_tolerance<T>();
  const rigid::Matrix2<T> r = m.template topLeftCorner<2, 2>();

  const auto tried2 = SO2::try_from_matrix(r, tol);
  try {
    const SO2 g = SO2::from_matrix(r, tol);
    RIGID_FUZZ_CHECK(tried2.has_value() && tried2->coeffs() == g.coeffs());
    RIGID_FUZZ_CHECK(r.allFinite());
    check_rotation<T>(g.coeffs(), r, tol);
  } catch (const std::invalid_argument&) {
    RIGID_FUZZ_CHECK(!tried2.has_value());
    RIGID_FUZZ_CHECK(!(exact && r.allFinite()));
  }

  const auto tried3 = SE2::try_from_matrix(m, tol);
  try {
    const SE2 g = SE2::from_matrix(m, tol);
    RIGID_FUZZ_CHECK(tried3.has_value() && tried3->coeffs() == g.coeffs());
    RIGID_FUZZ_CHECK(m.allFinite());
    check_rotation<T>(rigid::Vector2<T>(g.so2().coeffs()), r, tol);
    RIGID_FUZZ_CHECK(g.translation() == m.template topRightCorner<2, 1>());
    using std::abs;
    for (Eigen::Index j = 0; j < 2; ++j) RIGID_FUZZ_CHECK(abs(m(2, j)) <= tol);
    RIGID_FUZZ_CHECK(abs(m(2, 2) - T(1)) <= tol);
    RIGID_FUZZ_CHECK(g.matrix().allFinite());
  } catch (const std::invalid_argument&) {
    RIGID_FUZZ_CHECK(!tried3.has_value());
    RIGID_FUZZ_CHECK(!(exact && m.allFinite()));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  if (in.byte() & 1)
    run<float>(in);
  else
    run<double>(in);
  return 0;
}
