// rigid — internal: the validation messages and the rotation-matrix check of the factories
// (scalar and batch), raised through RIGID_THROW.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rigid/common.hpp"
#include "rigid/detail/formulas/rotation_matrix.hpp"

namespace rigid::detail {

/// The message of a failed rotation-matrix test: `who`, then which test failed (a
/// non-finite entry, not orthonormal within tol, or a reflection) and what was expected.
template <class T>
std::string invalid_rotation_matrix_message(const Matrix3<T>& m, T tol, const char* who) {
  std::ostringstream os;
  os << who << ": ";
  const T err = (m.transpose() * m - Matrix3<T>::Identity()).norm();
  if (!m.allFinite())
    os << "the matrix has a non-finite entry (NaN or inf); expected a finite rotation matrix";
  else if (!(err <= tol))
    os << "the matrix is not orthonormal: |R^T R - I| = " << err
       << " (Frobenius) exceeds the tolerance " << tol << "; expected a rotation matrix";
  else
    os << "det R = " << m.determinant() << " (a reflection); expected a rotation with det R = +1";
  return os.str();
}

// Out of line so that the validating factories stay small enough to inline.
template <class T>
[[noreturn]] void throw_invalid_rotation_matrix(const Matrix3<T>& m, T tol, const char* who) {
  RIGID_THROW(std::invalid_argument, invalid_rotation_matrix_message(m, tol, who));
}

/// The message of a factory given a zero or non-finite quaternion: `who`, what was expected
/// and the quaternion.
template <class Quaternion>
std::string invalid_quaternion_message(const std::string& who, const Quaternion& q) {
  std::ostringstream os;
  os << who << ": expected a non-zero finite quaternion, got " << q;
  return os.str();
}

/// rotation_error2 of a 3x3 matrix expression (any storage order).
template <class OtherDerived>
EIGEN_ALWAYS_INLINE typename OtherDerived::Scalar rotation_error2(
    const Eigen::MatrixBase<OtherDerived>& m) noexcept {
  using T = typename OtherDerived::Scalar;
  const T e[9] = {m(0, 0), m(1, 0), m(2, 0), m(0, 1), m(1, 1), m(2, 1), m(0, 2), m(1, 2), m(2, 2)};
  return rotation_error2(e);
}

/// The test of check_rotation_matrix (below) without the error: true when R is within tol
/// of a rotation, false for anything else, NaN and inf included. Shared by the throwing
/// factories and their `try_` counterparts.
template <class OtherDerived>
EIGEN_ALWAYS_INLINE bool is_rotation_matrix(const Eigen::MatrixBase<OtherDerived>& m,
                                            typename OtherDerived::Scalar tol) noexcept {
  return rotation_error2(m) <= tol * tol;
}

/// The validation of every factory that takes a rotation matrix (SO3, SE3, Euler angles):
/// throws std::invalid_argument, its message starting with `who` and naming the failed test
/// (a non-finite entry, not orthonormal, or a reflection), unless R is within tol of a
/// rotation: rotation_error2(R) = e^2 <= tol^2 (to first order e is the Frobenius norm of
/// R^T R - I). R is a rotation exactly when its first two columns are orthonormal and the
/// third is their cross product, which also rules out det R = -1. One branch for every test:
/// a NaN or inf entry makes e^2 NaN or inf and fails too; which test failed is worked out
/// only when throwing.
template <class OtherDerived>
// Forced inline: GCC's unit-growth budget otherwise leaves it out of line in larger
// translation units, and from_matrix then pays a call and loses its vector loads.
EIGEN_ALWAYS_INLINE void check_rotation_matrix(const Eigen::MatrixBase<OtherDerived>& m,
                                               typename OtherDerived::Scalar tol, const char* who) {
  if (!(rotation_error2(m) <= tol * tol))
    throw_invalid_rotation_matrix<typename OtherDerived::Scalar>(m, tol, who);
}

}  // namespace rigid::detail
