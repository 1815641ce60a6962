// libFuzzer harness: Sim3::from_matrix and SE23::from_matrix with their try_ forms, float and
// double. Properties: from_matrix either throws std::invalid_argument (and try_from_matrix is
// empty) or returns an element whose quaternion is unit (4 ulp) with an orthonormal matrix,
// from an input with finite entries and bottom rows within tol of the identity's; a Sim3 has
// a positive finite scale, its log-scale the log of it, and translation the input's last
// column bit for bit; an SE23 has the input's velocity and position columns bit for bit. A
// matrix built in T from a valid element (a fuzzed quaternion, scale and columns) is accepted.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_util.hpp"
#include "rigid/se23.hpp"
#include "rigid/sim3.hpp"

namespace {

using rigid_fuzz::Bytes;

/// A rotation matrix computed in T from a fuzzed quaternion (identity when it is invalid).
template <class T>
rigid::Matrix3<T> fuzzed_rotation(Bytes& in, bool& valid) {
  const T w = in.scalar<T>(), x = in.scalar<T>(), y = in.scalar<T>(), z = in.scalar<T>();
  const auto r = rigid::SO3<T>::try_from_quaternion(rigid::Quaternion<T>::from_wxyz(w, x, y, z));
  valid = r.has_value();
  return r ? r->matrix() : rigid::Matrix3<T>::Identity();
}

template <class T>
void run_sim3(Bytes& in, std::uint8_t mode) {
  using G = rigid::Sim3<T>;
  rigid::Matrix4<T> m = rigid::Matrix4<T>::Identity();
  bool exact = false;
  if (mode % 2) {
    bool valid = false;
    const rigid::Matrix3<T> r = fuzzed_rotation<T>(in, valid);
    // A scale in [2^-8, 2^8]: products with it stay within tol of a scaled rotation.
    const T s = std::ldexp(T(1), int(in.byte() % 17) - 8);
    m.template topLeftCorner<3, 3>() = s * r;
    for (Eigen::Index i = 0; i < 3; ++i) m(i, 3) = in.scalar<T>();
    exact = valid;
  } else {
    for (Eigen::Index k = 0; k < 12; ++k) m(k % 3, k / 3) = in.scalar<T>();
  }
  if (mode & 0x10) {
    m(3, in.byte() % 4) = in.scalar<T>();
    exact = false;
  }
  const T tol = (mode & 0x20) ? T(1e-3) : rigid::default_tolerance<T>();
  const auto tried = G::try_from_matrix(m, tol);
  try {
    const G g = G::from_matrix(m, tol);
    RIGID_FUZZ_CHECK(tried.has_value() && tried->coeffs() == g.coeffs());
    RIGID_FUZZ_CHECK(m.allFinite());
    const rigid::Vector4<T> q = g.rotation().coeffs();
    rigid_fuzz::check_unit_quaternion<T>(q);
    rigid_fuzz::check_rotation_matrix<T>(q, g.rotation().matrix());
    RIGID_FUZZ_CHECK(g.scale() > T(0) && std::isfinite(g.scale()));
    RIGID_FUZZ_CHECK(g.log_scale() == std::log(g.scale()));
    RIGID_FUZZ_CHECK(g.translation() == m.template topRightCorner<3, 1>());
    for (Eigen::Index j = 0; j < 3; ++j) RIGID_FUZZ_CHECK(std::abs(m(3, j)) <= tol);
    RIGID_FUZZ_CHECK(std::abs(m(3, 3) - T(1)) <= tol);
    RIGID_FUZZ_CHECK(m.template topLeftCorner<3, 3>().determinant() > T(0));
  } catch (const std::invalid_argument&) {
    RIGID_FUZZ_CHECK(!tried.has_value());
    // A finite similarity built in T is always accepted (unless its squared entries overflow
    // or underflow the scale estimate, which a finite translation cannot cause).
    RIGID_FUZZ_CHECK(!(exact && m.allFinite()));
  }
}

template <class T>
void run_se23(Bytes& in, std::uint8_t mode) {
  using G = rigid::SE23<T>;
  Eigen::Matrix<T, 5, 5> m = Eigen::Matrix<T, 5, 5>::Identity();
  bool exact = false;
  if (mode % 2) {
    bool valid = false;
    m.template topLeftCorner<3, 3>() = fuzzed_rotation<T>(in, valid);
    for (Eigen::Index k = 0; k < 6; ++k) m(k % 3, 3 + k / 3) = in.scalar<T>();
    exact = valid;
  } else {
    for (Eigen::Index k = 0; k < 15; ++k) m(k % 3, k / 3) = in.scalar<T>();
  }
  if (mode & 0x10) {
    const std::uint8_t at = in.byte();
    m(3 + at % 2, (at / 2) % 5) = in.scalar<T>();
    exact = false;
  }
  const T tol = (mode & 0x20) ? T(1e-3) : rigid::default_tolerance<T>();
  const auto tried = G::try_from_matrix(m, tol);
  try {
    const G g = G::from_matrix(m, tol);
    RIGID_FUZZ_CHECK(tried.has_value() && tried->coeffs() == g.coeffs());
    RIGID_FUZZ_CHECK(m.allFinite());
    const rigid::Vector4<T> q = g.rotation().coeffs();
    rigid_fuzz::check_unit_quaternion<T>(q);
    rigid_fuzz::check_rotation_matrix<T>(q, g.rotation().matrix());
    RIGID_FUZZ_CHECK(g.velocity() == m.template block<3, 1>(0, 3));
    RIGID_FUZZ_CHECK(g.position() == m.template block<3, 1>(0, 4));
    for (Eigen::Index i = 3; i < 5; ++i)
      for (Eigen::Index j = 0; j < 5; ++j)
        RIGID_FUZZ_CHECK(std::abs(m(i, j) - (i == j ? T(1) : T(0))) <= tol);
  } catch (const std::invalid_argument&) {
    RIGID_FUZZ_CHECK(!tried.has_value());
    RIGID_FUZZ_CHECK(!(exact && m.allFinite()));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const std::uint8_t head = in.byte();
  const std::uint8_t mode = in.byte();
  if (head & 2) {
    if (head & 1)
      run_se23<float>(in, mode);
    else
      run_se23<double>(in, mode);
  } else {
    if (head & 1)
      run_sim3<float>(in, mode);
    else
      run_sim3<double>(in, mode);
  }
  return 0;
}
