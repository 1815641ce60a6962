// libFuzzer harness: Euler angle extraction for all 12 sequences (a byte picks the
// sequence), from_matrix / try_from_matrix and from_quaternion / try_from_quaternion, float
// and double. Property: the call throws std::invalid_argument (and the try_ version is
// empty), or it returns finite principal angles (al, ga in (-pi, pi], be in [-pi/2, pi/2]
// for Tait-Bryan and [0, pi] for proper sequences, pi as rounded in T) which, for an input
// that is exactly a rotation, reproduce it: |R(angles) - R|max <= 64 eps.
//
// Why 64 eps: the angles reproduce the rotation to a few ulp (euler.hpp), R(angles) then
// rounds three sines and cosines and two products per entry (<= 8 eps), and the input
// matrix of a quaternion rounds as in fuzz_util.hpp; a wrong branch or a lost sign is an
// O(1) error, so 64 eps separates the two with room and needs no tuning.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_util.hpp"
#include "rigid/euler.hpp"

namespace {

using rigid_fuzz::Bytes;
using rigid_fuzz::LD;

template <class E>
void check_angles(const E& e) {
  using T = typename E::Scalar;
  const auto& a = e.angles();
  RIGID_FUZZ_CHECK(a.allFinite());
  const T p = rigid::pi<T>();
  RIGID_FUZZ_CHECK(a[0] > -p && a[0] <= p);
  RIGID_FUZZ_CHECK(a[2] > -p && a[2] <= p);
  if (E::is_proper)
    RIGID_FUZZ_CHECK(a[1] >= T(0) && a[1] <= p);
  else
    RIGID_FUZZ_CHECK(a[1] >= -p / T(2) && a[1] <= p / T(2));
}

template <class E, class D>
void check_reproduces(const E& e, const Eigen::MatrixBase<D>& r) {
  using T = typename E::Scalar;
  const LD err = (e.matrix().template cast<LD>() - r.template cast<LD>()).cwiseAbs().maxCoeff();
  RIGID_FUZZ_CHECK(err <= LD(64) * LD(rigid::epsilon<T>()));
}

template <class E>
void run(Bytes& in) {
  using T = typename E::Scalar;
  using Q = rigid::Quaternion<T>;
  const std::uint8_t mode = in.byte();
  if (mode % 2 == 0) {
    // The quaternion path: any four numbers.
    const T w = in.scalar<T>(), x = in.scalar<T>(), y = in.scalar<T>(), z = in.scalar<T>();
    const Q q = Q::from_wxyz(w, x, y, z);
    const bool valid = q.xyzw().allFinite() && !(q.xyzw().array() == T(0)).all();
    const auto tried = E::try_from_quaternion(q);
    try {
      const E e = E::from_quaternion(q);
      RIGID_FUZZ_CHECK(valid);
      RIGID_FUZZ_CHECK(tried.has_value() && tried->angles() == e.angles());
      check_angles(e);
      // The rotation of q in long double (q / |q| exactly enough: 64-bit mantissa).
      const LD n = rigid_fuzz::norm_ld(q.xyzw());
      const LD qw = LD(w) / n, qx = LD(x) / n, qy = LD(y) / n, qz = LD(z) / n;
      Eigen::Matrix<LD, 3, 3> r;
      r << 1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw),
          2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw),
          2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy);
      check_reproduces(e, r);
    } catch (const std::invalid_argument&) {
      RIGID_FUZZ_CHECK(!valid);
      RIGID_FUZZ_CHECK(!tried.has_value());
    }
    return;
  }
  // The matrix path: nine numbers, the matrix of fuzzed angles (a table value such as pi/2
  // nudged by a few ulp lands at or next to gimbal lock), or of a fuzzed quaternion.
  rigid::Matrix3<T> m;
  bool exact = false;
  switch ((mode / 2) % 3) {
    case 0:
      for (Eigen::Index k = 0; k < 9; ++k) m(k / 3, k % 3) = in.scalar<T>();
      break;
    case 1: {
      const T a0 = in.scalar<T>(), a1 = in.scalar<T>(), a2 = in.scalar<T>();
      // Angles beyond 1e6 rad are meaningless (sin/cos of them are rounding noise).
      const bool ok = std::abs(a0) < T(1e6) && std::abs(a1) < T(1e6) && std::abs(a2) < T(1e6);
      m = ok ? E(a0, a1, a2).matrix() : rigid::Matrix3<T>::Identity();
      exact = true;
      break;
    }
    default: {
      const T w = in.scalar<T>(), x = in.scalar<T>(), y = in.scalar<T>(), z = in.scalar<T>();
      const auto r = rigid::SO3<T>::try_from_quaternion(Q::from_wxyz(w, x, y, z));
      m = r ? r->matrix() : rigid::Matrix3<T>::Identity();
      exact = true;
    }
  }
  const auto tried = E::try_from_matrix(m);
  try {
    const E e = E::from_matrix(m);
    RIGID_FUZZ_CHECK(m.allFinite());
    RIGID_FUZZ_CHECK(tried.has_value() && tried->angles() == e.angles());
    check_angles(e);
    if (exact) check_reproduces(e, m);
  } catch (const std::invalid_argument&) {
    RIGID_FUZZ_CHECK(!tried.has_value());
    RIGID_FUZZ_CHECK(!exact);  // a rotation computed in T is always accepted
  }
}

template <class T>
void dispatch(std::uint8_t seq, Bytes& in) {
  switch (seq % 12) {
    case 0:
      return run<rigid::EulerXYZ<T>>(in);
    case 1:
      return run<rigid::EulerXZY<T>>(in);
    case 2:
      return run<rigid::EulerYXZ<T>>(in);
    case 3:
      return run<rigid::EulerYZX<T>>(in);
    case 4:
      return run<rigid::EulerZXY<T>>(in);
    case 5:
      return run<rigid::EulerZYX<T>>(in);
    case 6:
      return run<rigid::EulerXYX<T>>(in);
    case 7:
      return run<rigid::EulerXZX<T>>(in);
    case 8:
      return run<rigid::EulerYXY<T>>(in);
    case 9:
      return run<rigid::EulerYZY<T>>(in);
    case 10:
      return run<rigid::EulerZXZ<T>>(in);
    default:
      return run<rigid::EulerZYZ<T>>(in);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const std::uint8_t head = in.byte();
  if (head & 0x80)
    dispatch<float>(head, in);
  else
    dispatch<double>(head, in);
  return 0;
}
