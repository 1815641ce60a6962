/// @file
/// rigid — alignment: the rigid motion (Kabsch) or similarity (Umeyama) that best maps one
/// point set onto another, and the rotation that best maps one set of vectors onto another
/// (Wahba's problem, with SciPy's Rotation.align_vectors semantics).
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "rigid/common.hpp"
#include "rigid/se3.hpp"
#include "rigid/sim3.hpp"
#include "rigid/so3.hpp"

namespace rigid {

/// @addtogroup algorithms
/// @{

/// A 3 x N array of points or vectors, one per column.
template <class T>
using Matrix3X = Eigen::Matrix<T, 3, Eigen::Dynamic>;

/// The result of align_points: `pose` (and `scale`, 1 without scaling) with
/// b_i ~ scale R a_i + t, the weighted residual RMS, and how well the rotation is determined.
template <class T>
struct AlignPointsResult {
  /// (R, t) of b_i ~ scale R a_i + t.
  SE3<T> pose;
  /// The scale; 1 for the rigid fit.
  T scale = T(1);
  /// The same fit as one similarity (R, t, scale): b_i ~ sim3 * a_i. Its scale is positive
  /// unless the points of b coincide (then 0, and the Sim3 is not a valid element).
  Sim3<T> sim3;
  /// sqrt(sum w_i |scale R a_i + t - b_i|^2 / sum w_i), from the residuals themselves.
  T rms = T(0);
  /// Rank of the centred cross-covariance: 3 (or 2, planar) determine R; 1 (collinear points)
  /// leaves the rotation about `null_direction` free; 0 (coincident points) leaves all of R free.
  int rank = 3;
  /// For rank 1, the unit axis (in b's frame) about which R can turn without changing the
  /// fit; zero otherwise.
  Vector3<T> null_direction = Vector3<T>::Zero();
  /// True when the rotation is not unique (rank < 2); R is then the documented choice (the
  /// minimal rotation of the line of a onto that of b; the identity for rank 0).
  bool degenerate() const noexcept { return rank < 2; }
};

/// The result of align_vectors: the rotation R with a_i ~ R b_i, SciPy's root-sum-square
/// distance and sensitivity matrix, and how well R is determined.
template <class T>
struct AlignVectorsResult {
  /// R with a_i ~ R b_i (maps b's frame into a's).
  SO3<T> rotation;
  /// sqrt(sum w_i |a_i - R b_i|^2), from the residuals themselves.
  T rssd = T(0);
  /// SciPy's sensitivity: mean(w) / zeta (kappa I + B B^T), with B = sum w_i a_i b_i^T and its
  /// sign-corrected singular values s: zeta = (s0 + s1)(s1 + s2)(s2 + s0),
  /// kappa = s0 s1 + s1 s2 + s2 s0 (Markley & Crassidis, "Fundamentals of Spacecraft Attitude
  /// Determination and Control", 2014). The covariance of the rotation error (radians^2)
  /// times the measurement variance; infinite when rank < 2.
  Matrix3<T> sensitivity = Matrix3<T>::Zero();
  /// Rank of B: 2 or 3 determine R; 1 (one vector, or all parallel) leaves the rotation about
  /// `null_direction` free; 0 (no non-zero weighted vector).
  int rank = 3;
  /// For rank 1, the unit axis in a's frame about which R can turn; zero otherwise.
  Vector3<T> null_direction = Vector3<T>::Zero();
  /// True when the rotation is not unique (rank < 2): R is then the minimal rotation carrying
  /// the b direction onto the a direction.
  bool degenerate() const noexcept { return rank < 2; }
};

namespace detail {

/// The rotation of Wahba's problem: R maximising trace(R^T H) for a 3x3 H = sum w_i y_i x_i^T
/// (so that R x_i ~ y_i). With H = U S V^T, R = U diag(1, 1, d) V^T, d = det(U V^T) = +-1:
/// the reflection case (d = -1) flips the least singular direction (Kabsch). `s` returns the
/// sign-corrected singular values (s2 times d). Rank below 2 (s1 <= sqrt(eps) s0: the rotation
/// about the line is determined to no better than that) gives the minimal rotation of the
/// line's x direction onto its y direction and `null` the y direction; rank 0 the identity.
template <class T>
SO3<T> wahba_rotation(const Matrix3<T>& h, Vector3<T>& s, int& rank, Vector3<T>& null) {
  const Eigen::JacobiSVD<Matrix3<T>> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Matrix3<T>& u = svd.matrixU();
  const Matrix3<T>& v = svd.matrixV();
  s = svd.singularValues();
  null.setZero();
  const T tol = default_tolerance<T>();
  using std::isfinite;
  if (!(s(0) > T(0)) || !isfinite(s(0))) {
    rank = 0;
    return SO3<T>::identity();
  }
  rank = s(1) > tol * s(0) ? (s(2) > tol * s(0) ? 3 : 2) : 1;
  if (rank == 1) {
    // H v0 = s0 u0 with s0 > 0: the best rotation carries v0 onto u0; any turn about u0 after
    // it fits as well.
    null = u.col(0);
    return SO3<T>::from_two_vectors(v.col(0), u.col(0));
  }
  const T d = u.determinant() * v.determinant() < T(0) ? T(-1) : T(1);
  s(2) *= d;
  Matrix3<T> ud = u;
  ud.col(2) *= d;
  return SO3<T>::from_matrix_unchecked(ud * v.transpose());
}

/// Wahba's rotation without an SVD, for the well-posed case (Horn 1987, with the eigenvalue
/// by Newton's method as in Theobald's QCP, 2005): R maximising trace(R^T H) is the rotation
/// of the unit eigenvector q = (w, x, y, z) of the largest eigenvalue l of Horn's traceless
/// symmetric 4x4 matrix N(H), and l = s0 + s1 + d s2 (the sign-corrected singular values of
/// wahba_rotation). The characteristic polynomial of N is l^4 - 2 |H|_F^2 l^2 - 8 det(H) l +
/// det(N); Newton's method from the bound sqrt(3) |H|_F descends monotonically to its largest
/// root, and q is the largest column of adj(N - l I) = prod_(j != 1) (l_j - l) q q^T. Returns
/// false, leaving the case to wahba_rotation, when that product is below cbrt(eps) (2 l)^3: the
/// relative gap 1/k is then below cbrt(eps), where one Rayleigh-quotient step no longer brings
/// the eigenvector to eps k (the case includes a (nearly) double eigenvalue, a rotation that is
/// (nearly) not unique).
template <class T>
bool horn_rotation(const Matrix3<T>& h, SO3<T>& r, T& l) noexcept {
  using std::abs;
  using std::sqrt;
  // S = H^T in Horn's notation: S_ab = sum x_a y_b for R x ~ y.
  const T sxx = h(0, 0), sxy = h(1, 0), sxz = h(2, 0);
  const T syx = h(0, 1), syy = h(1, 1), syz = h(2, 1);
  const T szx = h(0, 2), szy = h(1, 2), szz = h(2, 2);
  Matrix4<T> n;
  n << sxx + syy + szz, syz - szy, szx - sxz, sxy - syx,  //
      syz - szy, sxx - syy - szz, sxy + syx, szx + sxz,   //
      szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy,  //
      sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz;
  const T f2 = h.squaredNorm();
  if (!(f2 > T(0)) || !(f2 < std::numeric_limits<T>::infinity())) return false;
  const T c2 = T(-2) * f2;
  const T c1 = T(-8) * h.determinant();
  const T c0 = n.determinant();
  l = sqrt(T(3) * f2);
  for (int it = 0; it < 64; ++it) {
    const T l2 = l * l;
    const T p = (l2 + c2) * l2 + c1 * l + c0;
    const T dp = T(4) * l2 * l + T(2) * c2 * l + c1;
    if (!(dp > T(0))) break;
    const T step = p / dp;
    l -= step;
    if (abs(step) <= T(4) * epsilon<T>() * l) break;
  }
  // adj(A) = kappa q q^T with kappa = prod (l_j - l): its largest diagonal entry (a principal
  // 3x3 minor) marks the largest |q_j|, and its column j holds the cofactors C_ij =
  // (-1)^(i+j) M_ij (M_ij: the minor without row i and column j; A is symmetric).
  static constexpr int rest[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  const auto adjugate_column = [&n](T lambda, Vector4<T>& col) {
    using std::abs;
    const Matrix4<T> a = n - lambda * Matrix4<T>::Identity();
    const auto minor = [&a](int i, int j) {
      const int* r3 = rest[i];
      const int* c3 = rest[j];
      return a(r3[0], c3[0]) *
                 (a(r3[1], c3[1]) * a(r3[2], c3[2]) - a(r3[1], c3[2]) * a(r3[2], c3[1])) -
             a(r3[0], c3[1]) *
                 (a(r3[1], c3[0]) * a(r3[2], c3[2]) - a(r3[1], c3[2]) * a(r3[2], c3[0])) +
             a(r3[0], c3[2]) *
                 (a(r3[1], c3[0]) * a(r3[2], c3[1]) - a(r3[1], c3[1]) * a(r3[2], c3[0]));
    };
    int jmax = 0;
    T dmax = T(0);
    for (int j = 0; j < 4; ++j) {
      const T d = abs(minor(j, j));
      if (d > dmax) {
        dmax = d;
        jmax = j;
      }
    }
    for (int i = 0; i < 4; ++i) col(i) = ((i + jmax) % 2 ? T(-1) : T(1)) * minor(i, jmax);
  };
  Vector4<T> best;
  adjugate_column(l, best);
  const T best2 = best.squaredNorm();
  // |column| = |prod (l_j - l)| |q_j| with max_j |q_j| >= 1/2; the other l_j lie within 2 l,
  // so the column's norm over (2 l)^3 bounds the relative gap 1 / k = (l - l_2) / (2 l).
  const T scale = T(2) * l;
  using std::cbrt;
  if (!(l > T(0)) || !(sqrt(best2) > T(0.5) * cbrt(epsilon<T>()) * scale * scale * scale))
    return false;
  best /= sqrt(best2);
  // The root of the quartic carries an error of eps |N| / gap (its derivative at l is
  // kappa = prod (l_j - l)), and the adjugate column turns by that error over the gap again:
  // eps |N|^2 / gap^2. The Rayleigh quotient of the column is accurate to the square of the
  // column's error, so the column recomputed from it is determined to eps |N| / gap, what the
  // eigenvector's conditioning allows.
  const T rayleigh = best.dot(n * best);
  if (rayleigh > T(0)) {
    Vector4<T> refined;
    adjugate_column(rayleigh, refined);
    const T refined2 = refined.squaredNorm();
    if (refined2 > T(0) && refined2 < std::numeric_limits<T>::infinity()) {
      l = rayleigh;
      best = refined / sqrt(refined2);
    }
  }
  if (best(0) < T(0)) best = -best;
  r = SO3<T>::from_quaternion_unchecked(
      Quaternion<T>::from_wxyz(best(0), best(1), best(2), best(3)));
  return true;
}

/// Checks the inputs of an alignment: equal column counts, no weights or one finite
/// non-negative weight per column; returns an empty string or what is wrong.
template <class T>
std::string check_alignment(Eigen::Index na, Eigen::Index nb, const std::vector<T>& w) {
  using std::isfinite;
  if (na != nb)
    return "expected a and b with the same number of columns, got " + std::to_string(na) + " and " +
           std::to_string(nb);
  if (na == 0) return "expected at least one column, got none";
  if (!w.empty() && static_cast<Eigen::Index>(w.size()) != na)
    return "expected no weights or one per column (" + std::to_string(na) + "), got " +
           std::to_string(w.size());
  T total = T(0);
  for (const T& wi : w) {
    if (!isfinite(wi) || wi < T(0)) return "expected finite non-negative weights";
    total += wi;
  }
  if (!w.empty() && !(total > T(0))) return "expected a positive total weight, got all zero";
  return {};
}

template <class T>
using Points = Eigen::Ref<const Matrix3X<T>>;

/// The weighted Kabsch/Umeyama fit of b_i ~ s R a_i + t (input already checked). Two passes
/// for the fit (the weighted centroids, then the centred cross-covariance, so 1e6-scale
/// coordinates lose nothing to cancellation) and one for the residuals.
template <class T>
AlignPointsResult<T> align_points(const Points<T>& a, const Points<T>& b, const std::vector<T>& w,
                                  bool with_scale) {
  const Eigen::Index n = a.cols();
  const bool weighted = !w.empty();
  T total = T(0);
  Vector3<T> ma = Vector3<T>::Zero();
  Vector3<T> mb = Vector3<T>::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const T wi = weighted ? w[static_cast<std::size_t>(i)] : T(1);
    ma += wi * a.col(i);
    mb += wi * b.col(i);
    total += wi;
  }
  ma /= total;
  mb /= total;
  Matrix3<T> h = Matrix3<T>::Zero();
  T var_a = T(0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const T wi = weighted ? w[static_cast<std::size_t>(i)] : T(1);
    const Vector3<T> da = a.col(i) - ma;
    const Vector3<T> db = wi * (b.col(i) - mb);
    h.noalias() += db * da.transpose();
    var_a += wi * da.squaredNorm();
  }
  AlignPointsResult<T> r;
  SO3<T> rot;
  T trace_ds;
  if (!horn_rotation(h, rot, trace_ds)) {
    Vector3<T> s;
    rot = wahba_rotation(h, s, r.rank, r.null_direction);
    trace_ds = s(0) + s(1) + s(2);
  } else {
    using std::abs;
    const T f = h.norm();
    r.rank = abs(h.determinant()) > default_tolerance<T>() * f * f * f ? 3 : 2;
  }
  if (with_scale && var_a > T(0)) r.scale = trace_ds / var_a;
  const Matrix3<T> sr = r.scale * rot.matrix();
  const Vector3<T> t = mb - sr * ma;
  r.pose = SE3<T>(rot, t);
  r.sim3 = Sim3<T>(rot, t, r.scale);
  T sum2 = T(0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const T wi = weighted ? w[static_cast<std::size_t>(i)] : T(1);
    sum2 += wi * (sr * a.col(i) + t - b.col(i)).squaredNorm();
  }
  using std::sqrt;
  r.rms = sqrt(sum2 / total);
  return r;
}

/// Wahba's problem with SciPy's semantics (input already checked).
template <class T>
AlignVectorsResult<T> align_vectors(const Points<T>& a, const Points<T>& b,
                                    const std::vector<T>& w) {
  const Eigen::Index n = a.cols();
  const bool weighted = !w.empty();
  Matrix3<T> h = Matrix3<T>::Zero();
  T total = T(0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const T wi = weighted ? w[static_cast<std::size_t>(i)] : T(1);
    h.noalias() += (wi * a.col(i)) * b.col(i).transpose();
    total += wi;
  }
  AlignVectorsResult<T> r;
  Vector3<T> s;
  r.rotation = wahba_rotation(h, s, r.rank, r.null_direction);
  const Matrix3<T> m = r.rotation.matrix();
  T sum2 = T(0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const T wi = weighted ? w[static_cast<std::size_t>(i)] : T(1);
    sum2 += wi * (a.col(i) - m * b.col(i)).squaredNorm();
  }
  using std::sqrt;
  r.rssd = sqrt(sum2);
  if (r.rank < 2) {
    r.sensitivity.setConstant(std::numeric_limits<T>::infinity());
  } else {
    const T zeta = (s(0) + s(1)) * (s(1) + s(2)) * (s(2) + s(0));
    const T kappa = s(0) * s(1) + s(1) * s(2) + s(2) * s(0);
    r.sensitivity = (total / T(n)) / zeta * (kappa * Matrix3<T>::Identity() + h * h.transpose());
  }
  return r;
}

[[noreturn]] inline EIGEN_DONT_INLINE void raise_alignment(const char* fn, const std::string& what,
                                                           bool domain) {
  const std::string m = std::string("rigid::") + fn + ": " + what;
  if (domain) RIGID_THROW(std::domain_error, m);
  RIGID_THROW(std::invalid_argument, m);
}

/// The degenerate-geometry message of align_points / align_vectors.
inline std::string degenerate_message(int rank, const char* what) {
  return std::string("the rotation is not unique: the ") + what +
         (rank == 0 ? " coincide (rank 0)" : " are collinear (rank 1)") +
         "; expected at least two independent directions (try_ returns the flagged result)";
}

}  // namespace detail

/// The rigid motion T = (R, t) minimising sum w_i |R a_i + t - b_i|^2 over the columns of the
/// 3 x N arrays a and b (Kabsch, with the reflection case: R is always a rotation, det +1);
/// with `with_scale` the similarity b_i ~ s R a_i + t (Umeyama 1991: s = trace(D S) / sum w_i
/// |a_i - mean a|^2). Same result as Eigen::umeyama(a, b, with_scale). Weights optional
/// (empty: all 1), finite and non-negative. Throws std::invalid_argument for mismatched
/// column counts, no columns, a bad weight count or weight; std::domain_error when the
/// rotation is not unique (fewer than 2 independent directions: collinear or coincident
/// points, e.g. fewer than 3 points). Planar sets (rank 2) are well-posed.
template <class DA, class DB>
AlignPointsResult<typename DA::Scalar> align_points(
    const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b,
    const std::vector<typename DA::Scalar>& weights = {}, bool with_scale = false) {
  using T = typename DA::Scalar;
  const std::string bad = detail::check_alignment(a.cols(), b.cols(), weights);
  if (!bad.empty()) detail::raise_alignment("align_points", bad, false);
  auto r = detail::align_points<T>(a, b, weights, with_scale);
  if (r.degenerate())
    detail::raise_alignment("align_points", detail::degenerate_message(r.rank, "points"), true);
  return r;
}

/// align_points without exceptions: empty for the input align_points rejects with
/// std::invalid_argument; a degenerate geometry is returned with `rank` < 2 and
/// `null_direction` set instead of throwing.
template <class DA, class DB>
std::optional<AlignPointsResult<typename DA::Scalar>> try_align_points(
    const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b,
    const std::vector<typename DA::Scalar>& weights = {}, bool with_scale = false) {
  using T = typename DA::Scalar;
  if (!detail::check_alignment(a.cols(), b.cols(), weights).empty()) return std::nullopt;
  return detail::align_points<T>(a, b, weights, with_scale);
}

/// Wahba's problem as SciPy's Rotation.align_vectors(a, b, weights): the rotation R
/// minimising sum w_i |a_i - R b_i|^2 (R maps the b vectors onto the a vectors), its rssd and
/// sensitivity matrix. Two independent vectors determine R exactly; one vector (or all
/// parallel) gives the minimal rotation of b onto a with `rank` 1 and the free axis in
/// `null_direction`. Throws std::invalid_argument for mismatched counts, no vectors, a bad
/// weight; std::domain_error when no weighted vector is non-zero (rank 0).
template <class DA, class DB>
AlignVectorsResult<typename DA::Scalar> align_vectors(
    const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b,
    const std::vector<typename DA::Scalar>& weights = {}) {
  using T = typename DA::Scalar;
  const std::string bad = detail::check_alignment(a.cols(), b.cols(), weights);
  if (!bad.empty()) detail::raise_alignment("align_vectors", bad, false);
  auto r = detail::align_vectors<T>(a, b, weights);
  if (r.rank == 0)
    detail::raise_alignment("align_vectors", detail::degenerate_message(0, "vectors"), true);
  return r;
}

/// align_vectors without exceptions: empty for invalid input; rank 0 is returned flagged.
template <class DA, class DB>
std::optional<AlignVectorsResult<typename DA::Scalar>> try_align_vectors(
    const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b,
    const std::vector<typename DA::Scalar>& weights = {}) {
  using T = typename DA::Scalar;
  if (!detail::check_alignment(a.cols(), b.cols(), weights).empty()) return std::nullopt;
  return detail::align_vectors<T>(a, b, weights);
}

/// @}

}  // namespace rigid
