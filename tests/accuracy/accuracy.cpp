// rigid — the accuracy table: every kernel, swept over its domain with dense
// sampling near the hard places, measured in ulp against a 113-bit reference
// (boost::multiprecision::cpp_bin_float_quad).
//
// Method. Inputs are generated in the target precision T (double or float): constructed in
// double or in the reference type and rounded to T. Those T values are the input; they are
// converted exactly to the reference type, and the reference output is computed from them by
// independent closed forms in the reference type (Rodrigues with its own sin/cos, atan2
// formulas, products of elementary rotations, ...; series only where a closed form cancels,
// summed until the terms are below 2^-113). Nothing in the reference calls rigid, so a wrong
// convention or a lost digit in rigid shows up as a large error.
//
// Error in ulp, normwise: for an output block y (a quaternion, a 3-vector, a 3x3 matrix, an
// SE3 translation) with reference r, err = max_i |y_i - r_i| / (eps_T * max_i |r_i|), eps_T =
// 2^-52 (double) or 2^-23 (float). One "ulp" is thus eps times the largest reference entry
// (between 1 and 2 ulp of that entry); tiny entries of a block are measured against the
// block's scale, which is the accuracy a normwise-stable algorithm can promise. An SE3
// result has two blocks (rotation and translation, or w and v): the larger error is
// reported. Where the output is not unique, what is unique is measured:
// - quaternions (q and -q are one rotation): compared up to sign;
// - Euler angles (matrix/quaternion -> angles): the rotation rebuilt in the reference type
//   from the returned angles against the input rotation (backward error); in addition the
//   angles must be principal and, at the lock (returned be within lock_tolerance()), ga must
//   be 0 — a violation counts as an infinite error;
// - from_matrix (and the Euler rebuild): the input matrix, an exact rotation rounded to T, is
//   not exactly orthogonal; the reference is the rotation nearest to it (polar factor);
// - log at exactly pi (w = 0): the reference applies the documented axis sign (the first
//   non-zero component positive), so it is compared as is;
// - slerp/interpolate of two rotations a half turn apart to rounding (|d.w| <= 4 eps for
//   d = a* b): either arc is a correct answer, the nearer one is taken.
//
// Which reference: every double/float row uses the independent closed forms. rigid's own
// templates are instantiated with the 113-bit type only where they are precision-independent
// (no fixed-degree series, no long double constants: SO3::matrix, Shepperd's from_matrix,
// Euler::matrix and to_quaternion of all 12 sequences): the "self-check" rows compare them
// with the independent forms in the 113-bit ulp. exp, log and the Jacobians use Taylor
// polynomials of fixed degree with long double coefficients (detail/math.hpp) and pi<T>()
// is a long double literal, so their 113-bit instantiations are only ~64-bit accurate and
// are not used as references.
//
// Usage: rigid_accuracy [--scale K] [--verbose]. K multiplies every sample count (default 1;
// the environment variable RIGID_ACCURACY_SCALE does the same), --verbose prints one row per
// Euler sequence instead of one per direction. Exit status 1 when a row exceeds its bound.

#include <algorithm>
#include <array>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#if __has_include("rigid/batch.hpp")
#include "rigid/batch.hpp"
#define RIGID_ACCURACY_HAVE_BATCH 1
#else
#define RIGID_ACCURACY_HAVE_BATCH 0
#endif
#include "rigid/euler.hpp"
#include "rigid/quaternion.hpp"
#include "rigid/se2.hpp"
#include "rigid/se23.hpp"
#include "rigid/se3.hpp"
#include "rigid/sim3.hpp"
#include "rigid/so2.hpp"
#include "rigid/so3.hpp"

namespace {

// ---------------------------------------------------------------------------------------------
// The reference type and its small linear algebra (no Eigen: independent of rigid's code).
// ---------------------------------------------------------------------------------------------
using R = boost::multiprecision::cpp_bin_float_quad;  // 113-bit significand
using V3 = std::array<R, 3>;
using Q4 = std::array<R, 4>;  // (x, y, z, w), rigid's storage order
using M3 = std::array<R, 9>;  // row-major

const R& pi_r() {
  static const R p = R(4) * boost::multiprecision::atan(R(1));
  return p;
}

R sq(const R& a) { return a * a; }
R norm3(const V3& v) { return boost::multiprecision::sqrt(sq(v[0]) + sq(v[1]) + sq(v[2])); }
V3 scale3(const R& k, const V3& v) { return {k * v[0], k * v[1], k * v[2]}; }

M3 mul(const M3& a, const M3& b) {
  M3 c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R s = 0;
      for (int k = 0; k < 3; ++k) s += a[size_t(3 * i + k)] * b[size_t(3 * k + j)];
      c[size_t(3 * i + j)] = s;
    }
  return c;
}
M3 transpose(const M3& a) { return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]}; }
M3 identity3() { return {1, 0, 0, 0, 1, 0, 0, 0, 1}; }
M3 hat_r(const V3& w) { return {0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0}; }
V3 mulv(const M3& m, const V3& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}
// I + a hat(w) + b hat(w)^2.
M3 poly_hat(const V3& w, const R& a, const R& b) {
  const M3 k = hat_r(w);
  const M3 k2 = mul(k, k);
  M3 out = identity3();
  for (size_t i = 0; i < 9; ++i) out[i] += a * k[i] + b * k2[i];
  return out;
}

// Hamilton product of (x, y, z, w) quaternions.
Q4 qmul(const Q4& a, const Q4& b) {
  return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
          a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
          a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
}
Q4 qconj(const Q4& q) { return {-q[0], -q[1], -q[2], q[3]}; }
Q4 qnormalized(const Q4& q) {
  const R n = boost::multiprecision::sqrt(sq(q[0]) + sq(q[1]) + sq(q[2]) + sq(q[3]));
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

// The rotation matrix of the rotation represented by q (any non-zero norm): the homogeneous
// form divided by |q|^2.
M3 matrix_of(const Q4& q) {
  const R x = q[0], y = q[1], z = q[2], w = q[3];
  const R n2 = x * x + y * y + z * z + w * w;
  return {(w * w + x * x - y * y - z * z) / n2,
          2 * (x * y - w * z) / n2,
          2 * (x * z + w * y) / n2,
          2 * (x * y + w * z) / n2,
          (w * w - x * x + y * y - z * z) / n2,
          2 * (y * z - w * x) / n2,
          2 * (x * z - w * y) / n2,
          2 * (y * z + w * x) / n2,
          (w * w - x * x - y * y + z * z) / n2};
}

// The unit quaternion of an exact rotation matrix (largest pivot; exact orthogonality makes
// the pivot choice immaterial).
Q4 quaternion_of(const M3& m) {
  using boost::multiprecision::sqrt;
  const R t = m[0] + m[4] + m[8];
  Q4 q;
  if (t >= m[0] && t >= m[4] && t >= m[8]) {
    const R s = 2 * sqrt(1 + t);
    q = {(m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s, s / 4};
  } else if (m[0] >= m[4] && m[0] >= m[8]) {
    const R s = 2 * sqrt(1 + m[0] - m[4] - m[8]);
    q = {s / 4, (m[1] + m[3]) / s, (m[2] + m[6]) / s, (m[7] - m[5]) / s};
  } else if (m[4] >= m[8]) {
    const R s = 2 * sqrt(1 - m[0] + m[4] - m[8]);
    q = {(m[1] + m[3]) / s, s / 4, (m[5] + m[7]) / s, (m[2] - m[6]) / s};
  } else {
    const R s = 2 * sqrt(1 - m[0] - m[4] + m[8]);
    q = {(m[2] + m[6]) / s, (m[5] + m[7]) / s, s / 4, (m[3] - m[1]) / s};
  }
  return qnormalized(q);
}

M3 inverse3(const M3& m) {
  const R c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8],
          c02 = m[3] * m[7] - m[4] * m[6];
  const R det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  return {c00 / det, (m[2] * m[7] - m[1] * m[8]) / det, (m[1] * m[5] - m[2] * m[4]) / det,
          c01 / det, (m[0] * m[8] - m[2] * m[6]) / det, (m[2] * m[3] - m[0] * m[5]) / det,
          c02 / det, (m[1] * m[6] - m[0] * m[7]) / det, (m[0] * m[4] - m[1] * m[3]) / det};
}

// The rotation nearest to a nearly orthogonal M (its polar factor): Newton's iteration
// X <- (X + X^-T)/2 converges quadratically; from |M^T M - I| ~ 1e-16 four steps reach 2^-113.
M3 nearest_rotation(const M3& m) {
  M3 x = m;
  for (int it = 0; it < 4; ++it) {
    const M3 y = transpose(inverse3(x));
    for (size_t i = 0; i < 9; ++i) x[i] = (x[i] + y[i]) / 2;
  }
  return x;
}

// ---------------------------------------------------------------------------------------------
// Reference kernels (independent closed forms in R).
// ---------------------------------------------------------------------------------------------

// exp(w) as the unit quaternion (sin(t/2) w/t, cos(t/2)), t = |w|.
Q4 ref_exp(const V3& w) {
  using boost::multiprecision::cos;
  using boost::multiprecision::sin;
  const R t = norm3(w);
  if (t == 0) return {0, 0, 0, 1};
  const R k = sin(t / 2) / t;
  return {k * w[0], k * w[1], k * w[2], cos(t / 2)};
}

// log of the rotation of q (any norm): 2 atan2(|v|, |w|) times the unit axis, with the sign
// that makes w > 0, or at w = 0 the first non-zero of x, y, z positive (rigid's documented
// choice at a half turn).
V3 ref_log(const Q4& q) {
  using boost::multiprecision::abs;
  using boost::multiprecision::atan2;
  const V3 v = {q[0], q[1], q[2]};
  const R n = norm3(v);
  if (n == 0) return {0, 0, 0};
  R sg = 1;
  if (q[3] < 0) sg = -1;
  if (q[3] == 0) {
    const R first = v[0] != 0 ? v[0] : (v[1] != 0 ? v[1] : v[2]);
    if (first < 0) sg = -1;
  }
  return scale3(sg * 2 * atan2(n, abs(q[3])) / n, v);
}

// (1 - cos t)/t^2 = sin(t/2)^2 / (t^2/2): no cancellation.
R coeff_a(const R& t) {
  using boost::multiprecision::sin;
  if (t == 0) return R(1) / 2;
  const R s = sin(t / 2);
  return 2 * s * s / (t * t);
}
// (t - sin t)/t^3: the series sum_k (-1)^k t^2k/(2k+3)! below t < 1 (summed to 2^-120),
// the closed form above (it cancels by at most t/(t - sin t) < 6.3, i.e. 3 of 34 digits).
R coeff_b(const R& t) {
  using boost::multiprecision::abs;
  using boost::multiprecision::sin;
  if (t < 1) {
    const R t2 = t * t;
    R term = R(1) / 6, sum = 0;
    for (int k = 0; k < 40 && term != 0; ++k) {
      sum += term;
      term *= -t2 / R((2 * k + 4) * (2 * k + 5));
      if (abs(term) < abs(sum) * R(1e-38)) break;
    }
    return sum;
  }
  return (t - sin(t)) / (t * t * t);
}
// (1 - (t/2) cot(t/2))/t^2: series 1/12 + t^2/720 + t^4/30240 + t^6/1209600 below t < 1e-6
// (remainder < t^8/4.7e7 < 1e-55), the closed form above (loses at most 12 of 34 digits).
R coeff_c(const R& t) {
  using boost::multiprecision::cos;
  using boost::multiprecision::sin;
  const R t2 = t * t;
  if (t < R(1e-6)) return R(1) / 12 + t2 / 720 + t2 * t2 / 30240 + t2 * t2 * t2 / 1209600;
  const R h = t / 2;
  return (1 - h * cos(h) / sin(h)) / t2;
}

M3 ref_jl(const V3& w) {
  const R t = norm3(w);
  return poly_hat(w, coeff_a(t), coeff_b(t));
}
M3 ref_jl_inv(const V3& w) {
  const R t = norm3(w);
  return poly_hat(w, R(-1) / 2, coeff_c(t));
}
V3 neg3(const V3& w) { return {-w[0], -w[1], -w[2]}; }

// Elementary rotations about axis a (0, 1, 2).
M3 elem_matrix(int a, const R& t) {
  using boost::multiprecision::cos;
  using boost::multiprecision::sin;
  const R c = cos(t), s = sin(t);
  if (a == 0) return {1, 0, 0, 0, c, -s, 0, s, c};
  if (a == 1) return {c, 0, s, 0, 1, 0, -s, 0, c};
  return {c, -s, 0, s, c, 0, 0, 0, 1};
}
Q4 elem_quat(int a, const R& t) {
  using boost::multiprecision::cos;
  using boost::multiprecision::sin;
  Q4 q = {0, 0, 0, cos(t / 2)};
  q[size_t(a)] = sin(t / 2);
  return q;
}

// ---------------------------------------------------------------------------------------------
// Conversions between T and R, and the ulp measure.
// ---------------------------------------------------------------------------------------------
template <class T, int N>
std::array<R, size_t(N)> to_r(const Eigen::Matrix<T, N, 1>& v) {
  std::array<R, size_t(N)> out;
  for (int i = 0; i < N; ++i) out[size_t(i)] = R(v(i));
  return out;
}
template <class T>
M3 to_r(const rigid::Matrix3<T>& m) {
  M3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[size_t(3 * i + j)] = R(m(i, j));
  return out;
}
template <class T>
Q4 to_r(const rigid::Quaternion<T>& q) {
  return {R(q.x()), R(q.y()), R(q.z()), R(q.w())};
}
template <class T>
T to_t(const R& r) {
  if constexpr (std::is_same_v<T, R>) {
    return r;
  } else {
    return static_cast<T>(static_cast<long double>(r));  // rounding twice is harmless here
  }
}
template <class T>
rigid::Matrix3<T> to_t(const M3& m) {
  rigid::Matrix3<T> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = to_t<T>(m[size_t(3 * i + j)]);
  return out;
}
template <class T>
rigid::Quaternion<T> to_t(const Q4& q) {
  return rigid::Quaternion<T>::from_xyzw(to_t<T>(q[0]), to_t<T>(q[1]), to_t<T>(q[2]),
                                         to_t<T>(q[3]));
}
template <class T>
rigid::Vector3<T> to_t(const V3& v) {
  return rigid::Vector3<T>(to_t<T>(v[0]), to_t<T>(v[1]), to_t<T>(v[2]));
}

template <class T>
R eps_r() {
  return R(std::numeric_limits<T>::epsilon());
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// max_i |y_i - r_i| / (eps_T max_i |r_i|) (normwise ulp; see the header comment).
template <class T, size_t N>
double ulp_err(const std::array<R, N>& y, const std::array<R, N>& r) {
  using boost::multiprecision::abs;
  R d = 0, s = 0;
  for (size_t i = 0; i < N; ++i) {
    d = std::max(d, R(abs(y[i] - r[i])));
    s = std::max(s, R(abs(r[i])));
  }
  if (s == 0) s = 1;
  const double e = static_cast<double>(d / (s * eps_r<T>()));
  return std::isnan(e) ? kInf : e;
}
// Quaternions: up to sign.
template <class T>
double ulp_err_q(const Q4& y, const Q4& r) {
  const Q4 m = {-y[0], -y[1], -y[2], -y[3]};
  return std::min(ulp_err<T>(y, r), ulp_err<T>(m, r));
}

// SE3::exp's two blocks: the quaternion (up to sign) and the translation t = J_l(w) v. The
// translation is measured against max(|t|, |v|) (largest components): t sums terms of size
// up to |v|, and |J_l(w) v| >= |2 sin(|w|/2)/|w|| |v| shrinks to (2/pi) |v| at |w| = pi and
// to 0 at |w| = 2 pi k, where any rounding of the terms would read as an unbounded error
// relative to |t| alone (the conditioning of J_l, not the kernel).
const char* const kSe3ExpNearPiNote =
    "SE3::exp near |w| = pi, translation t = v + a w x v + b w x (w x v): at |w| ~ pi the "
    "terms have sizes |v|, 0.64 |v| and |v|; the cross products, the coefficients and the two "
    "sums each round, a worst case of about 7 eps |v| (measured at most 4.1 in 2.2 million "
    "samples, scalar and batch alike): bound 6";

template <class T>
double se3_exp_err(const Q4& q, const V3& t, const V3& v, const V3& w) {
  using boost::multiprecision::abs;
  const V3 tr = mulv(ref_jl(w), v);
  R d = 0, sc = 0;
  for (size_t i = 0; i < 3; ++i) {
    d = std::max(d, R(abs(t[i] - tr[i])));
    sc = std::max({sc, R(abs(tr[i])), R(abs(v[i]))});
  }
  if (sc == 0) sc = 1;
  const double et = static_cast<double>(d / (sc * eps_r<T>()));
  return std::max(ulp_err_q<T>(q, ref_exp(w)), std::isnan(et) ? kInf : et);
}

// ---------------------------------------------------------------------------------------------
// Sampling.
// ---------------------------------------------------------------------------------------------
using Rng = std::mt19937_64;

double uniform(Rng& g, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(g);
}
double log_uniform(Rng& g, double lo, double hi) {
  return std::exp(uniform(g, std::log(lo), std::log(hi)));
}
// A random unit axis in double.
std::array<double, 3> random_axis(Rng& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  double a = n(g), b = n(g), c = n(g);
  const double s = std::sqrt(a * a + b * b + c * c);
  return {a / s, b / s, c / s};
}
// The vector t * axis rounded to T; t is given in R so that t = pi - 1e-12 keeps its digits.
template <class T>
rigid::Vector3<T> vector_of_norm(Rng& g, const R& t) {
  const auto u = random_axis(g);
  return rigid::Vector3<T>(to_t<T>(t * R(u[0])), to_t<T>(t * R(u[1])), to_t<T>(t * R(u[2])));
}
// The unit quaternion of the rotation by angle t about a random axis, rounded to T, with a
// random overall sign (storage need not be canonical).
template <class T>
rigid::Quaternion<T> quaternion_of_angle(Rng& g, const R& t) {
  using boost::multiprecision::cos;
  using boost::multiprecision::sin;
  const auto u = random_axis(g);
  const R s = sin(t / 2), c = cos(t / 2);
  const R sg = uniform(g, 0, 1) < 0.5 ? R(-1) : R(1);
  return to_t<T>(Q4{sg * s * R(u[0]), sg * s * R(u[1]), sg * s * R(u[2]), sg * c});
}
// A random rotation quaternion (Haar), rounded to T, random sign.
template <class T>
rigid::Quaternion<T> random_quaternion(Rng& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  Q4 q = {R(n(g)), R(n(g)), R(n(g)), R(n(g))};
  return to_t<T>(qnormalized(q));
}

// ---------------------------------------------------------------------------------------------
// Formatting.
// ---------------------------------------------------------------------------------------------
std::string fmt(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}
// An angle, written relative to the nearest of 0, pi/2, pi when close to it.
std::string fmt_angle(double x) {
  const double p = 3.14159265358979323846;
  const double targets[] = {p, p / 2, -p / 2, -p};
  const char* names[] = {"pi", "pi/2", "-pi/2", "-pi"};
  for (int i = 0; i < 4; ++i) {
    const double d = x - targets[i];
    if (std::abs(d) < 1e-3) {
      char b[48];
      if (d == 0.0)
        std::snprintf(b, sizeof b, "%s", names[i]);
      else
        std::snprintf(b, sizeof b, "%s%+.2g", names[i], d);
      return b;
    }
  }
  return fmt(x);
}
template <class T>
std::string fmt_vec(const rigid::Vector3<T>& v) {
  return "(" + fmt(double(v[0])) + ", " + fmt(double(v[1])) + ", " + fmt(double(v[2])) + ")";
}
template <class T>
std::string fmt_norm(const rigid::Vector3<T>& v) {
  return "|w|=" + fmt_angle(static_cast<double>(norm3(to_r(v))));
}
template <class T>
std::string fmt_quat(const rigid::Quaternion<T>& q) {
  return "q(w=" + fmt(double(q.w())) + ", x=" + fmt(double(q.x())) + ", y=" + fmt(double(q.y())) +
         ", z=" + fmt(double(q.z())) + ")";
}
template <class T>
const char* scalar_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

// ---------------------------------------------------------------------------------------------
// The table.
// ---------------------------------------------------------------------------------------------
struct Row {
  std::string kernel, scalar, region;
  size_t samples = 0;
  double max = 0, median = 0, bound = 4;
  std::string worst, note;
};

struct Table {
  std::vector<Row> rows;
  double scale = 1;
  bool verbose = false;

  int count(int n) const { return std::max(1, int(n * scale)); }

  // Draws `n` inputs with gen(rng), measures err(input) in ulp, keeps the worst; one row.
  template <class Gen, class Err, class Desc>
  void measure(const std::string& kernel, const char* scalar, const std::string& region, int n,
               Rng& g, Gen gen, Err err, Desc desc, double bound = 4, const char* note = "") {
    std::vector<double> e;
    e.reserve(size_t(count(n)));
    std::string worst;
    double wmax = -1;
    for (int i = 0; i < count(n); ++i) {
      const auto in = gen(g);
      const double x = err(in);
      e.push_back(x);
      if (!(x <= wmax)) wmax = x, worst = desc(in);
    }
    add(kernel, scalar, region, e, worst, bound, note);
  }

  // As measure, for a kernel over arrays: errs(inputs) evaluates all inputs in one call and
  // returns their errors in order.
  template <class Gen, class Errs, class Desc>
  void measure_batch(const std::string& kernel, const char* scalar, const std::string& region,
                     int n, Rng& g, Gen gen, Errs errs, Desc desc, double bound = 4,
                     const char* note = "") {
    using In = decltype(gen(g));
    std::vector<In> in;
    for (int i = 0; i < count(n); ++i) in.push_back(gen(g));
    const std::vector<double> e = errs(in);
    size_t w = 0;
    for (size_t i = 0; i < e.size(); ++i)
      if (!(e[i] <= e[w])) w = i;
    add(kernel, scalar, region, e, desc(in[w]), bound, note);
  }

  void add(const std::string& kernel, const char* scalar, const std::string& region,
           std::vector<double> e, const std::string& worst, double bound, const char* note) {
    Row r;
    r.kernel = kernel;
    r.scalar = scalar;
    r.region = region;
    r.samples = e.size();
    r.max = *std::max_element(e.begin(), e.end());
    std::nth_element(e.begin(), e.begin() + std::ptrdiff_t(e.size() / 2), e.end());
    r.median = e[e.size() / 2];
    r.worst = worst;
    r.bound = bound;
    r.note = note;
    rows.push_back(r);
  }

  // Groups the rows of each (kernel, scalar) together, in order of first appearance (the
  // sweeps interleave kernels region by region).
  void group() {
    std::vector<std::string> keys;
    for (const Row& r : rows)
      if (std::find(keys.begin(), keys.end(), r.kernel + "|" + r.scalar) == keys.end())
        keys.push_back(r.kernel + "|" + r.scalar);
    std::stable_sort(rows.begin(), rows.end(), [&](const Row& a, const Row& b) {
      return std::find(keys.begin(), keys.end(), a.kernel + "|" + a.scalar) <
             std::find(keys.begin(), keys.end(), b.kernel + "|" + b.scalar);
    });
  }

  int print() const {
    std::printf(
        "rigid accuracy table. Error in ulp, normwise per output block: max_i |y_i - r_i| / "
        "(eps * max_i |r_i|),\n"
        "eps = 2^-52 (double), 2^-23 (float); r from independent closed forms in a 113-bit "
        "type (cpp_bin_float_quad)\n"
        "on the exact input. Quaternions up to sign; SE3 rows: the larger of the rotation and "
        "translation\n"
        "blocks (exp's translation against max(|t|, |v|)); Euler angles by the rotation rebuilt "
        "from them\n"
        "(must be principal, ga = 0 at the lock); 'quad' rows: rigid's templates in the 113-bit "
        "type, in its ulp.\n\n");
    std::printf("%-34s | %-6s | %-26s | %7s | %8s | %8s | %5s | %s\n", "kernel", "scalar", "region",
                "samples", "max ulp", "med ulp", "bound", "worst input");
    std::printf("%s\n", std::string(140, '-').c_str());
    int failures = 0;
    std::vector<std::string> notes;
    for (const Row& r : rows) {
      const bool ok = r.max <= r.bound;
      if (!ok) ++failures;
      std::string b = fmt(r.bound);
      if (!r.note.empty()) {
        auto it = std::find(notes.begin(), notes.end(), r.note);
        if (it == notes.end()) notes.push_back(r.note), it = notes.end() - 1;
        b += "[" + std::to_string(it - notes.begin() + 1) + "]";
      }
      std::printf("%-34s | %-6s | %-26s | %7zu | %8.3g | %8.3g | %5s | %s%s\n", r.kernel.c_str(),
                  r.scalar.c_str(), r.region.c_str(), r.samples, r.max, r.median, b.c_str(),
                  r.worst.c_str(), ok ? "" : "   <-- EXCEEDS BOUND");
    }
    if (!notes.empty()) std::printf("\nDocumented bounds:\n");
    for (size_t i = 0; i < notes.size(); ++i) std::printf("[%zu] %s\n", i + 1, notes[i].c_str());
    std::printf("\n%zu rows, %d above their bound.\n", rows.size(), failures);
    return failures;
  }
};

// The |w| -> 0 magnitudes: |w| log-uniform in [m, 10 m). For float the double-only 1e-300
// becomes 1e-40 (a subnormal float).
template <class T>
std::vector<double> tiny_magnitudes() {
  if (std::is_same_v<T, float>) return {1e-40, 1e-20, 1e-8, 1e-4};
  return {1e-300, 1e-20, 1e-8, 1e-4};
}
std::string tiny_region(double m) { return "|w| in [" + fmt(m) + ", " + fmt(10 * m) + ")"; }

// Rotation angles by region, in R: the sweep of every SO3 map.
struct AngleRegion {
  std::string name;
  std::function<R(Rng&)> angle;
};
template <class T>
std::vector<AngleRegion> angle_regions(bool with_exact_pi) {
  std::vector<AngleRegion> out;
  for (double m : tiny_magnitudes<T>())
    out.push_back({tiny_region(m), [m](Rng& g) { return R(log_uniform(g, m, 10 * m)); }});
  out.push_back({"generic |w| in [1e-3, pi)", [](Rng& g) { return R(uniform(g, 1e-3, 3.1415)); }});
  out.push_back(
      {"|w| = pi - [1e-12, 1e-4]", [](Rng& g) { return pi_r() - R(log_uniform(g, 1e-12, 1e-4)); }});
  if (with_exact_pi) out.push_back({"|w| = pi (exactly)", [](Rng&) { return pi_r(); }});
  return out;
}

// ---------------------------------------------------------------------------------------------
// SO3.
// ---------------------------------------------------------------------------------------------
template <class T>
void so3_rows(Table& tab, Rng& g) {
  using SO3 = rigid::SO3<T>;
  using Vec = rigid::Vector3<T>;
  using Quat = rigid::Quaternion<T>;
  const char* s = scalar_name<T>();
  const int n = 200;

  // exp: w rounded to T; "exactly pi" is pi * axis rounded to T (|w| within eps of pi).
  for (const auto& reg : angle_regions<T>(true)) {
    tab.measure(
        "SO3::exp", s, reg.name, n, g, [&](Rng& r) { return vector_of_norm<T>(r, reg.angle(r)); },
        [](const Vec& w) { return ulp_err_q<T>(to_r(SO3::exp(w).coeffs()), ref_exp(to_r(w))); },
        [](const Vec& w) { return fmt_norm<T>(w); });
  }
  tab.measure(
      "SO3::exp", s, "large |w| in [pi, 30]", n, g,
      [](Rng& r) { return vector_of_norm<T>(r, R(uniform(r, 3.1416, 30))); },
      [](const Vec& w) { return ulp_err_q<T>(to_r(SO3::exp(w).coeffs()), ref_exp(to_r(w))); },
      [](const Vec& w) { return fmt_norm<T>(w); }, 24,
      "|w| > pi: |w| is formed in T from the squares (relative error up to ~1.25 eps after "
      "the sum and square root), which moves the half angle by up to 0.63 eps |w|; no "
      "algorithm working on |w|^2 in T avoids it: bound 4 + 0.65 |w| = 24 at |w| = 30");

  // log, matrix, from_matrix: the input is a quaternion (or its matrix) rounded to T.
  for (const auto& reg : angle_regions<T>(true)) {
    const bool exact_pi = reg.name == "|w| = pi (exactly)";
    auto gen = [&](Rng& r) {
      Quat q = quaternion_of_angle<T>(r, reg.angle(r));
      if (exact_pi) q.w() = T(0);
      return q;
    };
    tab.measure(
        "SO3::log", s, reg.name, n, g, gen,
        [](const Quat& q) {
          return ulp_err<T>(to_r(SO3::from_quaternion_unchecked(q).log()), ref_log(to_r(q)));
        },
        [](const Quat& q) { return fmt_quat(q); });
    // matrix: against the rotation of q/|q|, and against its closed form evaluated exactly
    // on the stored (unit to rounding) q, which isolates the kernel's own rounding.
    tab.measure(
        "SO3::matrix", s, reg.name, n, g, gen,
        [](const Quat& q) {
          return ulp_err<T>(to_r(SO3::from_quaternion_unchecked(q).matrix()), matrix_of(to_r(q)));
        },
        [](const Quat& q) { return fmt_quat(q); }, 8,
        "SO3::matrix vs the rotation of q/|q|: the closed form assumes |q| = 1; a stored "
        "quaternion is unit only to rounding (|q|^2 - 1 up to 2.5 eps measured), which moves "
        "the entries by up to about that; the kernel's own rounding is the 'formula' row");
    tab.measure(
        "SO3::matrix (vs its formula)", s, reg.name, n, g, gen,
        [](const Quat& qt) {
          const Q4 q = to_r(qt);
          const R x = q[0], y = q[1], z = q[2], w = q[3];
          const M3 f = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                        2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                        2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
          return ulp_err<T>(to_r(SO3::from_quaternion_unchecked(qt).matrix()), f);
        },
        [](const Quat& q) { return fmt_quat(q); });
    // from_matrix: the input is the exact rotation of a quaternion, rounded to T; the
    // reference is the quaternion of the rotation nearest to that (rounded) matrix.
    tab.measure(
        "SO3::from_matrix", s, reg.name, n, g,
        [&](Rng& r) { return to_t<T>(matrix_of(to_r(gen(r)))); },
        [](const rigid::Matrix3<T>& m) {
          return ulp_err_q<T>(to_r(SO3::from_matrix(m).coeffs()),
                              quaternion_of(nearest_rotation(to_r(m))));
        },
        [](const rigid::Matrix3<T>& m) {
          return "angle=" + fmt_angle(static_cast<double>(norm3(ref_log(quaternion_of(to_r(m)))))) +
                 " tr=" + fmt(double(m.trace()));
        });
  }

  // from_quaternion: any norm; the reference is q/|q|.
  struct QReg {
    std::string name;
    std::function<Quat(Rng&)> gen;
  };
  // |q| = 1e300 / 1e37: squares overflow; 1e-300 / 1e-36: squares underflow (normal
  // components); 1e-310 / 1e-40: subnormal components and a subnormal norm.
  const bool is_float = std::is_same_v<T, float>;
  const T big = is_float ? T(1e37) : T(1e300);
  const T small = is_float ? T(1e-36) : T(1e-300);
  const T sub = is_float ? T(1e-40) : T(1e-310);
  const std::vector<QReg> qregs = {
      {"|q| in [1e-3, 1e3]",
       [](Rng& r) { return random_quaternion<T>(r) * static_cast<T>(log_uniform(r, 1e-3, 1e3)); }},
      {"|q| = " + fmt(double(big)), [big](Rng& r) { return random_quaternion<T>(r) * big; }},
      {"|q| = " + fmt(double(small)), [small](Rng& r) { return random_quaternion<T>(r) * small; }},
      // Subnormal: the norm itself would round at the subnormal spacing unless q is scaled
      // before normalising (found by fuzzing, fixed in so3.hpp).
      {"|q| = " + fmt(double(sub)) + " (subnormal)",
       [sub](Rng& r) { return random_quaternion<T>(r) * sub; }},
      {"q.w in [1e-12, 1e-4], |q| = 1",
       [](Rng& r) { return quaternion_of_angle<T>(r, pi_r() - R(log_uniform(r, 2e-12, 2e-4))); }},
  };
  for (const auto& reg : qregs) {
    tab.measure(
        "SO3::from_quaternion", s, reg.name, n, g, reg.gen,
        [](const Quat& q) {
          return ulp_err<T>(to_r(SO3::from_quaternion(q).coeffs()), qnormalized(to_r(q)));
        },
        [](const Quat& q) { return fmt_quat(q); });
  }

  // Jacobians. Forward: the tiny regions, generic, near pi, and |w| up to 30; inverses:
  // defined for |w| < 2 pi, swept to 5.
  auto jac_rows = [&](const char* name, auto kernel, auto ref, double top) {
    for (const auto& reg : angle_regions<T>(false)) {
      tab.measure(
          name, s, reg.name, n / 2, g, [&](Rng& r) { return vector_of_norm<T>(r, reg.angle(r)); },
          [&](const Vec& w) { return ulp_err<T>(to_r(kernel(w)), ref(to_r(w))); },
          [](const Vec& w) { return fmt_norm<T>(w); });
    }
    tab.measure(
        name, s, "|w| in [pi, " + fmt(top) + "]", n / 2, g,
        [&](Rng& r) { return vector_of_norm<T>(r, R(uniform(r, 3.1416, top))); },
        [&](const Vec& w) { return ulp_err<T>(to_r(kernel(w)), ref(to_r(w))); },
        [](const Vec& w) { return fmt_norm<T>(w); }, 6,
        "Jacobians beyond |w| = pi: I + a hat(w) + b hat(w)^2 sums three terms of size ~1 "
        "(b |w|^2 -> 1 as |w| grows; the inverse's c |w|^2 reaches 1.9 at |w| = 5) with "
        "cancellation on the diagonal, plus the rounding of |w|^2 inside the coefficients");
  };
  jac_rows(
      "SO3::left_jacobian", [](const Vec& w) { return SO3::left_jacobian(w); },
      [](const V3& w) { return ref_jl(w); }, 30);
  jac_rows(
      "SO3::right_jacobian", [](const Vec& w) { return SO3::right_jacobian(w); },
      [](const V3& w) { return ref_jl(neg3(w)); }, 30);
  jac_rows(
      "SO3::left_jacobian_inverse", [](const Vec& w) { return SO3::left_jacobian_inverse(w); },
      [](const V3& w) { return ref_jl_inv(w); }, 5);
  jac_rows(
      "SO3::right_jacobian_inverse", [](const Vec& w) { return SO3::right_jacobian_inverse(w); },
      [](const V3& w) { return ref_jl_inv(neg3(w)); }, 5);

  // slerp(a, b, t) and interpolate(a, b, t), t uniform in [0, 1]; b = a exp(angle) with the
  // angle by region. Reference on the normalised a, b: a d^t, d = a* b (made w >= 0 for
  // slerp, log's canonical choice for interpolate).
  struct Interp {
    Quat a, b;
    T t;
  };
  std::vector<AngleRegion> iregs;
  iregs.push_back(
      {"angle(a,b) in [1e-8, 1e-7)", [](Rng& r) { return R(log_uniform(r, 1e-8, 1e-7)); }});
  iregs.push_back(
      {"angle(a,b) in [1e-4, 1e-3)", [](Rng& r) { return R(log_uniform(r, 1e-4, 1e-3)); }});
  iregs.push_back({"generic angle(a,b) < pi", [](Rng& r) { return R(uniform(r, 1e-3, 3.1415)); }});
  iregs.push_back({"angle(a,b) = pi - [1e-12,1e-4]",
                   [](Rng& r) { return pi_r() - R(log_uniform(r, 1e-12, 1e-4)); }});
  // The reference arcs: a d^t with d = a* b made canonical (w >= 0 for slerp; log's choice,
  // w > 0 or at w = 0 the first non-zero of x, y, z positive, for interpolate). When the
  // exact d.w is within 4 eps_T of 0 (a half turn apart to rounding), the sign of d.w that
  // the computation in T sees is decided by its rounding (a* b carries an absolute error of
  // about 2 eps_T), so both arcs are correct answers: the error is the smaller of the two.
  auto interp_err = [](const Interp& in, const Q4& y, bool slerp_rule) {
    using boost::multiprecision::abs;
    const Q4 a = qnormalized(to_r(in.a)), b = qnormalized(to_r(in.b));
    const Q4 d = qmul(qconj(a), b);
    // The arc d^t; `other` takes the opposite representative (-d for slerp, -log d for
    // interpolate): the other way round, equally right when d is a half turn to rounding.
    auto arc = [&](bool other) {
      if (slerp_rule) {
        using boost::multiprecision::atan2;
        using boost::multiprecision::cos;
        using boost::multiprecision::sin;
        Q4 dd = d;
        if ((dd[3] < 0) != other) dd = {-d[0], -d[1], -d[2], -d[3]};
        const R nv = norm3({dd[0], dd[1], dd[2]});
        if (nv == 0) return a;
        const R h = atan2(nv, dd[3]);
        const R k = sin(R(in.t) * h) / nv;
        return qmul(a, Q4{k * dd[0], k * dd[1], k * dd[2], cos(R(in.t) * h)});
      }
      return qmul(a, ref_exp(scale3(other ? R(-in.t) : R(in.t), ref_log(d))));
    };
    double e = ulp_err_q<T>(y, arc(false));
    if (abs(d[3]) <= 4 * eps_r<T>()) e = std::min(e, ulp_err_q<T>(y, arc(true)));
    return e;
  };
  for (const auto& reg : iregs) {
    auto gen = [&](Rng& r) {
      const Quat a = random_quaternion<T>(r);
      const Q4 d = to_r(quaternion_of_angle<T>(r, reg.angle(r)));
      const Quat b = to_t<T>(qmul(to_r(a), d));
      return Interp{a, b, static_cast<T>(uniform(r, 0, 1))};
    };
    auto desc = [](const Interp& in) {
      const Q4 d = qmul(qconj(to_r(in.a)), to_r(in.b));
      return "angle=" + fmt_angle(static_cast<double>(norm3(ref_log(d)))) +
             " t=" + fmt(double(in.t));
    };
    tab.measure(
        "slerp(Quaternion)", s, reg.name, n / 2, g, gen,
        [&](const Interp& in) { return interp_err(in, to_r(slerp(in.a, in.b, in.t)), true); },
        desc);
    tab.measure(
        "interpolate(SO3)", s, reg.name, n / 2, g, gen,
        [&](const Interp& in) {
          const SO3 a = SO3::from_quaternion_unchecked(in.a);
          const SO3 b = SO3::from_quaternion_unchecked(in.b);
          return interp_err(in, to_r(rigid::interpolate(a, b, in.t).coeffs()), false);
        },
        desc);
  }
}

// ---------------------------------------------------------------------------------------------
// SE3: exp (rotation block and translation J_l(w) v) and log (w = log R, v = J_l(w)^-1 t).
// ---------------------------------------------------------------------------------------------
template <class T>
void se3_rows(Table& tab, Rng& g) {
  using SE3 = rigid::SE3<T>;
  using SO3 = rigid::SO3<T>;
  using Vec6 = rigid::Vector6<T>;
  const char* s = scalar_name<T>();
  const int n = 160;
  auto random_v = [](Rng& r) {
    return rigid::Vector3<T>(static_cast<T>(uniform(r, -1, 1)), static_cast<T>(uniform(r, -1, 1)),
                             static_cast<T>(uniform(r, -1, 1)));
  };
  for (const auto& reg : angle_regions<T>(true)) {
    const bool near_pi = reg.name.rfind("|w| = pi", 0) == 0;
    tab.measure(
        "SE3::exp", s, reg.name, n, g,
        [&](Rng& r) {
          Vec6 xi;  // by halves: the comma initializer trips GCC 12's -Warray-bounds at -O3
          xi.template head<3>() = random_v(r);
          xi.template tail<3>() = vector_of_norm<T>(r, reg.angle(r));
          return xi;
        },
        [](const Vec6& xi) {
          const SE3 x = SE3::exp(xi);
          const V3 v = to_r(rigid::Vector3<T>(xi.template head<3>()));
          const V3 w = to_r(rigid::Vector3<T>(xi.template tail<3>()));
          const auto& c = x.coeffs();
          const Q4 q = {R(c[0]), R(c[1]), R(c[2]), R(c[3])};
          const V3 t = {R(c[4]), R(c[5]), R(c[6])};
          return se3_exp_err<T>(q, t, v, w);
        },
        [](const Vec6& xi) { return fmt_norm<T>(rigid::Vector3<T>(xi.template tail<3>())); },
        near_pi ? 6 : 4, near_pi ? kSe3ExpNearPiNote : "");
    const bool exact_pi = reg.name == "|w| = pi (exactly)";
    tab.measure(
        "SE3::log", s, reg.name, n, g,
        [&](Rng& r) {
          auto q = quaternion_of_angle<T>(r, reg.angle(r));
          if (exact_pi) q.w() = T(0);
          return SE3(SO3::from_quaternion_unchecked(q), random_v(r));
        },
        [](const SE3& x) {
          const auto& c = x.coeffs();
          const Q4 q = {R(c[0]), R(c[1]), R(c[2]), R(c[3])};
          const V3 t = {R(c[4]), R(c[5]), R(c[6])};
          const Vec6 xi = x.log();
          const V3 w = ref_log(q);
          const V3 v = mulv(ref_jl_inv(w), t);
          return std::max(ulp_err<T>(to_r(rigid::Vector3<T>(xi.template tail<3>())), w),
                          ulp_err<T>(to_r(rigid::Vector3<T>(xi.template head<3>())), v));
        },
        [](const SE3& x) { return fmt_quat(x.quaternion()); });
  }
  tab.measure(
      "SE3::exp", s, "large |w| in [pi, 30]", n, g,
      [&](Rng& r) {
        Vec6 xi;  // by halves, as above
        xi.template head<3>() = random_v(r);
        xi.template tail<3>() = vector_of_norm<T>(r, R(uniform(r, 3.1416, 30)));
        return xi;
      },
      [](const Vec6& xi) {
        const SE3 x = SE3::exp(xi);
        const V3 v = to_r(rigid::Vector3<T>(xi.template head<3>()));
        const V3 w = to_r(rigid::Vector3<T>(xi.template tail<3>()));
        const auto& c = x.coeffs();
        const Q4 q = {R(c[0]), R(c[1]), R(c[2]), R(c[3])};
        const V3 t = {R(c[4]), R(c[5]), R(c[6])};
        return se3_exp_err<T>(q, t, v, w);
      },
      [](const Vec6& xi) { return fmt_norm<T>(rigid::Vector3<T>(xi.template tail<3>())); }, 24,
      "|w| > pi: as SO3::exp (the rounding of |w| in T shifts the half angle by up to "
      "0.63 eps |w|)");
}

// ---------------------------------------------------------------------------------------------
// Sim3: exp (rotation, translation (A W + B W^2 + C I) v, scale e^sigma) and log; SE23: exp
// and log, two SE3 translations sharing w. The reference for Eade's coefficients is the Taylor
// series of phi(z) = (e^z - 1)/z, z = sigma + i t, in 113 bits (A = Im phi(z)/t,
// B = (phi(sigma) - Re phi(z))/t^2, C = phi(sigma), by the recurrences of z^k in sigma and t^2:
// no cancellation and no division by t), summed for |z| <= 5 until the terms are below 2^-113.
// Own generator: the rows above keep their samples.
// ---------------------------------------------------------------------------------------------
void ref_sim3_coefficients(const R& sigma, const R& t2, R& a, R& b, R& c) {
  R ak = 1, bk = 0, ck = 0, pk = 1, f = 1;
  a = 0;
  b = 0;
  c = 1;
  for (int k = 0; k < 120; ++k) {
    const R an = sigma * ak - t2 * bk, bn = ak + sigma * bk;
    ck = sigma * ck + bk;
    ak = an;
    bk = bn;
    pk = sigma * pk;
    f = f / R(k + 2);
    a += f * bk;
    b += f * ck;
    c += f * pk;
  }
}
// C I + A hat(w) + B hat(w)^2.
M3 ref_sim3_v(const V3& w, const R& sigma) {
  R a, b, c;
  ref_sim3_coefficients(sigma, sq(w[0]) + sq(w[1]) + sq(w[2]), a, b, c);
  const M3 p = poly_hat(w, a, b);  // I + a W + b W^2
  M3 m = p;
  for (size_t i = 0; i < 3; ++i) m[4 * i] += c - 1;
  return m;
}

const char* const kSim3Note =
    "Sim3 (translation measured against max(|t|, C |v|), as SE3's): near |w| = pi as SE3::exp, "
    "bound 6; with |sigma| <= 3 the closed forms of A and B (|z| >= 2) cancel by a small factor "
    "(the terms e^sigma sigma sinc t against the result) and log's inverse coefficient "
    "A^2 - C B + t^2 B^2 by up to ~3 (measured at most 5.7): bound 8";

template <class T>
void sim3_se23_rows(Table& tab) {
  using Sim3 = rigid::Sim3<T>;
  using SE23 = rigid::SE23<T>;
  using SO3 = rigid::SO3<T>;
  using Vec7 = Eigen::Matrix<T, 7, 1>;
  using Vec9 = Eigen::Matrix<T, 9, 1>;
  const char* s = scalar_name<T>();
  const int n = 120;
  Rng g(20261222);
  auto random_v = [](Rng& r) {
    return rigid::Vector3<T>(static_cast<T>(uniform(r, -1, 1)), static_cast<T>(uniform(r, -1, 1)),
                             static_cast<T>(uniform(r, -1, 1)));
  };
  // Log-scale families: tiny (1e-300 .. 1e-4, either sign, with the angle region's angles:
  // scale and angle small separately and together) and moderate |sigma| <= 3.
  struct SigmaRegion {
    std::string name;
    std::function<double(Rng&)> sigma;
  };
  const std::vector<SigmaRegion> sigmas = {
      {"sigma tiny",
       [](Rng& r) {
         const double m = log_uniform(r, std::is_same_v<T, float> ? 1e-37 : 1e-300, 1e-4);
         return uniform(r, 0, 1) < 0.5 ? -m : m;
       }},
      {"|sigma| <= 3", [](Rng& r) { return uniform(r, -3, 3); }}};
  const auto sim3_exp_err = [](const Vec7& xi) {
    const Sim3 x = Sim3::exp(xi);
    const V3 v = to_r(rigid::Vector3<T>(xi.template head<3>()));
    const V3 w = to_r(rigid::Vector3<T>(xi.template segment<3>(3)));
    const R sigma = R(xi(6));
    const auto& c = x.coeffs();
    const Q4 q = {R(c[0]), R(c[1]), R(c[2]), R(c[3])};
    const V3 t = {R(c[4]), R(c[5]), R(c[6])};
    const M3 m = ref_sim3_v(w, sigma);
    const V3 tr = mulv(m, v);
    using boost::multiprecision::abs;
    R d = 0, sc = 0;
    for (size_t i = 0; i < 3; ++i) {
      d = std::max(d, R(abs(t[i] - tr[i])));
      sc = std::max({sc, R(abs(tr[i])), R(abs(m[0] * v[i]))});
    }
    if (sc == 0) sc = 1;
    const double et = static_cast<double>(d / (sc * eps_r<T>()));
    const R sr = boost::multiprecision::exp(sigma);
    const double es = static_cast<double>(abs(R(c[7]) - sr) / (sr * eps_r<T>()));
    return std::max({ulp_err_q<T>(q, ref_exp(w)), std::isnan(et) ? kInf : et, es,
                     R(c[8]) == sigma ? 0.0 : kInf});
  };
  for (const auto& reg : angle_regions<T>(true)) {
    const bool near_pi = reg.name.rfind("|w| = pi", 0) == 0;
    const bool exact_pi = reg.name == "|w| = pi (exactly)";
    for (const auto& sr : sigmas) {
      const bool moderate = sr.name != "sigma tiny";
      const double bound = moderate ? 8 : near_pi ? 6 : 4;
      tab.measure(
          "Sim3::exp", s, reg.name + ", " + sr.name, n, g,
          [&](Rng& r) {
            Vec7 xi;
            xi.template head<3>() = random_v(r);
            xi.template segment<3>(3) = vector_of_norm<T>(r, reg.angle(r));
            xi(6) = static_cast<T>(sr.sigma(r));
            return xi;
          },
          sim3_exp_err,
          [](const Vec7& xi) { return fmt_norm<T>(rigid::Vector3<T>(xi.template segment<3>(3))); },
          bound, bound > 4 ? kSim3Note : "");
      tab.measure(
          "Sim3::log", s, reg.name + ", " + sr.name, n, g,
          [&](Rng& r) {
            auto q = quaternion_of_angle<T>(r, reg.angle(r));
            if (exact_pi) q.w() = T(0);
            return Sim3::from_log_scale(SO3::from_quaternion_unchecked(q), random_v(r),
                                        static_cast<T>(sr.sigma(r)));
          },
          [](const Sim3& x) {
            const auto& c = x.coeffs();
            const Q4 q = {R(c[0]), R(c[1]), R(c[2]), R(c[3])};
            const V3 t = {R(c[4]), R(c[5]), R(c[6])};
            const Vec7 xi = x.log();
            const V3 w = ref_log(q);
            const V3 v = mulv(inverse3(ref_sim3_v(w, R(c[8]))), t);
            return std::max({ulp_err<T>(to_r(rigid::Vector3<T>(xi.template segment<3>(3))), w),
                             ulp_err<T>(to_r(rigid::Vector3<T>(xi.template head<3>())), v),
                             xi(6) == c[8] ? 0.0 : kInf});
          },
          [](const Sim3& x) { return fmt_quat(x.quaternion()); }, bound,
          bound > 4 ? kSim3Note : "");
    }
    tab.measure(
        "SE23::exp", s, reg.name, n, g,
        [&](Rng& r) {
          Vec9 xi;
          xi.template head<3>() = random_v(r);
          xi.template segment<3>(3) = random_v(r) * T(1e3);
          xi.template tail<3>() = vector_of_norm<T>(r, reg.angle(r));
          return xi;
        },
        [](const Vec9& xi) {
          const SE23 x = SE23::exp(xi);
          const V3 w = to_r(rigid::Vector3<T>(xi.template tail<3>()));
          const auto& c = x.coeffs();
          const Q4 q = {R(c[0]), R(c[1]), R(c[2]), R(c[3])};
          const V3 v = {R(c[4]), R(c[5]), R(c[6])}, p = {R(c[7]), R(c[8]), R(c[9])};
          return std::max(
              se3_exp_err<T>(q, v, to_r(rigid::Vector3<T>(xi.template head<3>())), w),
              se3_exp_err<T>(q, p, to_r(rigid::Vector3<T>(xi.template segment<3>(3))), w));
        },
        [](const Vec9& xi) { return fmt_norm<T>(rigid::Vector3<T>(xi.template tail<3>())); },
        near_pi ? 6 : 4, near_pi ? kSe3ExpNearPiNote : "");
    tab.measure(
        "SE23::log", s, reg.name, n, g,
        [&](Rng& r) {
          auto q = quaternion_of_angle<T>(r, reg.angle(r));
          if (exact_pi) q.w() = T(0);
          return SE23(SO3::from_quaternion_unchecked(q), random_v(r),
                      rigid::Vector3<T>(random_v(r) * T(1e3)));
        },
        [](const SE23& x) {
          const auto& c = x.coeffs();
          const Q4 q = {R(c[0]), R(c[1]), R(c[2]), R(c[3])};
          const V3 v = {R(c[4]), R(c[5]), R(c[6])}, p = {R(c[7]), R(c[8]), R(c[9])};
          const Vec9 xi = x.log();
          const V3 w = ref_log(q);
          const M3 ji = ref_jl_inv(w);
          return std::max(
              {ulp_err<T>(to_r(rigid::Vector3<T>(xi.template tail<3>())), w),
               ulp_err<T>(to_r(rigid::Vector3<T>(xi.template head<3>())), mulv(ji, v)),
               ulp_err<T>(to_r(rigid::Vector3<T>(xi.template segment<3>(3))), mulv(ji, p))});
        },
        [](const SE23& x) { return fmt_quat(x.quaternion()); });
  }
}

// ---------------------------------------------------------------------------------------------
// SO2 and SE2: exp (cos w, sin w; translation V(w) v) and log (w = atan2(s, c), v = V(w)^-1 t),
// the angle with a random sign. References in R: V(w) = [[a, -b], [b, a]] with a = sin w / w,
// b = 2 sin(w/2)^2 / w (no cancellation at tiny w); V^-1 = [[k, w/2], [-w/2, k]] with
// k = (w/2) cos(w/2) / sin(w/2). Blocks: the rotation (c, s) normwise, the angle relative to
// itself, translations and v normwise (|V v| >= (2/pi) |v| for |w| <= pi and |V^-1 t| >= |t|,
// so neither cancels as a vector).
// ---------------------------------------------------------------------------------------------
using V2R = std::array<R, 2>;
V2R ref_se2_v(const R& w, const V2R& v) {
  using boost::multiprecision::sin;
  const R a = w == 0 ? R(1) : R(sin(w) / w);
  const R b = w == 0 ? R(0) : R(2 * sq(sin(w / 2)) / w);
  return {a * v[0] - b * v[1], b * v[0] + a * v[1]};
}
V2R ref_se2_v_inv(const R& w, const V2R& t) {
  using boost::multiprecision::cos;
  using boost::multiprecision::sin;
  const R h = w / 2;
  const R k = w == 0 ? R(1) : R(h * cos(h) / sin(h));
  return {k * t[0] + h * t[1], k * t[1] - h * t[0]};
}

// A 2-vector with entries uniform in [-1, 1], in T.
template <class T>
Eigen::Matrix<T, 2, 1> random_v_planar(Rng& r) {
  return Eigen::Matrix<T, 2, 1>(static_cast<T>(uniform(r, -1, 1)),
                                static_cast<T>(uniform(r, -1, 1)));
}

// Angles of the planar rows: the |w| of angle_regions (tiny, generic, near and at pi) with a
// random sign; at exactly pi the stored rotation is (-1, +-0), whose log is +pi.
template <class T>
void planar_rows(Table& tab, Rng& g) {
  using boost::multiprecision::atan2;
  using boost::multiprecision::cos;
  using boost::multiprecision::sin;
  using SO2 = rigid::SO2<T>;
  using SE2 = rigid::SE2<T>;
  using Vec3 = rigid::Vector3<T>;
  using Vec4 = Eigen::Matrix<T, 4, 1>;
  const char* s = scalar_name<T>();
  const int n = 200;
  auto sign = [](Rng& r) { return uniform(r, 0, 1) < 0.5 ? R(-1) : R(1); };
  // The rotation of the angle w rounded to T, and the stored pair's exact angle.
  auto complex_of = [](const R& w) {
    return Eigen::Matrix<T, 2, 1>(to_t<T>(cos(w)), to_t<T>(sin(w)));
  };
  auto angle_err = [](const T& y, const R& r) {
    return ulp_err<T>(std::array<R, 1>{R(y)}, std::array<R, 1>{r});
  };
  auto fmt_w = [](const T& w) { return "w=" + fmt_angle(double(w)); };
  struct Region {
    std::string name;
    std::function<R(Rng&)> angle;
    bool exact_pi;
  };
  std::vector<Region> regs;
  for (const auto& reg : angle_regions<T>(true))
    regs.push_back({reg.name, reg.angle, reg.name == "|w| = pi (exactly)"});
  for (const auto& reg : regs) {
    tab.measure(
        "SO2::exp", s, reg.name, n, g, [&](Rng& r) { return to_t<T>(sign(r) * reg.angle(r)); },
        [](const T& w) {
          const auto z = SO2::exp(w).coeffs();
          const R wr = R(w);
          return ulp_err<T>(V2R{R(z[0]), R(z[1])}, V2R{cos(wr), sin(wr)});
        },
        fmt_w);
    auto zgen = [&](Rng& r) {
      Eigen::Matrix<T, 2, 1> z = complex_of(sign(r) * reg.angle(r));
      if (reg.exact_pi) z << T(-1), uniform(r, 0, 1) < 0.5 ? T(0) : T(-0.0);
      return z;
    };
    auto fmt_z = [](const Eigen::Matrix<T, 2, 1>& z) {
      return "z=(" + fmt(double(z[0])) + ", " + fmt(double(z[1])) + ")";
    };
    // The reference angle of the stored pair; at the half turn +pi whatever the zero's sign.
    auto ref_angle = [](const T& c, const T& sn) {
      return sn == T(0) && c < T(0) ? pi_r() : R(atan2(R(sn), R(c)));
    };
    tab.measure(
        "SO2::log", s, reg.name, n, g, zgen,
        [&](const Eigen::Matrix<T, 2, 1>& z) {
          return angle_err(SO2::from_unit_complex_unchecked(z[0], z[1]).log(),
                           ref_angle(z[0], z[1]));
        },
        fmt_z);
    auto random_v = [](Rng& r) { return random_v_planar<T>(r); };
    auto se2_exp_err = [](const Vec3& xi, const Vec4& c) {
      const R w = R(xi(2));
      const V2R t = ref_se2_v(w, V2R{R(xi(0)), R(xi(1))});
      return std::max(ulp_err<T>(V2R{R(c[0]), R(c[1])}, V2R{cos(w), sin(w)}),
                      ulp_err<T>(V2R{R(c[2]), R(c[3])}, t));
    };
    auto se2_log_err = [&](const Vec4& c, const Vec3& xi) {
      const R w = ref_angle(c[0], c[1]);
      const V2R v = ref_se2_v_inv(w, V2R{R(c[2]), R(c[3])});
      return std::max(angle_err(xi(2), w), ulp_err<T>(V2R{R(xi(0)), R(xi(1))}, v));
    };
    for (const double scale : {1.0, 1e6}) {
      const std::string region = scale == 1.0 ? reg.name : reg.name + ", |t| ~ 1e6";
      tab.measure(
          "SE2::exp", s, region, n, g,
          [&](Rng& r) {
            const Eigen::Matrix<T, 2, 1> v = random_v(r) * T(scale);
            return Vec3(v(0), v(1), to_t<T>(sign(r) * reg.angle(r)));
          },
          [&](const Vec3& xi) { return se2_exp_err(xi, SE2::exp(xi).coeffs()); },
          [&](const Vec3& xi) { return fmt_w(xi(2)); });
      tab.measure(
          "SE2::log", s, region, n, g,
          [&](Rng& r) {
            Vec4 c;
            c << zgen(r), random_v(r) * T(scale);
            return c;
          },
          [&](const Vec4& c) { return se2_log_err(c, Eigen::Map<const SE2>(c.data()).log()); },
          [&](const Vec4& c) { return fmt_z(Eigen::Matrix<T, 2, 1>(c.template head<2>())); });
#if RIGID_ACCURACY_HAVE_BATCH
      using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
      tab.measure_batch(
          "batch::exp<SE2>", s, region, n, g,
          [&](Rng& r) {
            const Eigen::Matrix<T, 2, 1> v = random_v(r) * T(scale);
            return Vec3(v(0), v(1), to_t<T>(sign(r) * reg.angle(r)));
          },
          [&](const std::vector<Vec3>& in) {
            Mat xi(3, Eigen::Index(in.size())), x(4, Eigen::Index(in.size()));
            for (size_t i = 0; i < in.size(); ++i) xi.col(Eigen::Index(i)) = in[i];
            rigid::batch::exp<SE2>(xi, x);
            std::vector<double> e;
            for (size_t i = 0; i < in.size(); ++i)
              e.push_back(se2_exp_err(in[i], Vec4(x.col(Eigen::Index(i)))));
            return e;
          },
          [&](const Vec3& xi) { return fmt_w(xi(2)); });
      tab.measure_batch(
          "batch::log<SE2>", s, region, n, g,
          [&](Rng& r) {
            Vec4 c;
            c << zgen(r), random_v(r) * T(scale);
            return c;
          },
          [&](const std::vector<Vec4>& in) {
            Mat x(4, Eigen::Index(in.size())), xi(3, Eigen::Index(in.size()));
            for (size_t i = 0; i < in.size(); ++i) x.col(Eigen::Index(i)) = in[i];
            rigid::batch::log<SE2>(x, xi);
            std::vector<double> e;
            for (size_t i = 0; i < in.size(); ++i)
              e.push_back(se2_log_err(in[i], Vec3(xi.col(Eigen::Index(i)))));
            return e;
          },
          [&](const Vec4& c) { return fmt_z(Eigen::Matrix<T, 2, 1>(c.template head<2>())); });
#endif
    }
  }
  tab.measure(
      "SE2::exp", s, "large |w| in [pi, 30]", n, g,
      [&](Rng& r) {
        const Eigen::Matrix<T, 2, 1> v = random_v_planar<T>(r);
        return Vec3(v(0), v(1), to_t<T>(sign(r) * R(uniform(r, 3.1416, 30))));
      },
      [](const Vec3& xi) {
        const auto c = SE2::exp(xi).coeffs();
        const R w = R(xi(2));
        // |V v| shrinks to 0 at w = 2 pi k: the translation against max(|t|, |v|), as SE3's.
        const V2R t = ref_se2_v(w, V2R{R(xi(0)), R(xi(1))});
        R d = 0, sc = 0;
        for (size_t i = 0; i < 2; ++i) {
          d = std::max(d, R(boost::multiprecision::abs(R(c[2 + Eigen::Index(i)]) - t[i])));
          sc = std::max({sc, R(boost::multiprecision::abs(t[i])),
                         R(boost::multiprecision::abs(R(xi(Eigen::Index(i)))))});
        }
        const double et = static_cast<double>(d / (sc * eps_r<T>()));
        return std::max(ulp_err<T>(V2R{R(c[0]), R(c[1])}, V2R{cos(w), sin(w)}), et);
      },
      [&](const Vec3& xi) { return fmt_w(xi(2)); });
}

// ---------------------------------------------------------------------------------------------
// rigid::batch: exp and log over arrays (one call per region), against the same references.
// ---------------------------------------------------------------------------------------------
#if RIGID_ACCURACY_HAVE_BATCH
template <class T>
void batch_rows(Table& tab, Rng& g) {
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec = rigid::Vector3<T>;
  using Quat = rigid::Quaternion<T>;
  using Vec6 = rigid::Vector6<T>;
  const char* s = scalar_name<T>();
  const int n = 160;
  auto regions = angle_regions<T>(true);
  regions.push_back({"large |w| in [pi, 30]", [](Rng& r) { return R(uniform(r, 3.1416, 30)); }});
  auto random_v = [](Rng& r) {
    return Vec(static_cast<T>(uniform(r, -1, 1)), static_cast<T>(uniform(r, -1, 1)),
               static_cast<T>(uniform(r, -1, 1)));
  };
  for (const auto& reg : regions) {
    const bool exact_pi = reg.name == "|w| = pi (exactly)";
    const bool large = reg.name.rfind("large", 0) == 0;
    // Bounds and reasons as the scalar rows.
    const bool near_pi = reg.name.rfind("|w| = pi", 0) == 0;
    const double exp_bound = large ? 24 : 4;
    const char* exp_note = large ? "|w| > pi: as SO3::exp (the rounding of |w| in T shifts the "
                                   "half angle by up to 0.63 eps |w|)"
                                 : "";
    tab.measure_batch(
        "batch::exp<SO3>", s, reg.name, n, g,
        [&](Rng& r) { return vector_of_norm<T>(r, reg.angle(r)); },
        [](const std::vector<Vec>& in) {
          Mat w(3, Eigen::Index(in.size())), q(4, Eigen::Index(in.size()));
          for (size_t i = 0; i < in.size(); ++i) w.col(Eigen::Index(i)) = in[i];
          rigid::batch::exp<rigid::SO3<T>>(w, q);
          std::vector<double> e;
          for (size_t i = 0; i < in.size(); ++i)
            e.push_back(ulp_err_q<T>(to_r(rigid::Vector4<T>(q.col(Eigen::Index(i)))),
                                     ref_exp(to_r(in[i]))));
          return e;
        },
        [](const Vec& w) { return fmt_norm<T>(w); }, exp_bound, exp_note);
    tab.measure_batch(
        "batch::exp<SE3>", s, reg.name, n, g,
        [&](Rng& r) {
          Vec6 xi;  // by halves: the comma initializer trips GCC 12's -Warray-bounds at -O3
          xi.template head<3>() = random_v(r);
          xi.template tail<3>() = vector_of_norm<T>(r, reg.angle(r));
          return xi;
        },
        [](const std::vector<Vec6>& in) {
          Mat xi(6, Eigen::Index(in.size())), x(7, Eigen::Index(in.size()));
          for (size_t i = 0; i < in.size(); ++i) xi.col(Eigen::Index(i)) = in[i];
          rigid::batch::exp<rigid::SE3<T>>(xi, x);
          std::vector<double> e;
          for (size_t i = 0; i < in.size(); ++i) {
            const auto c = x.col(Eigen::Index(i));
            const V3 v = to_r(Vec(in[i].template head<3>()));
            const V3 w = to_r(Vec(in[i].template tail<3>()));
            const Q4 q = {R(c[0]), R(c[1]), R(c[2]), R(c[3])};
            const V3 t = {R(c[4]), R(c[5]), R(c[6])};
            e.push_back(se3_exp_err<T>(q, t, v, w));
          }
          return e;
        },
        [](const Vec6& xi) { return fmt_norm<T>(Vec(xi.template tail<3>())); },
        large ? 24 : (near_pi ? 6 : 4), large ? exp_note : (near_pi ? kSe3ExpNearPiNote : ""));
    if (large) continue;  // log: |w| <= pi
    auto qgen = [&](Rng& r) {
      Quat q = quaternion_of_angle<T>(r, reg.angle(r));
      if (exact_pi) q.w() = T(0);
      return q;
    };
    tab.measure_batch(
        "batch::log<SO3>", s, reg.name, n, g, qgen,
        [](const std::vector<Quat>& in) {
          Mat q(4, Eigen::Index(in.size())), w(3, Eigen::Index(in.size()));
          for (size_t i = 0; i < in.size(); ++i) q.col(Eigen::Index(i)) = in[i].xyzw();
          rigid::batch::log<rigid::SO3<T>>(q, w);
          std::vector<double> e;
          for (size_t i = 0; i < in.size(); ++i)
            e.push_back(ulp_err<T>(to_r(Vec(w.col(Eigen::Index(i)))), ref_log(to_r(in[i]))));
          return e;
        },
        [](const Quat& q) { return fmt_quat(q); });
    tab.measure_batch(
        "batch::log<SE3>", s, reg.name, n, g,
        [&](Rng& r) {
          const Quat q = qgen(r);
          Eigen::Matrix<T, 7, 1> c;
          c << q.xyzw(), random_v(r);
          return c;
        },
        [](const std::vector<Eigen::Matrix<T, 7, 1>>& in) {
          Mat x(7, Eigen::Index(in.size())), xi(6, Eigen::Index(in.size()));
          for (size_t i = 0; i < in.size(); ++i) x.col(Eigen::Index(i)) = in[i];
          rigid::batch::log<rigid::SE3<T>>(x, xi);
          std::vector<double> e;
          for (size_t i = 0; i < in.size(); ++i) {
            const auto& c = in[i];
            const Q4 q = {R(c[0]), R(c[1]), R(c[2]), R(c[3])};
            const V3 t = {R(c[4]), R(c[5]), R(c[6])};
            const V3 w = ref_log(q);
            const V3 v = mulv(ref_jl_inv(w), t);
            const auto y = xi.col(Eigen::Index(i));
            e.push_back(std::max(ulp_err<T>(to_r(Vec(y.template tail<3>())), w),
                                 ulp_err<T>(to_r(Vec(y.template head<3>())), v)));
          }
          return e;
        },
        [](const Eigen::Matrix<T, 7, 1>& c) {
          return fmt_quat(Quat::from_xyzw(c[0], c[1], c[2], c[3]));
        });
  }
}
#endif

// ---------------------------------------------------------------------------------------------
// Euler angles: the 12 sequences, four directions each.
// ---------------------------------------------------------------------------------------------
template <class T, int A0, int A1, int A2>
void euler_rows(Table& tab, Rng& g) {
  using E = rigid::Euler<T, A0, A1, A2>;
  using Vec = rigid::Vector3<T>;
  using Quat = rigid::Quaternion<T>;
  const char* s = scalar_name<T>();
  const std::string seq = E::name();
  constexpr bool proper = E::is_proper;
  const int n = 32;
  const double p = 3.14159265358979323846;

  auto ref_matrix = [](const Vec& a) {
    return mul(mul(elem_matrix(A0, R(a[0])), elem_matrix(A1, R(a[1]))), elem_matrix(A2, R(a[2])));
  };
  auto ref_quat = [](const Vec& a) {
    return qmul(qmul(elem_quat(A0, R(a[0])), elem_quat(A1, R(a[1]))), elem_quat(A2, R(a[2])));
  };
  // The returned angles must be principal; at the lock (as the library tests it) ga = 0.
  auto principal = [&](const E& e) {
    const T pt = rigid::pi<T>();
    const auto& a = e.angles();
    if (!(a[0] > -pt && a[0] <= pt && a[2] > -pt && a[2] <= pt)) return false;
    if (proper ? !(a[1] >= T(0) && a[1] <= pt) : !(a[1] >= -pt / 2 && a[1] <= pt / 2)) return false;
    if (e.is_gimbal_locked() && a[2] != T(0)) return false;
    return true;
  };

  struct Reg {
    std::string name;
    std::function<double(Rng&)> middle;
  };
  // The lock: be = +-pi/2 (Tait-Bryan) or 0, pi (proper); approached within [1e-12, 1e-3].
  auto lock_value = [p](Rng& r) {
    const bool hi = uniform(r, 0, 1) < 0.5;
    return proper ? (hi ? p : 0.0) : (hi ? p / 2 : -p / 2);
  };
  const std::vector<Reg> regs = {
      {"generic",
       [p](Rng& r) {
         return proper ? uniform(r, 1e-3, p - 1e-3) : uniform(r, -p / 2 + 1e-3, p / 2 - 1e-3);
       }},
      {"lock +- [1e-12, 1e-3]",
       [lock_value](Rng& r) {
         const double d = log_uniform(r, 1e-12, 1e-3) * (uniform(r, 0, 1) < 0.5 ? -1 : 1);
         return lock_value(r) + d;
       }},
      {"at the lock (be rounded)", [lock_value](Rng& r) { return lock_value(r); }},
  };
  // Documented bounds of the angle extraction, measured by the rebuilt rotation.
  const char* rebuild_note =
      "Euler matrix->angles, by the rebuilt matrix: the returned angles are themselves "
      "rounded to T (up to eps pi/2 each), which moves the rebuilt matrix by up to 4.7 ulp "
      "with a perfect algorithm; bound 8";
  const char* lock_matrix_note =
      "Euler matrix->angles near the lock: within lock_tolerance (|cos be| or |sin be| <= "
      "4 eps) the principal solution sets ga = 0 (documented), which moves the rotation by up "
      "to 2 |sin be| <= 8 ulp on top of the 8 above: bound 16";
  const char* lock_quat_note =
      "Euler quaternion->angles near the lock: within lock_tolerance the principal solution "
      "sets ga = 0 (documented), which moves the quaternion by up to |sin be| <= 4 ulp on "
      "top of the rounding of the angles (2.4 ulp): bound 10";
  for (size_t ri = 0; ri < regs.size(); ++ri) {
    const auto& reg = regs[ri];
    const bool near_lock = ri == 1;
    auto gen = [&](Rng& r) {
      return Vec(static_cast<T>(uniform(r, -p, p)), static_cast<T>(reg.middle(r)),
                 static_cast<T>(uniform(r, -p, p)));
    };
    auto desc = [seq](const Vec& a) {
      return seq + " (" + fmt_angle(double(a[0])) + ", " + fmt_angle(double(a[1])) + ", " +
             fmt_angle(double(a[2])) + ")";
    };
    tab.measure(
        "Euler angles->matrix" + (tab.verbose ? " " + seq : ""), s, reg.name, n, g, gen,
        [&](const Vec& a) { return ulp_err<T>(to_r(E(a).matrix()), ref_matrix(a)); }, desc);
    tab.measure(
        "Euler angles->quaternion" + (tab.verbose ? " " + seq : ""), s, reg.name, n, g, gen,
        [&](const Vec& a) { return ulp_err<T>(to_r(E(a).to_quaternion()), ref_quat(a)); }, desc);
    // matrix -> angles: the input is the exact matrix of the angles, rounded to T.
    tab.measure(
        "Euler matrix->angles" + (tab.verbose ? " " + seq : ""), s, reg.name, n, g,
        [&](Rng& r) { return to_t<T>(ref_matrix(gen(r))); },
        [&](const rigid::Matrix3<T>& m) {
          const E e = E::from_matrix(m);
          if (!principal(e)) return kInf;
          return ulp_err<T>(ref_matrix(e.angles()), nearest_rotation(to_r(m)));
        },
        [&](const rigid::Matrix3<T>& m) { return desc(E::from_matrix(m).angles()) + " (out)"; },
        near_lock ? 16 : 8, near_lock ? lock_matrix_note : rebuild_note);
    tab.measure(
        "Euler quaternion->angles" + (tab.verbose ? " " + seq : ""), s, reg.name, n, g,
        [&](Rng& r) { return to_t<T>(ref_quat(gen(r))); },
        [&](const Quat& q) {
          const E e = E::from_quaternion(q);
          if (!principal(e)) return kInf;
          return ulp_err_q<T>(ref_quat(e.angles()), qnormalized(to_r(q)));
        },
        [&](const Quat& q) { return desc(E::from_quaternion(q).angles()) + " (out)"; },
        near_lock ? 10 : 4, near_lock ? lock_quat_note : "");
  }
  // quaternion -> angles for half turns: w in [1e-12, 1e-4] and w = 0.
  tab.measure(
      "Euler quaternion->angles" + (tab.verbose ? " " + seq : ""), s, "q.w -> 0 (half turns)", n, g,
      [](Rng& r) {
        Quat q = quaternion_of_angle<T>(r, pi_r() - R(log_uniform(r, 2e-12, 2e-4)));
        if (uniform(r, 0, 1) < 0.25) q.w() = T(0);
        return q;
      },
      [&](const Quat& q) {
        const E e = E::from_quaternion(q);
        if (!principal(e)) return kInf;
        return ulp_err_q<T>(ref_quat(e.angles()), qnormalized(to_r(q)));
      },
      [&](const Quat& q) { return fmt_quat(q) + " " + seq; });
  // quaternion -> angles for tiny and huge norms (any non-zero finite norm is accepted).
  tab.measure(
      "Euler quaternion->angles" + (tab.verbose ? " " + seq : ""), s,
      std::is_same_v<T, float> ? "|q| in {1e-36, 1e-40, 1e37}" : "|q| in {1e-300, 1e-310, 1e300}",
      n, g,
      [](Rng& r) {
        const double k = uniform(r, 0, 3);
        const bool f = std::is_same_v<T, float>;
        const T sc =
            k < 1 ? T(f ? 1e-36 : 1e-300) : (k < 2 ? T(f ? 1e-40 : 1e-310) : T(f ? 1e37 : 1e300));
        return random_quaternion<T>(r) * sc;
      },
      [&](const Quat& q) {
        const E e = E::from_quaternion(q);
        if (!principal(e)) return kInf;
        return ulp_err_q<T>(ref_quat(e.angles()), qnormalized(to_r(q)));
      },
      [&](const Quat& q) { return fmt_quat(q) + " " + seq; });
}

// Small Euler angles, measured relatively: quaternion -> angles must return a small angle to a
// few ulp of itself (the absolute measure of the rows above cannot see a lost digit of a 1e-12
// angle). All three angles are of one magnitude, |a| log-uniform in [m, 2 m) with random signs
// (where they differ by orders of magnitude the rounded quaternion does not carry the smaller
// ones); the input is their quaternion rounded to T, the reference the exact angles of that
// rounded quaternion by closed forms on its matrix in R. Error per angle: |y - r| / (eps |r|).
// Proper sequences are at the lock for tiny be: there the returned first angle is measured
// against al + ga of the reference, and ga must be 0.
template <class T>
std::vector<double> small_angle_magnitudes() {
  if (std::is_same_v<T, float>) return {1e-36, 1e-20, 1e-8, 1e-4};
  return {1e-300, 1e-20, 1e-8, 1e-4};
}

// The principal angles (al, be, ga) of the rotation matrix m (row-major) for the sequence
// A0-A1-A2, by the textbook closed forms: Tait-Bryan be = atan2(e R_ik, hypot(R_ii, R_ij)),
// ga = atan2(-e R_ij, R_ii), al = atan2(-e R_jk, R_kk); proper be = atan2(hypot(R_ij, R_ik),
// R_ii), ga = atan2(R_ij, e R_ik), al = atan2(R_ji, -e R_ki). Proper sequences also give
// al + ga = atan2(e (R_kj - R_jk), R_jj + R_kk) as a fourth entry (0 for Tait-Bryan): the
// angle that stays determined at the lock, where al and ga are each of size pi.
template <int A0, int A1, int A2>
std::array<R, 4> ref_euler_angles(const M3& m) {
  using boost::multiprecision::atan2;
  using boost::multiprecision::sqrt;
  constexpr int i = A0, j = A1, k = 3 - A0 - A1;
  const R e = (j == (i + 1) % 3) ? R(1) : R(-1);
  auto at = [&](int r, int c) { return m[size_t(3 * r + c)]; };
  if (A0 == A2) {
    return {atan2(at(j, i), -e * at(k, i)), atan2(sqrt(sq(at(i, j)) + sq(at(i, k))), at(i, i)),
            atan2(at(i, j), e * at(i, k)), atan2(e * (at(k, j) - at(j, k)), at(j, j) + at(k, k))};
  }
  return {atan2(-e * at(j, k), at(k, k)), atan2(e * at(i, k), sqrt(sq(at(i, i)) + sq(at(i, j)))),
          atan2(-e * at(i, j), at(i, i)), R(0)};
}

double rel_ulp(double eps, const R& y, const R& r) {
  using boost::multiprecision::abs;
  if (r == 0) return y == 0 ? 0 : kInf;
  const double e = static_cast<double>(abs(y - r) / (abs(r) * R(eps)));
  return std::isnan(e) ? kInf : e;
}

// Relative errors (middle, outer) of the angles a returned for the quaternion q.
template <class E>
std::array<double, 2> small_angle_errors(const rigid::Vector3<typename E::Scalar>& a,
                                         const rigid::Quaternion<typename E::Scalar>& q) {
  using T = typename E::Scalar;
  const double eps = double(std::numeric_limits<T>::epsilon());
  const auto r = ref_euler_angles<E::axis0, E::axis1, E::axis2>(matrix_of(to_r(q)));
  const double mid = rel_ulp(eps, R(a[1]), r[1]);
  const E e(a);
  if (E::is_proper && e.is_gimbal_locked())
    return {mid, a[2] == T(0) ? rel_ulp(eps, R(a[0]), r[3]) : kInf};
  return {mid, std::max(rel_ulp(eps, R(a[0]), r[0]), rel_ulp(eps, R(a[2]), r[2]))};
}

template <class T, int A0, int A1, int A2>
void euler_small_angle_rows(Table& tab, Rng& g) {
  using E = rigid::Euler<T, A0, A1, A2>;
  using Quat = rigid::Quaternion<T>;
  const char* s = scalar_name<T>();
  const std::string seq = E::name();
  const int n = 32;
  for (double m : small_angle_magnitudes<T>()) {
    const std::string region = "|angles| in [" + fmt(m) + ", " + fmt(2 * m) + ")";
    auto gen = [m](Rng& r) {
      std::array<R, 3> a;
      for (auto& x : a) x = R(log_uniform(r, m, 2 * m) * (uniform(r, 0, 1) < 0.5 ? -1 : 1));
      return to_t<T>(qmul(qmul(elem_quat(A0, a[0]), elem_quat(A1, a[1])), elem_quat(A2, a[2])));
    };
    auto desc = [seq](const Quat& q) { return fmt_quat(q) + " " + seq; };
    const std::string v = tab.verbose ? " " + seq : "";
    for (int part = 0; part < 2; ++part) {
      const std::string what = part == 0 ? "middle" : "outer";
      tab.measure(
          "Euler q->angles " + what + ", rel" + v, s, region, n, g, gen,
          [&](const Quat& q) {
            const auto e = small_angle_errors<E>(E::from_quaternion(q).angles(), q);
            const auto f =
                small_angle_errors<E>(E::from_so3(rigid::SO3<T>::from_quaternion(q)).angles(), q);
            return std::max(e[size_t(part)], f[size_t(part)]);
          },
          desc);
#if RIGID_ACCURACY_HAVE_BATCH
      tab.measure_batch(
          "batch Euler q->angles " + what + ", rel" + v, s, region, n, g, gen,
          [&](const std::vector<Quat>& in) {
            using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
            Mat q(4, Eigen::Index(in.size())), a(3, Eigen::Index(in.size()));
            for (size_t i = 0; i < in.size(); ++i) q.col(Eigen::Index(i)) = in[i].xyzw();
            rigid::batch::from_quaternion<E>(q, a);
            std::vector<double> e;
            for (size_t i = 0; i < in.size(); ++i)
              e.push_back(small_angle_errors<E>(rigid::Vector3<T>(a.col(Eigen::Index(i))),
                                                in[i])[size_t(part)]);
            return e;
          },
          desc);
#endif
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Reference self-check: rigid's precision-independent templates (closed forms without fixed-
// degree series or long double constants) instantiated with R itself, against the
// independent references above. Agreement to a few ulp of R (2^-112) shows that the
// references and rigid's conventions are the same mathematics (axis order, signs, the
// permutation P of the Euler sequences), independently of any rounding in double or float.
// ---------------------------------------------------------------------------------------------
constexpr double kSelfCheckBound = 16;  // ulp of R: a dozen roundings of R and one sin/cos each
const char* const kSelfCheckNote =
    "reference self-check in R = cpp_bin_float_quad (ulp of R, eps = 2^-112): rigid's "
    "template instantiated with R vs the independent closed form; a dozen roundings of R";

template <int A0, int A1, int A2>
void euler_self_check(Table& tab, Rng& g, std::vector<double>& em, std::vector<double>& eq,
                      std::string& worst_m, std::string& worst_q, double& wm, double& wq) {
  using E = rigid::Euler<R, A0, A1, A2>;
  const double p = 3.14159265358979323846;
  for (int i = 0; i < tab.count(16); ++i) {
    const rigid::Vector3<R> a(R(uniform(g, -p, p)), R(uniform(g, -p, p)), R(uniform(g, -p, p)));
    const V3 ar = {a[0], a[1], a[2]};
    const M3 m = mul(mul(elem_matrix(A0, ar[0]), elem_matrix(A1, ar[1])), elem_matrix(A2, ar[2]));
    const Q4 q = qmul(qmul(elem_quat(A0, ar[0]), elem_quat(A1, ar[1])), elem_quat(A2, ar[2]));
    const E e(a);
    const double xm = ulp_err<R>(to_r(e.matrix()), m);
    const double xq = ulp_err<R>(to_r(e.to_quaternion()), q);
    em.push_back(xm);
    eq.push_back(xq);
    if (!(xm <= wm)) wm = xm, worst_m = std::string(E::name());
    if (!(xq <= wq)) wq = xq, worst_q = std::string(E::name());
  }
}

void self_check_rows(Table& tab, Rng& g) {
  using SO3 = rigid::SO3<R>;
  using Quat = rigid::Quaternion<R>;
  auto gen = [](Rng& r) {
    std::normal_distribution<double> nd(0.0, 1.0);
    const Q4 q = qnormalized({R(nd(r)), R(nd(r)), R(nd(r)), R(nd(r))});
    return Quat::from_xyzw(q[0], q[1], q[2], q[3]);
  };
  tab.measure(
      "self-check SO3<R>::matrix", "quad", "random rotations", 100, g, gen,
      [](const Quat& q) {
        return ulp_err<R>(to_r(SO3::from_quaternion_unchecked(q).matrix()), matrix_of(to_r(q)));
      },
      [](const Quat& q) { return fmt_quat(q); }, kSelfCheckBound, kSelfCheckNote);
  tab.measure(
      "self-check SO3<R>::from_matrix", "quad", "random rotations", 100, g, gen,
      [](const Quat& q) {
        const M3 m = matrix_of(to_r(q));
        return ulp_err_q<R>(to_r(SO3::from_matrix_unchecked(to_t<R>(m)).coeffs()),
                            quaternion_of(m));
      },
      [](const Quat& q) { return fmt_quat(q); }, kSelfCheckBound, kSelfCheckNote);
  std::vector<double> em, eq;
  std::string worst_m, worst_q;
  double wm = -1, wq = -1;
  euler_self_check<0, 1, 2>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<0, 2, 1>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<1, 0, 2>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<1, 2, 0>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<2, 0, 1>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<2, 1, 0>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<0, 1, 0>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<0, 2, 0>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<1, 0, 1>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<1, 2, 1>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<2, 0, 2>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  euler_self_check<2, 1, 2>(tab, g, em, eq, worst_m, worst_q, wm, wq);
  tab.add("self-check Euler<R> angles->matrix", "quad", "12 sequences, random angles", em, worst_m,
          kSelfCheckBound, kSelfCheckNote);
  tab.add("self-check Euler<R> angles->quat", "quad", "12 sequences, random angles", eq, worst_q,
          kSelfCheckBound, kSelfCheckNote);
}

// Merges the rows of the 12 sequences (same kernel, scalar, region) into one.
void merge_rows(Table& tab, size_t first) {
  std::vector<Row> merged;
  for (size_t i = first; i < tab.rows.size(); ++i) {
    const Row& r = tab.rows[i];
    auto it = std::find_if(merged.begin(), merged.end(), [&](const Row& m) {
      return m.kernel == r.kernel && m.scalar == r.scalar && m.region == r.region;
    });
    if (it == merged.end()) {
      merged.push_back(r);
      continue;
    }
    // The merged row shows the largest of the per-sequence medians.
    it->median = std::max(it->median, r.median);
    it->samples += r.samples;
    if (r.max > it->max) it->max = r.max, it->worst = r.worst;
  }
  tab.rows.resize(first);
  for (auto& m : merged) tab.rows.push_back(m);
}

template <class T>
void all_euler_rows(Table& tab, Rng& g) {
  const size_t first = tab.rows.size();
  euler_rows<T, 0, 1, 2>(tab, g);
  euler_rows<T, 0, 2, 1>(tab, g);
  euler_rows<T, 1, 0, 2>(tab, g);
  euler_rows<T, 1, 2, 0>(tab, g);
  euler_rows<T, 2, 0, 1>(tab, g);
  euler_rows<T, 2, 1, 0>(tab, g);
  euler_rows<T, 0, 1, 0>(tab, g);
  euler_rows<T, 0, 2, 0>(tab, g);
  euler_rows<T, 1, 0, 1>(tab, g);
  euler_rows<T, 1, 2, 1>(tab, g);
  euler_rows<T, 2, 0, 2>(tab, g);
  euler_rows<T, 2, 1, 2>(tab, g);
  // Their own generator: the rows above and below draw the same inputs with or without them.
  Rng gs(20261222);
  euler_small_angle_rows<T, 0, 1, 2>(tab, gs);
  euler_small_angle_rows<T, 0, 2, 1>(tab, gs);
  euler_small_angle_rows<T, 1, 0, 2>(tab, gs);
  euler_small_angle_rows<T, 1, 2, 0>(tab, gs);
  euler_small_angle_rows<T, 2, 0, 1>(tab, gs);
  euler_small_angle_rows<T, 2, 1, 0>(tab, gs);
  euler_small_angle_rows<T, 0, 1, 0>(tab, gs);
  euler_small_angle_rows<T, 0, 2, 0>(tab, gs);
  euler_small_angle_rows<T, 1, 0, 1>(tab, gs);
  euler_small_angle_rows<T, 1, 2, 1>(tab, gs);
  euler_small_angle_rows<T, 2, 0, 2>(tab, gs);
  euler_small_angle_rows<T, 2, 1, 2>(tab, gs);
  if (!tab.verbose) merge_rows(tab, first);
}

}  // namespace

int main(int argc, char** argv) {
  Table tab;
  if (const char* e = std::getenv("RIGID_ACCURACY_SCALE")) tab.scale = std::atof(e);
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--scale") && i + 1 < argc)
      tab.scale = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--verbose"))
      tab.verbose = true;
    else {
      std::fprintf(stderr, "usage: %s [--scale K] [--verbose]\n", argv[0]);
      return 2;
    }
  }
  if (!(tab.scale > 0)) tab.scale = 1;
  Rng g(20260912);
  self_check_rows(tab, g);
  so3_rows<double>(tab, g);
  so3_rows<float>(tab, g);
  se3_rows<double>(tab, g);
  se3_rows<float>(tab, g);
  {
    // Their own generator: the planar rows leave every other row's samples as they are.
    Rng gp(20261222);
    planar_rows<double>(tab, gp);
    planar_rows<float>(tab, gp);
  }
  all_euler_rows<double>(tab, g);
  all_euler_rows<float>(tab, g);
#if RIGID_ACCURACY_HAVE_BATCH
  batch_rows<double>(tab, g);
  batch_rows<float>(tab, g);
#else
  std::printf("rigid/batch.hpp not found: the batch rows are left out.\n");
#endif
  sim3_se23_rows<double>(tab);
  sim3_se23_rows<float>(tab);
  tab.group();
  return tab.print() == 0 ? 0 : 1;
}
