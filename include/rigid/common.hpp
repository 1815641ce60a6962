// rigid — common type aliases, constants and tolerances shared by every header.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace rigid {

/// Column vectors and matrices over the scalar T (Eigen fixed-size types).
template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Vector4 = Eigen::Matrix<T, 4, 1>;
template <class T>
using Vector6 = Eigen::Matrix<T, 6, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <class T>
using Matrix4 = Eigen::Matrix<T, 4, 4>;
template <class T>
using Matrix6 = Eigen::Matrix<T, 6, 6>;

/// pi rounded to the scalar type (long double literal keeps it exact for float and double).
template <class T>
inline T pi() {
  return T(3.141592653589793238462643383279502884L);
}

/// Machine epsilon of T.
template <class T>
inline T epsilon() {
  return std::numeric_limits<T>::epsilon();
}

/// Default tolerance of the validating factories (`SO3::from_matrix`, ...): sqrt(epsilon)
/// of T (double: 1.5e-8, float: 3.5e-4). Matrices computed in T stay far inside it; matrices
/// printed with too few digits, or mixed up with a reflection or a scaled matrix, fall outside.
template <class T>
inline T default_tolerance() {
  using std::sqrt;
  return sqrt(epsilon<T>());
}

/// Default tolerance of `is_approx`: 1e3 epsilon of T, a few hundred roundings of headroom.
template <class T>
inline T default_approx_tolerance() {
  return T(1000) * epsilon<T>();
}

}  // namespace rigid
