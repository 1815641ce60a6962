/// @file
/// rigid — the functions that Eigen::AutoDiffScalar lacks and rigid calls.
///
/// rigid's templates take any scalar whose functions are found by argument-dependent lookup
/// (ceres::Jet, float, double, ...). Eigen's forward-mode AutoDiffScalar (unsupported/Eigen/
/// AutoDiff, Drake's AutoDiffXd) declares sqrt, sin, cos, atan2, abs, ... but not atan,
/// isfinite, isinf, isnan or floor, which rigid's logarithms, validating factories and angle
/// wrapping call (Eigen's own `allFinite()` needs isfinite too). This header declares them in
/// namespace Eigen. Not included by rigid/rigid.hpp: include it once, before instantiating
/// rigid's templates with an AutoDiffScalar. Drake declares the classification functions and
/// floor in drake/common/autodiff_overloads.h; there, include that header instead.
#pragma once

#include <Eigen/Core>  // unsupported/Eigen/AutoDiff needs it first
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

namespace Eigen {

/// @addtogroup ceres
/// @{

/// True when the value of x is finite (the derivatives are not looked at).
template <class DerType>
bool isfinite(const AutoDiffScalar<DerType>& x) {
  using std::isfinite;
  return isfinite(x.value());
}

/// True when the value of x is infinite.
template <class DerType>
bool isinf(const AutoDiffScalar<DerType>& x) {
  using std::isinf;
  return isinf(x.value());
}

/// True when the value of x is NaN.
template <class DerType>
bool isnan(const AutoDiffScalar<DerType>& x) {
  using std::isnan;
  return isnan(x.value());
}

/// atan(x), derivative 1/(1 + x^2).
template <class DerType>
AutoDiffScalar<typename internal::remove_all<DerType>::type::PlainObject> atan(
    const AutoDiffScalar<DerType>& x) {
  using std::atan;
  using Plain = typename internal::remove_all<DerType>::type::PlainObject;
  const auto v = x.value();
  return AutoDiffScalar<Plain>(atan(v), Plain(x.derivatives() / (1 + v * v)));
}

/// floor of the value, with zero derivatives (floor is piecewise constant).
template <class DerType>
AutoDiffScalar<typename internal::remove_all<DerType>::type::PlainObject> floor(
    const AutoDiffScalar<DerType>& x) {
  using std::floor;
  using Plain = typename internal::remove_all<DerType>::type::PlainObject;
  return AutoDiffScalar<Plain>(floor(x.value()), Plain::Zero(x.derivatives().size()));
}

/// @}

}  // namespace Eigen
