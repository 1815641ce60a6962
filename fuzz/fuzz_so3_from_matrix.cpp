// libFuzzer harness: SO3::from_matrix and SO3::try_from_matrix, float and double.
// Property: from_matrix either throws std::invalid_argument (and then try_from_matrix is
// empty) or returns a unit quaternion (4 ulp) with an orthonormal matrix, the same rotation
// try_from_matrix gives, from a finite input.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_util.hpp"
#include "rigid/so3.hpp"

namespace {

using rigid_fuzz::Bytes;

/// A 3x3 matrix from the bytes. Mode 0: nine arbitrary numbers (nearly always rejected,
/// exercises the validation and its messages). Mode 1: the matrix of a fuzzed quaternion
/// (a rotation computed in T, which must be accepted), optionally with one entry replaced or
/// nudged. Mode 2: entries in {-1, 0, 1} (signed permutations: rotations by multiples of
/// pi/2, half turns, reflections), optionally nudged.
template <class T>
rigid::Matrix3<T> make_matrix(Bytes& in, bool& exact_rotation) {
  rigid::Matrix3<T> m;
  exact_rotation = false;
  const std::uint8_t mode = in.byte();
  switch (mode % 3) {
    case 1: {
      const T w = in.scalar<T>(), x = in.scalar<T>(), y = in.scalar<T>(), z = in.scalar<T>();
      const auto r =
          rigid::SO3<T>::try_from_quaternion(rigid::Quaternion<T>::from_wxyz(w, x, y, z));
      m = r ? r->matrix() : rigid::Matrix3<T>::Identity();
      exact_rotation = true;
      break;
    }
    case 2:
      for (Eigen::Index k = 0; k < 9; ++k) m(k / 3, k % 3) = T(int(in.byte() % 3) - 1);
      break;
    default:
      for (Eigen::Index k = 0; k < 9; ++k) m(k / 3, k % 3) = in.scalar<T>();
      return m;
  }
  if (mode & 0x10) {  // replace or nudge one entry
    const Eigen::Index k = in.byte() % 9;
    const T v = in.scalar<T>();
    m(k / 3, k % 3) = (mode & 0x20) ? v : T(m(k / 3, k % 3) + v);
    exact_rotation = false;
  }
  return m;
}

template <class T>
void run(Bytes& in) {
  using SO3 = rigid::SO3<T>;
  bool exact_rotation = false;
  const rigid::Matrix3<T> m = make_matrix<T>(in, exact_rotation);
  // The tolerance: the default, or one of a few documented-sensible values below 1.
  const std::uint8_t t = in.byte();
  const T tols[] = {rigid::default_tolerance<T>(), T(0), T(1e-3), T(0.5)};
  const T tol = tols[t % 4];
  const auto tried = SO3::try_from_matrix(m, tol);
  try {
    const SO3 r = SO3::from_matrix(m, tol);
    RIGID_FUZZ_CHECK(tried.has_value());
    RIGID_FUZZ_CHECK(tried->coeffs() == r.coeffs());
    RIGID_FUZZ_CHECK(m.allFinite());  // documented: a non-finite entry is rejected
    rigid_fuzz::check_unit_quaternion<T>(r.coeffs());
    rigid_fuzz::check_rotation_matrix<T>(r.coeffs(), r.matrix());
  } catch (const std::invalid_argument&) {
    RIGID_FUZZ_CHECK(!tried.has_value());
    // A rotation computed in T is far inside the default tolerance.
    RIGID_FUZZ_CHECK(!(exact_rotation && t % 4 == 0));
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
