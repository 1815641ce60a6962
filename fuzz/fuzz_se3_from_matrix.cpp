// libFuzzer harness: SE3::from_matrix and SE3::try_from_matrix, float and double.
// Property: from_matrix either throws std::invalid_argument (and try_from_matrix is empty)
// or returns a transform whose rotation is a unit quaternion (4 ulp) with an orthonormal
// matrix and whose translation is the input's last column, bit for bit, from an input with
// finite entries and a bottom row within tol of (0, 0, 0, 1).
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_util.hpp"
#include "rigid/se3.hpp"

namespace {

using rigid_fuzz::Bytes;

template <class T>
void run(Bytes& in) {
  using SE3 = rigid::SE3<T>;
  rigid::Matrix4<T> m = rigid::Matrix4<T>::Identity();
  const std::uint8_t mode = in.byte();
  bool exact = false;
  if (mode % 2) {
    // A rotation block computed in T from a fuzzed quaternion; a fuzzed translation.
    const T w = in.scalar<T>(), x = in.scalar<T>(), y = in.scalar<T>(), z = in.scalar<T>();
    const auto r = rigid::SO3<T>::try_from_quaternion(rigid::Quaternion<T>::from_wxyz(w, x, y, z));
    if (r) m.template topLeftCorner<3, 3>() = r->matrix();
    for (Eigen::Index i = 0; i < 3; ++i) m(i, 3) = in.scalar<T>();
    exact = true;
  } else {
    for (Eigen::Index k = 0; k < 12; ++k) m(k % 3, k / 3) = in.scalar<T>();
  }
  if (mode & 0x10) {  // a fuzzed bottom row entry
    m(3, in.byte() % 4) = in.scalar<T>();
    exact = false;
  }
  const T tol = (mode & 0x20) ? T(1e-3) : rigid::default_tolerance<T>();
  const auto tried = SE3::try_from_matrix(m, tol);
  try {
    const SE3 g = SE3::from_matrix(m, tol);
    RIGID_FUZZ_CHECK(tried.has_value() && tried->coeffs() == g.coeffs());
    RIGID_FUZZ_CHECK(m.allFinite());
    const rigid::Vector4<T> q = g.rotation().coeffs();
    rigid_fuzz::check_unit_quaternion<T>(q);
    rigid_fuzz::check_rotation_matrix<T>(q, g.rotation().matrix());
    RIGID_FUZZ_CHECK(g.translation() == m.template topRightCorner<3, 1>());
    using std::abs;
    for (Eigen::Index j = 0; j < 3; ++j) RIGID_FUZZ_CHECK(abs(m(3, j)) <= tol);
    RIGID_FUZZ_CHECK(abs(m(3, 3) - T(1)) <= tol);
    RIGID_FUZZ_CHECK(g.matrix().allFinite());
  } catch (const std::invalid_argument&) {
    RIGID_FUZZ_CHECK(!tried.has_value());
    // A finite transform with its rotation computed in T is always accepted.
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
