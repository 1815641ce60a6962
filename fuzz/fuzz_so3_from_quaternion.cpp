// libFuzzer harness: SO3::from_quaternion and SO3::try_from_quaternion, float and double.
// Property (the documented contract): it throws std::invalid_argument exactly when the
// quaternion is zero or has a non-finite component; otherwise it returns q / |q| (to 4 ulp
// per component) as a unit quaternion (4 ulp) with an orthonormal matrix.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_util.hpp"
#include "rigid/so3.hpp"

namespace {

using rigid_fuzz::Bytes;
using rigid_fuzz::LD;

template <class T>
void run(Bytes& in) {
  using SO3 = rigid::SO3<T>;
  const T w = in.scalar<T>(), x = in.scalar<T>(), y = in.scalar<T>(), z = in.scalar<T>();
  const auto q = rigid::Quaternion<T>::from_wxyz(w, x, y, z);
  const bool finite = q.xyzw().allFinite();
  const bool zero = w == T(0) && x == T(0) && y == T(0) && z == T(0);
  const auto tried = SO3::try_from_quaternion(q);
  try {
    const SO3 r = SO3::from_quaternion(q);
    RIGID_FUZZ_CHECK(finite && !zero);
    RIGID_FUZZ_CHECK(tried.has_value() && tried->coeffs() == r.coeffs());
    rigid_fuzz::check_unit_quaternion<T>(r.coeffs());
    rigid_fuzz::check_rotation_matrix<T>(r.coeffs(), r.matrix());
    // The direction is kept: |r - q / |q|| <= 4 eps per component. The scaled norm is within
    // about 2 ulp, the division rounds once more: 2.5 eps absolute for components <= 1.
    const LD n = rigid_fuzz::norm_ld(q.xyzw());
    for (Eigen::Index i = 0; i < 4; ++i)
      RIGID_FUZZ_CHECK(std::abs(LD(r.coeffs()[i]) - LD(q.xyzw()[i]) / n) <=
                       LD(4) * LD(rigid::epsilon<T>()));
  } catch (const std::invalid_argument&) {
    RIGID_FUZZ_CHECK(!finite || zero);
    RIGID_FUZZ_CHECK(!tried.has_value());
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
