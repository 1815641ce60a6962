/// @file
/// rigid — averages of rotations and rigid motions: the chordal L2 mean of rotations (the
/// quaternion eigenvector method of Markley, Cheng, Crassidis & Oshman, "Averaging
/// Quaternions", JGCD 2007, which SciPy's Rotation.mean computes) and the geodesic (Karcher)
/// mean on SO3 and the bi-invariant mean on SE3, by Newton's method on the barycentre equation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "rigid/common.hpp"
#include "rigid/se3.hpp"
#include "rigid/so3.hpp"

namespace rigid {

/// @addtogroup algorithms
/// @{

/// Options of karcher_mean.
template <class T>
struct KarcherOptions {
  /// At most this many Newton steps.
  int max_iterations = 50;
  /// Converged when the norm of the last step (radians; SE3: of the whole twist, metres and
  /// radians) is at most this. A step is applied before the test and Newton's method converges
  /// quadratically, so the default sqrt(eps) leaves the mean within a few eps of the fixed point.
  T tolerance = default_tolerance<T>();
};

/// The result of karcher_mean: the mean, the number of Newton steps taken and the norm of
/// the last one.
template <class G>
struct KarcherResult {
  /// The mean: the fixed point of the barycentre equation sum_i w_i log(mean^-1 X_i) = 0.
  G mean;
  /// The number of Newton steps taken.
  int iterations = 0;
  /// The norm of the last step (radians; SE3: of the whole twist, metres and radians).
  typename G::Scalar last_step = 0;
};

namespace detail {

/// The rotation of a unit quaternion (x, y, z, w).
template <class T>
SO3<T> so3_from_unit(const Vector4<T>& q) noexcept {
  return SO3<T>::from_quaternion_unchecked(Quaternion<T>::from_xyzw(q(0), q(1), q(2), q(3)));
}

/// What is wrong with an averaging problem (Ok when nothing is).
enum class AverageError {
  Ok,
  Empty,
  WeightCount,
  BadWeight,
  ZeroWeights,
  BadQuaternion,
  NotUnique,
  NoConvergence
};

/// Checks the weights (none, or one finite non-negative weight per element, not all zero)
/// and returns their sum in `total` (n when there are none).
template <class T>
AverageError check_weights(std::size_t n, const std::vector<T>& w, T& total) noexcept {
  using std::isfinite;
  if (n == 0) return AverageError::Empty;
  if (w.empty()) {
    total = T(n);
    return AverageError::Ok;
  }
  if (w.size() != n) return AverageError::WeightCount;
  total = T(0);
  for (const T& wi : w) {
    if (!isfinite(wi) || wi < T(0)) return AverageError::BadWeight;
    total += wi;
  }
  return total > T(0) ? AverageError::Ok : AverageError::ZeroWeights;
}

/// The message of an AverageError raised by `fn` (with the counts it names).
template <class T>
[[noreturn]] EIGEN_DONT_INLINE void raise_average_error(AverageError e, const char* fn,
                                                        std::size_t n, std::size_t nw) {
  const std::string f = std::string("rigid::") + fn + ": ";
  switch (e) {
    case AverageError::Empty:
      RIGID_THROW(std::invalid_argument, f + "expected at least one element, got none");
    case AverageError::WeightCount:
      RIGID_THROW(std::invalid_argument, f + "expected no weights or one per element (" +
                                             std::to_string(n) + "), got " + std::to_string(nw));
    case AverageError::BadWeight:
      RIGID_THROW(std::invalid_argument,
                  f + "expected finite non-negative weights, got a negative or non-finite one");
    case AverageError::ZeroWeights:
      RIGID_THROW(std::invalid_argument, f + "expected a positive total weight, got all zero");
    case AverageError::BadQuaternion:
      RIGID_THROW(std::invalid_argument,
                  f + "expected non-zero finite quaternions (x, y, z, w) in every column");
    case AverageError::NotUnique:
      RIGID_THROW(std::domain_error,
                  f + "the mean is not unique: the rotations are spread symmetrically (e.g. "
                      "two half a turn apart), the largest eigenvalue of sum w q q^T is double");
    case AverageError::NoConvergence:
    default:
      RIGID_THROW(std::domain_error,
                  f + "Newton's method did not converge within the iteration limit: the "
                      "elements are too spread for a unique geodesic mean");
  }
}

/// The chordal mean of n unit quaternions q(i) (4-vectors x, y, z, w; any sign) with weights
/// w (empty: equal): the unit eigenvector of the largest eigenvalue of
/// K = sum w_i q_i q_i^T / |q_i|^2, canonical (w >= 0). The mean is not unique when that
/// eigenvalue is double; within sqrt(eps) of it (relative) the eigenvector is reported as
/// not unique, since rounding of K then moves it by more than sqrt(eps).
template <class T, class Q>
AverageError chordal_mean(std::size_t n, Q&& q, const std::vector<T>& w, Vector4<T>& out) {
  using std::isfinite;
  using std::sqrt;
  T total;
  AverageError e = check_weights(n, w, total);
  if (e != AverageError::Ok) return e;
  Matrix4<T> k = Matrix4<T>::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector4<T> qi = q(i);
    const T n2 = qi.squaredNorm();
    if (!(n2 > T(0)) || !isfinite(n2)) return AverageError::BadQuaternion;
    const T wi = w.empty() ? T(1) : w[i];
    k.noalias() += (wi / n2) * (qi * qi.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Matrix4<T>> es(k);
  const Vector4<T> ev = es.eigenvalues();  // ascending
  if (es.info() != Eigen::Success || !(ev(3) - ev(2) > default_tolerance<T>() * ev(3)))
    return AverageError::NotUnique;
  out = es.eigenvectors().col(3);
  if (out(3) < T(0)) out = -out;
  return AverageError::Ok;
}

/// The starting point of the Karcher iteration: the chordal mean (SO3), with the weighted
/// mean of the translations (SE3).
template <class T, class Get>
AverageError karcher_start(std::size_t n, Get&& get, const std::vector<T>& w, SO3<T>& out) {
  Vector4<T> q;
  const AverageError e = chordal_mean(
      n, [&](std::size_t i) { return Vector4<T>(get(i).coeffs()); }, w, q);
  if (e == AverageError::Ok) out = so3_from_unit(q);
  return e;
}
template <class T, class Get>
AverageError karcher_start(std::size_t n, Get&& get, const std::vector<T>& w, SE3<T>& out) {
  SO3<T> r;
  const AverageError e = karcher_start(
      n, [&](std::size_t i) { return SO3<T>(get(i).rotation()); }, w, r);
  if (e != AverageError::Ok) return e;
  Vector3<T> t = Vector3<T>::Zero();
  T total = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    const T wi = w.empty() ? T(1) : w[i];
    t += wi * get(i).translation();
    total += wi;
  }
  out = SE3<T>(r, Vector3<T>(t / total));
  return AverageError::Ok;
}

/// The Karcher mean of n elements get(i) of G (SO3 or SE3): the mu with
/// sum w_i log(mu^-1 X_i) = 0. Newton's method on that equation: with r_i = log(mu^-1 X_i),
/// log(exp(-tau) mu^-1 X_i) ~ r_i - J_l^-1(r_i) tau, so the step is
/// tau = (sum w_i J_l^-1(r_i))^-1 sum w_i r_i and mu <- mu exp(tau).
template <class G, class Get>
AverageError karcher_mean(std::size_t n, Get&& get, const std::vector<typename G::Scalar>& w,
                          const KarcherOptions<typename G::Scalar>& opt, KarcherResult<G>& out) {
  using T = typename G::Scalar;
  using Tangent = typename G::Tangent;
  using Jac = Eigen::Matrix<T, G::DoF, G::DoF>;
  using std::isfinite;
  G mu;
  AverageError e = karcher_start(n, get, w, mu);
  if (e != AverageError::Ok) return e;
  out.iterations = 0;
  out.last_step = T(0);
  for (int it = 0; it < opt.max_iterations; ++it) {
    const G mu_inv = mu.inverse();
    Tangent sum = Tangent::Zero();
    Jac jac = Jac::Zero();
    T total = T(0);
    for (std::size_t i = 0; i < n; ++i) {
      const T wi = w.empty() ? T(1) : w[i];
      const Tangent r = (mu_inv * get(i)).log();
      sum += wi * r;
      jac += wi * G::left_jacobian_inverse(r);
      total += wi;
    }
    Tangent tau = jac.partialPivLu().solve(sum);
    // A singular Jacobian sum falls back to the plain barycentre (gradient) step.
    if (!tau.allFinite()) tau = sum / total;
    if (!tau.allFinite()) return AverageError::NoConvergence;
    mu = mu * G::exp(tau);
    mu.normalize();
    out.iterations = it + 1;
    out.last_step = tau.norm();
    if (out.last_step <= opt.tolerance) {
      out.mean = mu;
      return AverageError::Ok;
    }
  }
  out.mean = mu;
  return AverageError::NoConvergence;
}

/// Column i of a 4xN quaternion array as a 4-vector.
template <class D>
auto quaternion_column(const Eigen::MatrixBase<D>& q) {
  static_assert(D::RowsAtCompileTime == 4, "a batch of rotations is a 4 x N array (x, y, z, w)");
  return [&q](std::size_t i) {
    return Vector4<typename D::Scalar>(q.col(static_cast<Eigen::Index>(i)));
  };
}

/// Column i of a 4xN quaternion array as an SO3 (normalised; a zero or non-finite column is
/// rejected before by chordal_mean, which karcher_mean runs first).
template <class D>
auto rotation_column(const Eigen::MatrixBase<D>& q) {
  using T = typename D::Scalar;
  return [&q](std::size_t i) {
    Vector4<T> c = q.col(static_cast<Eigen::Index>(i));
    return so3_from_unit(Vector4<T>(c / c.norm()));
  };
}

}  // namespace detail

/// The chordal L2 mean of rotations with optional non-negative weights (empty: all equal):
/// the rotation R minimising sum w_i |R - R_i|_F^2, i.e. the eigenvector of the largest
/// eigenvalue of sum w_i q_i q_i^T (Markley et al. 2007; SciPy's Rotation.mean), independent
/// of the sign of each quaternion. Returned with w >= 0. Throws std::invalid_argument for no
/// rotations, a weight count other than 0 or N, a negative or non-finite weight, all weights
/// zero; std::domain_error when the mean is not unique (the largest eigenvalue is double).
template <class T>
SO3<T> mean(const std::vector<SO3<T>>& rotations, const std::vector<T>& weights = {}) {
  Vector4<T> q;
  const auto e = detail::chordal_mean(
      rotations.size(), [&](std::size_t i) { return Vector4<T>(rotations[i].coeffs()); }, weights,
      q);
  if (e != detail::AverageError::Ok)
    detail::raise_average_error<T>(e, "mean", rotations.size(), weights.size());
  return detail::so3_from_unit(q);
}

/// mean of the rotations in the columns of a 4 x N array of quaternions (x, y, z, w; the
/// batch layout), each normalised first; a zero or non-finite column is std::invalid_argument.
template <class D>
SO3<typename D::Scalar> mean(const Eigen::MatrixBase<D>& quaternions,
                             const std::vector<typename D::Scalar>& weights = {}) {
  using T = typename D::Scalar;
  Vector4<T> q;
  const auto n = static_cast<std::size_t>(quaternions.cols());
  const auto e = detail::chordal_mean(n, detail::quaternion_column(quaternions), weights, q);
  if (e != detail::AverageError::Ok) detail::raise_average_error<T>(e, "mean", n, weights.size());
  return detail::so3_from_unit(q);
}

/// mean without exceptions: empty for the input that mean rejects.
template <class T>
std::optional<SO3<T>> try_mean(const std::vector<SO3<T>>& rotations,
                               const std::vector<T>& weights = {}) noexcept {
  Vector4<T> q;
  if (detail::chordal_mean(
          rotations.size(), [&](std::size_t i) { return Vector4<T>(rotations[i].coeffs()); },
          weights, q) != detail::AverageError::Ok)
    return std::nullopt;
  return detail::so3_from_unit(q);
}

/// try_mean of a 4 x N quaternion array.
template <class D>
std::optional<SO3<typename D::Scalar>> try_mean(
    const Eigen::MatrixBase<D>& quaternions,
    const std::vector<typename D::Scalar>& weights = {}) noexcept {
  using T = typename D::Scalar;
  Vector4<T> q;
  if (detail::chordal_mean(static_cast<std::size_t>(quaternions.cols()),
                           detail::quaternion_column(quaternions), weights,
                           q) != detail::AverageError::Ok)
    return std::nullopt;
  return detail::so3_from_unit(q);
}

/// The geodesic (Karcher) mean of elements of SO3 or SE3 with optional non-negative weights:
/// the mu solving sum w_i log(mu^-1 X_i) = 0 (right tangent, rigid's log), found by Newton's
/// method from the chordal mean (SE3: with the weighted mean translation). On SO3 it is the
/// Riemannian mean minimising sum w_i distance(mu, R_i)^2; on SE3 the bi-invariant group mean
/// (Arsigny & Pennec): both satisfy mean(A X_i B) = A mean(X_i) B. Throws as mean for bad
/// input, and std::domain_error when Newton's method does not converge within
/// options.max_iterations (elements too spread, e.g. near half turns in all directions).
template <class G>
KarcherResult<G> karcher_mean(const std::vector<G>& elements,
                              const std::vector<typename G::Scalar>& weights = {},
                              const KarcherOptions<typename G::Scalar>& options = {}) {
  KarcherResult<G> r;
  const auto e = detail::karcher_mean<G>(
      elements.size(), [&](std::size_t i) -> const G& { return elements[i]; }, weights, options, r);
  if (e != detail::AverageError::Ok)
    detail::raise_average_error<typename G::Scalar>(e, "karcher_mean", elements.size(),
                                                    weights.size());
  return r;
}

/// karcher_mean of the rotations in the columns of a 4 x N quaternion array (x, y, z, w).
template <class D>
KarcherResult<SO3<typename D::Scalar>> karcher_mean(
    const Eigen::MatrixBase<D>& quaternions, const std::vector<typename D::Scalar>& weights = {},
    const KarcherOptions<typename D::Scalar>& options = {}) {
  using T = typename D::Scalar;
  KarcherResult<SO3<T>> r;
  const auto n = static_cast<std::size_t>(quaternions.cols());
  const auto e =
      detail::karcher_mean<SO3<T>>(n, detail::rotation_column(quaternions), weights, options, r);
  if (e != detail::AverageError::Ok)
    detail::raise_average_error<T>(e, "karcher_mean", n, weights.size());
  return r;
}

/// karcher_mean without exceptions: empty for the input that karcher_mean rejects or when it
/// does not converge.
template <class G>
std::optional<KarcherResult<G>> try_karcher_mean(
    const std::vector<G>& elements, const std::vector<typename G::Scalar>& weights = {},
    const KarcherOptions<typename G::Scalar>& options = {}) noexcept {
  KarcherResult<G> r;
  if (detail::karcher_mean<G>(
          elements.size(), [&](std::size_t i) -> const G& { return elements[i]; }, weights, options,
          r) != detail::AverageError::Ok)
    return std::nullopt;
  return r;
}

/// try_karcher_mean of a 4 x N quaternion array.
template <class D>
std::optional<KarcherResult<SO3<typename D::Scalar>>> try_karcher_mean(
    const Eigen::MatrixBase<D>& quaternions, const std::vector<typename D::Scalar>& weights = {},
    const KarcherOptions<typename D::Scalar>& options = {}) noexcept {
  using T = typename D::Scalar;
  KarcherResult<SO3<T>> r;
  if (detail::karcher_mean<SO3<T>>(static_cast<std::size_t>(quaternions.cols()),
                                   detail::rotation_column(quaternions), weights, options,
                                   r) != detail::AverageError::Ok)
    return std::nullopt;
  return r;
}

/// @}

}  // namespace rigid
