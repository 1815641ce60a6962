// rigid::batch — the SO3, SE3 and Euler-angle kernels over arrays of N elements.
//
// Every kernel takes its arrays as Eigen::Ref of a K x N column-major matrix, one element per
// column: K = 4 for rotations (the unit quaternion x, y, z, w: the memory of SO3<T>, see
// as_matrix), 7 for poses (qx, qy, qz, qw, tx, ty, tz; an SE3<T> stores 8 scalars, so a
// std::vector<SE3<T>> is viewed with OuterStride 8), 3 for points, rotation vectors and Euler
// angles (sequence order), 6 for twists (v, w), 9 for rotation matrices (the column-major
// 3x3 matrix). A Ref binds without a copy to a Matrix, a Map of the caller's buffer (any start
// address, any outer stride) or a block of columns; outputs must be writable (a const input
// that needs a copy, e.g. a row-major matrix, is copied). The group is named by the template
// argument, which also fixes the scalar (float or double):
//
//   rigid::batch::exp<rigid::SO3d>(w, q);           // 3xN rotation vectors -> 4xN quaternions
//   rigid::batch::log<rigid::SE3f>(poses, xi);      // 7xN poses -> 6xN twists
//   rigid::batch::to_quaternion<rigid::EulerZXYd>(angles, q);
//
// Results equal the scalar API (SO3::exp, SE3::log, Euler::to_quaternion, ...): the kernels
// evaluate the scalar's own formulas (bit for bit without FMA contraction, within 2 ulp of
// the result's norm with it), except where the scalar calls libm (atan in log, sin/cos in
// SE3 exp), whose polynomial replacements keep the results within 3 ulp, the bound derived
// in tests/test_batch.cpp (measured <= 1.97 with GCC; one SE3 exp input 2.24 with Clang),
// which compares every kernel on random and near-singular inputs. An output may be the very
// same array as an input (in place, e.g. normalize, inverse, rotate of points into
// themselves); partially overlapping arrays are not supported. The column counts are
// checked (std::invalid_argument) once per call.
//
// How it is fast: the columns are staged block by block (detail::batch::kBlock = 16) into
// structure-of-arrays buffers on the stack, and each kernel is a fixed-length loop over the
// block's lanes in plain scalar code without branches (selects on values; sin/cos/atan2 as
// the polynomials of detail/batch_math.hpp; square roots by the SSE/AVX instructions), which
// the compiler vectorises. Inputs outside a polynomial's domain (|w| > pi for SO3 exp, angles
// beyond +-7 rad, Euler angles within a few ulp of gimbal lock, invalid matrices or
// quaternions) are rare; their lanes are recomputed by the scalar API after the block, so
// every case has exactly the scalar semantics. The SO3 and SE3 log, the SE3 exp and every
// Euler kernel run their lanes on vector registers themselves (detail::batch::for_lanes:
// VecD for double, VecF for float, widened to VecD for the polynomials; GCC's and Clang's
// vector extensions): written as scalars, GCC leaves their selects as branches, and so the
// loops scalar, without AVX-512 and at -O2. (Measured, AVX2, us per 1024: Euler -> matrix of
// doubles 56 -> 18, matrix -> Euler 62 -> 28, SE3 exp 39 -> 15; floats' Euler -> quaternion
// 56 -> 18, their log 15 -> 8.)
//
// Not every kernel is staged: where a column is only a few multiply-adds, moving it into the
// SoA buffers and back costs more than the arithmetic saves. Under AVX, SO3 compose,
// quaternion <-> matrix, rotate, and SE3 transform therefore work on contiguous columns in
// registers, 4 doubles or 8 floats a register (detail::batch::AvxRegs: the transposes by
// blends of whole and broadcast loads, unpacks and in-lane shuffles), with the same formulas;
// strided arrays and the last columns take the SoA blocks (or, for SO3 compose, a plain
// column loop).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>
#if defined(__SSE2__) || defined(__AVX__)
#include <immintrin.h>
#endif

#include "rigid/common.hpp"
#include "rigid/detail/batch_math.hpp"
#include "rigid/detail/math.hpp"
#include "rigid/euler.hpp"
#include "rigid/se3.hpp"
#include "rigid/so3.hpp"

namespace rigid::batch {

namespace detail {
template <class T>
struct identity {
  using type = T;
};
}  // namespace detail

/// A read-only K x N array (one element per column, contiguous columns, any outer stride).
template <class T, int K>
using In = Eigen::Ref<const Eigen::Matrix<typename detail::identity<T>::type, K, Eigen::Dynamic>>;
/// A writable K x N array (one element per column, contiguous columns, any outer stride).
template <class T, int K>
using Out = Eigen::Ref<Eigen::Matrix<typename detail::identity<T>::type, K, Eigen::Dynamic>>;

/// What the kernels need to know about a group or angle type G: its scalar, the number of
/// stored scalars per element (`params`) and, for Lie groups, of tangent coordinates (`dof`).
template <class G>
struct traits;
template <class T>
struct traits<SO3<T>> {
  using Scalar = T;
  static constexpr int params = 4;
  static constexpr int dof = 3;
};
template <class T>
struct traits<SE3<T>> {
  using Scalar = T;
  static constexpr int params = 7;
  static constexpr int dof = 6;
};
template <class T, int A0, int A1, int A2>
struct traits<Euler<T, A0, A1, A2>> {
  using Scalar = T;
  static constexpr int params = 3;
  static constexpr int dof = 3;
};

template <class G>
using scalar_t = typename traits<G>::Scalar;

/// A std::vector<SO3<T>> as the 4xN array of its quaternions (x, y, z, w), without a copy.
template <class T>
Eigen::Map<Eigen::Matrix<T, 4, Eigen::Dynamic>> as_matrix(std::vector<SO3<T>>& v) noexcept {
  static_assert(sizeof(SO3<T>) == 4 * sizeof(T) && std::is_standard_layout_v<SO3<T>>,
                "SO3<T> must be exactly its 4 scalars");
  return {v.empty() ? nullptr : v.front().data(), 4, static_cast<Eigen::Index>(v.size())};
}
/// A const std::vector<SO3<T>> as a read-only 4xN array.
template <class T>
Eigen::Map<const Eigen::Matrix<T, 4, Eigen::Dynamic>> as_matrix(
    const std::vector<SO3<T>>& v) noexcept {
  static_assert(sizeof(SO3<T>) == 4 * sizeof(T), "SO3<T> must be exactly its 4 scalars");
  return {v.empty() ? nullptr : v.front().data(), 4, static_cast<Eigen::Index>(v.size())};
}
/// A std::vector<SE3<T>> as the 7xN array of its poses (qx, qy, qz, qw, tx, ty, tz), outer
/// stride 8 (an SE3 stores one padding scalar), without a copy.
template <class T>
Eigen::Map<Eigen::Matrix<T, 7, Eigen::Dynamic>, Eigen::Unaligned, Eigen::OuterStride<8>> as_matrix(
    std::vector<SE3<T>>& v) noexcept {
  static_assert(sizeof(SE3<T>) == 8 * sizeof(T), "SE3<T> must be exactly its 8 scalars");
  return {v.empty() ? nullptr : v.front().data(), 7, static_cast<Eigen::Index>(v.size())};
}
/// A const std::vector<SE3<T>> as a read-only 7xN array (outer stride 8).
template <class T>
Eigen::Map<const Eigen::Matrix<T, 7, Eigen::Dynamic>, Eigen::Unaligned, Eigen::OuterStride<8>>
as_matrix(const std::vector<SE3<T>>& v) noexcept {
  static_assert(sizeof(SE3<T>) == 8 * sizeof(T), "SE3<T> must be exactly its 8 scalars");
  return {v.empty() ? nullptr : v.front().data(), 7, static_cast<Eigen::Index>(v.size())};
}

}  // namespace rigid::batch

// ---------------------------------------------------------------------------------------------
// The block driver: gather K x kBlock inputs into structure-of-arrays buffers, run the body
// over the lanes, scatter the outputs.
// ---------------------------------------------------------------------------------------------
// The staged lanes a kernel body reads and writes are distinct local arrays; saying so lets the
// vectoriser skip its run-time overlap test, which GCC's -O2 cost model does not allow.
#if defined(__GNUC__) || defined(_MSC_VER)
#define RIGID_BATCH_RESTRICT __restrict
#else
#define RIGID_BATCH_RESTRICT
#endif

namespace rigid::detail::batch {

using Index = Eigen::Index;

template <class T, int K>
using Lanes = T[K][kBlock];

[[noreturn]] inline void throw_size_mismatch(const char* who, Index a, Index b) {
  throw std::invalid_argument(std::string("rigid::batch::") + who + ": the arrays have " +
                              std::to_string(a) + " and " + std::to_string(b) +
                              " columns; expected the same number of elements");
}

inline void check_cols(const char* who, Index a, Index b) {
  if (a != b) throw_size_mismatch(who, a, b);
}

// Gather/scatter of the block starting at column i0 (m <= kBlock columns). S > 0 is the
// outer stride known at compile time (contiguous columns, the common case: the compiler then
// turns the transposition into vector loads and shuffles), S = 0 the runtime `stride`. The
// loop over the K rows is unrolled by hand: -O2 (GCC 12) keeps it as a loop of about five
// instructions per scalar, which took half the time of the staged SO3 exp there.
template <int K, int S, class T>
EIGEN_ALWAYS_INLINE void gather(const T* p, Index stride, Index i0, int m,
                                Lanes<T, K>& a) noexcept {
  const Index s = S > 0 ? Index(S) : stride;
  const T* q = p + i0 * s;
  if (m == kBlock) {
    for (int j = 0; j < kBlock; ++j)
#pragma GCC unroll 16
      for (int r = 0; r < K; ++r) a[r][j] = q[j * s + r];
  } else {
    for (int j = 0; j < m; ++j)
#pragma GCC unroll 16
      for (int r = 0; r < K; ++r) a[r][j] = q[j * s + r];
  }
}

template <int K, int S, class T>
EIGEN_ALWAYS_INLINE void scatter(T* p, Index stride, Index i0, int m,
                                 const Lanes<T, K>& a) noexcept {
  const Index s = S > 0 ? Index(S) : stride;
  T* q = p + i0 * s;
  if (m == kBlock) {
    for (int j = 0; j < kBlock; ++j)
#pragma GCC unroll 16
      for (int r = 0; r < K; ++r) q[j * s + r] = a[r][j];
  } else {
    for (int j = 0; j < m; ++j)
#pragma GCC unroll 16
      for (int r = 0; r < K; ++r) q[j * s + r] = a[r][j];
  }
}

template <int KA, int KO, int SA, int SO, class T, class Body>
EIGEN_ALWAYS_INLINE void map1_impl(const T* a, Index sa, T* o, Index so, Index n, Body& body) {
  alignas(64) Lanes<T, KA> in = {};
  alignas(64) Lanes<T, KO> out = {};
  for (Index i0 = 0; i0 < n; i0 += kBlock) {
    const int m = n - i0 < kBlock ? static_cast<int>(n - i0) : kBlock;
    gather<KA, SA>(a, sa, i0, m, in);
    body(in, out, m, i0);
    scatter<KO, SO>(o, so, i0, m, out);
  }
}

/// out = f(a) column by column: body(in, out, m, i0) computes the m <= kBlock valid lanes of
/// the block starting at column i0 (lanes past m hold earlier, finite data and are ignored).
template <int KA, int KO, class T, class Body>
EIGEN_ALWAYS_INLINE void map1(const T* a, Index sa, T* o, Index so, Index n, Body&& body) {
  if (sa == KA && so == KO)
    map1_impl<KA, KO, KA, KO>(a, sa, o, so, n, body);
  else
    map1_impl<KA, KO, 0, 0>(a, sa, o, so, n, body);
}

template <int KA, int KB, int KO, int SA, int SB, int SO, class T, class Body>
EIGEN_ALWAYS_INLINE void map2_impl(const T* a, Index sa, const T* b, Index sb, T* o, Index so,
                                   Index n, Body& body) {
  alignas(64) Lanes<T, KA> ina = {};
  alignas(64) Lanes<T, KB> inb = {};
  alignas(64) Lanes<T, KO> out = {};
  for (Index i0 = 0; i0 < n; i0 += kBlock) {
    const int m = n - i0 < kBlock ? static_cast<int>(n - i0) : kBlock;
    gather<KA, SA>(a, sa, i0, m, ina);
    gather<KB, SB>(b, sb, i0, m, inb);
    body(ina, inb, out, m, i0);
    scatter<KO, SO>(o, so, i0, m, out);
  }
}

/// out = f(a, b) column by column, as map1.
template <int KA, int KB, int KO, class T, class Body>
EIGEN_ALWAYS_INLINE void map2(const T* a, Index sa, const T* b, Index sb, T* o, Index so, Index n,
                              Body&& body) {
  if (sa == KA && sb == KB && so == KO)
    map2_impl<KA, KB, KO, KA, KB, KO>(a, sa, b, sb, o, so, n, body);
  else
    map2_impl<KA, KB, KO, 0, 0, 0>(a, sa, b, sb, o, so, n, body);
}

/// out = sqrt(x) lane by lane, correctly rounded as std::sqrt. Neither GCC nor Clang
/// vectorises a loop over std::sqrt while errno may have to be set (the default), and Eigen's
/// AVX-512 packet sqrt is an approximation under its default EIGEN_FAST_MATH, so on x86 the
/// IEEE square-root instructions are called directly (SSE2 is part of x86-64; 256 bits also
/// under AVX-512, whose _mm512_sqrt_pd trips GCC 12's -Wuninitialized, GCC bug 105593);
/// elsewhere a plain loop.
template <class T>
EIGEN_ALWAYS_INLINE void sqrt_lanes(const T (&x)[kBlock], T (&out)[kBlock]) noexcept {
#if defined(__AVX__)
  if constexpr (std::is_same_v<T, double>) {
    for (int j = 0; j < kBlock; j += 4)
      _mm256_storeu_pd(out + j, _mm256_sqrt_pd(_mm256_loadu_pd(x + j)));
    return;
  } else if constexpr (std::is_same_v<T, float>) {
    for (int j = 0; j < kBlock; j += 8)
      _mm256_storeu_ps(out + j, _mm256_sqrt_ps(_mm256_loadu_ps(x + j)));
    return;
  }
#elif defined(__SSE2__)
  if constexpr (std::is_same_v<T, double>) {
    for (int j = 0; j < kBlock; j += 2) _mm_storeu_pd(out + j, _mm_sqrt_pd(_mm_loadu_pd(x + j)));
    return;
  } else if constexpr (std::is_same_v<T, float>) {
    for (int j = 0; j < kBlock; j += 4) _mm_storeu_ps(out + j, _mm_sqrt_ps(_mm_loadu_ps(x + j)));
    return;
  }
#endif
  for (int j = 0; j < kBlock; ++j) out[j] = std::sqrt(x[j]);
}

/// Copies a column of the staged lanes into a fixed-size vector (scalar fix-up paths).
template <int K, class T>
Eigen::Matrix<T, K, 1> lane(const Lanes<T, K>& a, int j) noexcept {
  Eigen::Matrix<T, K, 1> v;
  for (int r = 0; r < K; ++r) v[r] = a[r][j];
  return v;
}
template <int K, class T, class D>
void set_lane(Lanes<T, K>& a, int j, const Eigen::MatrixBase<D>& v) noexcept {
  for (int r = 0; r < K; ++r) a[r][j] = v[r];
}

/// The rotation of a unit quaternion (x, y, z, w) as SO3's operator* computes it.
template <class T>
EIGEN_ALWAYS_INLINE void so3_rotate(T x, T y, T z, T w, T p0, T p1, T p2, T& o0, T& o1,
                                    T& o2) noexcept {
  const T two = splat_as(p0, 2.0);  // T a scalar or VecD
  const T tx = two * (y * p2 - z * p1);
  const T ty = two * (z * p0 - x * p2);
  const T tz = two * (x * p1 - y * p0);
  o0 = p0 + w * tx + (y * tz - z * ty);
  o1 = p1 + w * ty + (z * tx - x * tz);
  o2 = p2 + w * tz + (x * ty - y * tx);
}

/// R p + o for the unit quaternion (x, y, z, w), as SE3's operator* computes it.
template <class T>
EIGEN_ALWAYS_INLINE void se3_rotate(T x, T y, T z, T w, T px, T py, T pz, T ox, T oy, T oz, T& r0,
                                    T& r1, T& r2) noexcept {
  const T cx = y * pz - z * py, cy = z * px - x * pz, cz = x * py - y * px;
  const T ex = w * cx + (y * cz - z * cy);
  const T ey = w * cy + (z * cx - x * cz);
  const T ez = w * cz + (x * cy - y * cx);
  const T two = splat_as(px, 2.0);  // T a scalar or VecD
  r0 = px + two * ex + ox;
  r1 = py + two * ey + oy;
  r2 = pz + two * ez + oz;
}

/// The Hamilton product with SO3's Newton step towards unit norm.
template <class T>
EIGEN_ALWAYS_INLINE void quat_product(T ax, T ay, T az, T aw, T bx, T by, T bz, T bw, T& ox, T& oy,
                                      T& oz, T& ow) noexcept {
  const T x = aw * bx + ax * bw + ay * bz - az * by;
  const T y = aw * by - ax * bz + ay * bw + az * bx;
  const T z = aw * bz + ax * by - ay * bx + az * bw;
  const T w = aw * bw - ax * bx - ay * by - az * bz;
  const T k = unit_norm_correction((x * x + y * y) + (z * z + w * w));
  ox = x * k;
  oy = y * k;
  oz = z * k;
  ow = w * k;
}

/// o_i = a_i * b_i over n quaternion columns by quat_product, column by column (a with
/// stride 0 is one quaternion for all). S > 0: every stride is S, known at compile time, so
/// the loop vectoriser can use its interleaved accesses (with a run-time overlap test: in
/// place stays correct, as every column is read before it is written).
template <int S, class T>
EIGEN_ALWAYS_INLINE void compose_columns(const T* a, Index sa, const T* b, Index sb, T* o, Index so,
                                         Index n) noexcept {
  const Index ta = S > 0 && sa != 0 ? Index(S) : sa;
  const Index tb = S > 0 ? Index(S) : sb, to = S > 0 ? Index(S) : so;
  for (Index i = 0; i < n; ++i) {
    const T* x = a + i * ta;
    const T* y = b + i * tb;
    T r0, r1, r2, r3;
    quat_product(x[0], x[1], x[2], x[3], y[0], y[1], y[2], y[3], r0, r1, r2, r3);
    T* p = o + i * to;
    p[0] = r0;
    p[1] = r1;
    p[2] = r2;
    p[3] = r3;
  }
}

/// canonical_sign(x, y, z, w) as selects (T a scalar or VecD).
template <class T>
EIGEN_ALWAYS_INLINE T canonical_sign_select(T x, T y, T z, T w) noexcept {
  const T one = splat_as(x, 1.0), minus_one = splat_as(x, -1.0);
  const T first = x != 0 ? x : (y != 0 ? y : z);
  const T s0 = first < 0 ? minus_one : one;
  return w > 0 ? one : (w < 0 ? minus_one : s0);
}

/// The rotation part of log on lanes (T a scalar or VecD; S the scalar of the result):
/// w = k (x, y, z) with k = 2 sign c, c = atan(|v|/|w|)/|v| as detail::unit_log_coefficient
/// (the angle by the polynomial atan2, in double), given n2 = |v|^2 and n = sqrt(n2). Also
/// returns c and aw = |qw|, which SE3's log needs.
template <class S, class T>
EIGEN_ALWAYS_INLINE void so3_log_lanes(T x, T y, T z, T qw, T n2, T n, T& w0, T& w1, T& w2, T& c,
                                       T& aw) noexcept {
  aw = lane_abs(qw);
  const T h = narrow<T>(atan2<true>(widen(n), widen(aw)));
  // c = (1 - n2/(3 aw^2))/aw for n2 < eps, else h/n: the operands selected, one division.
  const auto small = n2 < epsilon<S>();
  const T num_small = S(1) - n2 / (S(3) * aw * aw);
  c = (small ? num_small : h) / (small ? aw : n);
  const T k = S(2) * canonical_sign_select(x, y, z, qw) * c;
  w0 = k * x;
  w1 = k * y;
  w2 = k * z;
}

/// wrap_angle_once as selects: (-3 pi, 3 pi] -> (-pi, pi].
template <class V>
EIGEN_ALWAYS_INLINE V wrap_once_select(V x) noexcept {
  using S = lane_scalar_t<V>;
  const S p = pi<S>();
  const V two_pi = splat_as(x, S(2) * p);
  return x - (x > p ? two_pi : (x <= -p ? -two_pi : splat_as(x, 0.0)));
}

#if defined(__AVX__)
// Four contiguous columns at a time in AVX registers, for the conversions whose staging
// through the SoA buffers costs more than their arithmetic (4 <-> 9 scalars a column): the
// transposes are done in registers (unpack + lane permute), so the columns are read and
// written as whole vectors. GCC and Clang both define __m256d as a vector type with the
// arithmetic operators, so the formulas below read as the scalar ones.
#define RIGID_BATCH_AVX_COLUMNS 1

/// In-register transpose of the 4x4 block whose rows are a0..a3.
EIGEN_ALWAYS_INLINE void transpose4(__m256d& a0, __m256d& a1, __m256d& a2, __m256d& a3) noexcept {
  const __m256d t0 = _mm256_unpacklo_pd(a0, a1), t1 = _mm256_unpackhi_pd(a0, a1);
  const __m256d t2 = _mm256_unpacklo_pd(a2, a3), t3 = _mm256_unpackhi_pd(a2, a3);
  a0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  a1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  a2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  a3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

/// The 128-bit pair p[0], p[1] in both halves of a register: a load, no shuffle.
EIGEN_ALWAYS_INLINE __m256d load_pair2(const double* p) noexcept {
  return _mm256_broadcast_pd(reinterpret_cast<const __m128d*>(p));
}

/// Loads entries 0..3 of the 4 columns at p, p + s, p + 2 s, p + 3 s (s >= 4) as the rows
/// e_k = (entry k of column 0, ..., entry k of column 3). Each row pair is built from one
/// whole-column load and one broadcast pair joined by an in-lane blend, then one unpack per
/// row: no lane-crossing shuffle at all. Those (vinsertf128, vperm2f128) issue once per cycle
/// on Zen 3, blends and unpacks twice; measured: SO3 compose one-by-many 1.98 -> 1.78 us per
/// 1024 against the 128-bit inserts.
EIGEN_ALWAYS_INLINE void load4x4(const double* p, Index s, __m256d& e0, __m256d& e1, __m256d& e2,
                                 __m256d& e3) noexcept {
  // r0 = (c0[0], c0[1] | c2[0], c2[1]), r2 = (c0[2], c0[3] | c2[2], c2[3]); r1, r3 for c1, c3.
  const __m256d r0 = _mm256_blend_pd(_mm256_loadu_pd(p), load_pair2(p + 2 * s), 0xC);
  const __m256d r1 = _mm256_blend_pd(_mm256_loadu_pd(p + s), load_pair2(p + 3 * s), 0xC);
  const __m256d r2 = _mm256_blend_pd(load_pair2(p + 2), _mm256_loadu_pd(p + 2 * s), 0xC);
  const __m256d r3 = _mm256_blend_pd(load_pair2(p + s + 2), _mm256_loadu_pd(p + 3 * s), 0xC);
  e0 = _mm256_unpacklo_pd(r0, r1);
  e1 = _mm256_unpackhi_pd(r0, r1);
  e2 = _mm256_unpacklo_pd(r2, r3);
  e3 = _mm256_unpackhi_pd(r2, r3);
}

/// The inverse of load4x4 (s >= 4): one unpack per row, one lane swap per two columns and
/// in-lane blends, then every column written whole (half the stores of 128-bit halves).
EIGEN_ALWAYS_INLINE void store4x4(double* p, Index s, __m256d e0, __m256d e1, __m256d e2,
                                  __m256d e3) noexcept {
  // t0 = (c0[0], c0[1] | c2[0], c2[1]), t2 = (c0[2], c0[3] | c2[2], c2[3]); u0 = (t0 hi | t2 lo).
  const __m256d t0 = _mm256_unpacklo_pd(e0, e1), t1 = _mm256_unpackhi_pd(e0, e1);
  const __m256d t2 = _mm256_unpacklo_pd(e2, e3), t3 = _mm256_unpackhi_pd(e2, e3);
  const __m256d u0 = _mm256_permute2f128_pd(t0, t2, 0x21);
  const __m256d u1 = _mm256_permute2f128_pd(t1, t3, 0x21);
  _mm256_storeu_pd(p, _mm256_blend_pd(t0, u0, 0xC));
  _mm256_storeu_pd(p + s, _mm256_blend_pd(t1, u1, 0xC));
  _mm256_storeu_pd(p + 2 * s, _mm256_blend_pd(u0, t2, 0xC));
  _mm256_storeu_pd(p + 3 * s, _mm256_blend_pd(u1, t3, 0xC));
}

/// Loads the 4 contiguous 3-scalar columns (points) at p, 12 doubles x0 y0 z0 x1 ... z3, as
/// the rows x, y, z in column order. Each row pair comes from a whole-register load and a
/// broadcast pair joined by an in-lane blend (as load4x4), then one unpack or shuffle per
/// row: no lane-crossing shuffle, and no load past p + 11.
EIGEN_ALWAYS_INLINE void load3x4(const double* p, __m256d& x, __m256d& y, __m256d& z) noexcept {
  const __m256d r0 = _mm256_blend_pd(_mm256_loadu_pd(p), load_pair2(p + 6), 0xC);  // x0 y0 x2 y2
  const __m256d r1 =
      _mm256_blend_pd(_mm256_loadu_pd(p + 3), load_pair2(p + 9), 0xC);  // x1 y1 x3 y3
  const __m256d r2 = _mm256_blend_pd(_mm256_loadu_pd(p + 2), load_pair2(p + 8), 0xC);   // z0 . z2 .
  const __m256d r3 = _mm256_blend_pd(_mm256_loadu_pd(p + 4), load_pair2(p + 10), 0xC);  // . z1 . z3
  x = _mm256_unpacklo_pd(r0, r1);
  y = _mm256_unpackhi_pd(r0, r1);
  z = _mm256_shuffle_pd(r2, r3, 0xA);
}

/// The inverse of load3x4: the 4 points written back to p as 3 whole registers.
EIGEN_ALWAYS_INLINE void store3x4(double* p, __m256d x, __m256d y, __m256d z) noexcept {
  const __m256d r0 = _mm256_unpacklo_pd(x, y);   // x0 y0 | x2 y2
  const __m256d r1 = _mm256_unpackhi_pd(x, y);   // x1 y1 | x3 y3
  const __m256d zx = _mm256_unpacklo_pd(z, r1);  // z0 x1 | z2 x3
  const __m256d yz = _mm256_unpackhi_pd(r1, z);  // y1 z1 | y3 z3
  _mm256_storeu_pd(p, _mm256_permute2f128_pd(r0, zx, 0x20));
  _mm256_storeu_pd(p + 4, _mm256_blend_pd(yz, r0, 0xC));
  _mm256_storeu_pd(p + 8, _mm256_permute2f128_pd(zx, yz, 0x31));
}

/// As load4x4 from 128-bit loads and inserts, for the 9-scalar matrix columns: at that
/// stride load4x4's whole-column loads often straddle cache lines, and SO3 from_matrix ran
/// about 10% slower with them (4.0 -> 4.4 us per 1024, unchecked).
EIGEN_ALWAYS_INLINE void load4x4_halves(const double* p, Index s, __m256d& e0, __m256d& e1,
                                        __m256d& e2, __m256d& e3) noexcept {
  const __m256d r0 =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_loadu_pd(p + 2 * s), 1);
  const __m256d r1 =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p + s)), _mm_loadu_pd(p + 3 * s), 1);
  const __m256d r2 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p + 2)),
                                          _mm_loadu_pd(p + 2 * s + 2), 1);
  const __m256d r3 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p + s + 2)),
                                          _mm_loadu_pd(p + 3 * s + 2), 1);
  e0 = _mm256_unpacklo_pd(r0, r1);
  e1 = _mm256_unpackhi_pd(r0, r1);
  e2 = _mm256_unpacklo_pd(r2, r3);
  e3 = _mm256_unpackhi_pd(r2, r3);
}

/// Reads 4 contiguous 9-scalar columns (column-major 3x3 matrices) from p as the 9 vectors
/// e[k] = (entry k of column 0, ..., entry k of column 3).
EIGEN_ALWAYS_INLINE void load9x4(const double* p, __m256d (&e)[9]) noexcept {
  load4x4_halves(p, 9, e[0], e[1], e[2], e[3]);
  load4x4_halves(p + 4, 9, e[4], e[5], e[6], e[7]);
  e[8] = _mm256_set_pd(p[35], p[26], p[17], p[8]);
}

/// The inverse of load9x4: 8 vector stores and 4 scalar ones instead of 36 scalar stores.
EIGEN_ALWAYS_INLINE void store9x4(double* p, __m256d (&e)[9]) noexcept {
  transpose4(e[0], e[1], e[2], e[3]);
  transpose4(e[4], e[5], e[6], e[7]);
  const __m128d lo = _mm256_castpd256_pd128(e[8]), hi = _mm256_extractf128_pd(e[8], 1);
  _mm256_storeu_pd(p, e[0]);
  _mm256_storeu_pd(p + 4, e[4]);
  _mm_store_sd(p + 8, lo);
  _mm256_storeu_pd(p + 9, e[1]);
  _mm256_storeu_pd(p + 13, e[5]);
  _mm_storeh_pd(p + 17, lo);
  _mm256_storeu_pd(p + 18, e[2]);
  _mm256_storeu_pd(p + 22, e[6]);
  _mm_store_sd(p + 26, hi);
  _mm256_storeu_pd(p + 27, e[3]);
  _mm256_storeu_pd(p + 31, e[7]);
  _mm_storeh_pd(p + 35, hi);
}

/// In each 128-bit half on its own, the 4x4 transpose of the rows r0..r3: one unpack and
/// one shuffle per row, none crossing halves. The one transpose of the float kernels below.
EIGEN_ALWAYS_INLINE void transpose4_halves(__m256& r0, __m256& r1, __m256& r2,
                                           __m256& r3) noexcept {
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
  r0 = _mm256_shuffle_ps(t0, t2, 0x44);
  r1 = _mm256_shuffle_ps(t0, t2, 0xEE);
  r2 = _mm256_shuffle_ps(t1, t3, 0x44);
  r3 = _mm256_shuffle_ps(t1, t3, 0xEE);
}

/// Loads the 8 contiguous 4-float columns at p as the rows e_k = (entry k of each column),
/// in the lane order (0, 2, 4, 6 | 1, 3, 5, 7): each 128-bit half transposes on its own, so
/// no shuffle crosses halves (those issue once per cycle on Zen 3, in-lane ones twice). An
/// element-wise kernel does not see the order, and store8x4f puts the columns back.
EIGEN_ALWAYS_INLINE void load8x4f(const float* p, __m256& e0, __m256& e1, __m256& e2,
                                  __m256& e3) noexcept {
  // Register r holds columns 2r (low half) and 2r + 1 (high half).
  e0 = _mm256_loadu_ps(p);
  e1 = _mm256_loadu_ps(p + 8);
  e2 = _mm256_loadu_ps(p + 16);
  e3 = _mm256_loadu_ps(p + 24);
  transpose4_halves(e0, e1, e2, e3);
}

/// The inverse of load8x4f: the 8 columns written back to p as 4 whole registers.
EIGEN_ALWAYS_INLINE void store8x4f(float* p, __m256 e0, __m256 e1, __m256 e2, __m256 e3) noexcept {
  transpose4_halves(e0, e1, e2, e3);  // its own inverse
  _mm256_storeu_ps(p, e0);
  _mm256_storeu_ps(p + 8, e1);
  _mm256_storeu_ps(p + 16, e2);
  _mm256_storeu_ps(p + 24, e3);
}

/// The 4 floats p[0..3] in both halves of a register: a load, no shuffle.
EIGEN_ALWAYS_INLINE __m256 load_quad2(const float* p) noexcept {
  return _mm256_broadcast_ps(reinterpret_cast<const __m128*>(p));
}

/// As load8x4f, but in column order (0 1 2 3 | 4 5 6 7), the order of load3x8f's points,
/// and for any stride s >= 4 between the columns (entries 0..3 of each are read): register r
/// is first built as (column r | column r + 4) by a blend of a whole-register load and a
/// broadcast half. For the kernels that pair quaternions with points. Reads up to p + 7 s + 3
/// and, through the whole-register loads, p + 3 s + 7.
EIGEN_ALWAYS_INLINE void load8x4f_ordered(const float* p, Index s, __m256& e0, __m256& e1,
                                          __m256& e2, __m256& e3) noexcept {
  auto pair = [&](int c) {
    return _mm256_blend_ps(_mm256_loadu_ps(p + s * c), load_quad2(p + s * (c + 4)), 0xF0);
  };
  e0 = pair(0);
  e1 = pair(1);
  e2 = pair(2);
  e3 = pair(3);
  transpose4_halves(e0, e1, e2, e3);
}

/// Loads the 8 contiguous 3-float columns (points) at p (24 floats) as the rows x, y, z in
/// column order. The 12-float runs of points 0-3 and 4-7 are first put side by side in the
/// two halves (blends of whole-register and broadcast loads, none past p + 23); then 5
/// in-lane shuffles transpose both halves at once.
EIGEN_ALWAYS_INLINE void load3x8f(const float* p, __m256& x, __m256& y, __m256& z) noexcept {
  // In each half a = (x0 y0 z0 x1), b = (y1 z1 x2 y2), c = (z2 x3 y3 z3) of its 4 points.
  const __m256 a = _mm256_blend_ps(_mm256_loadu_ps(p), load_quad2(p + 12), 0xF0);
  const __m256 b = _mm256_blend_ps(load_quad2(p + 4), _mm256_loadu_ps(p + 12), 0xF0);
  const __m256 c = _mm256_blend_ps(_mm256_loadu_ps(p + 8), load_quad2(p + 20), 0xF0);
  const __m256 t = _mm256_shuffle_ps(b, c, _MM_SHUFFLE(2, 1, 3, 2));  // x2 y2 x3 y3
  const __m256 u = _mm256_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 2, 1));  // y0 z0 y1 z1
  x = _mm256_shuffle_ps(a, t, _MM_SHUFFLE(2, 0, 3, 0));
  y = _mm256_shuffle_ps(u, t, _MM_SHUFFLE(3, 1, 2, 0));
  z = _mm256_shuffle_ps(u, c, _MM_SHUFFLE(3, 0, 3, 1));
}

/// The inverse of load3x8f: 7 in-lane shuffles, then the halves joined into 3 whole stores.
EIGEN_ALWAYS_INLINE void store3x8f(float* p, __m256 x, __m256 y, __m256 z) noexcept {
  const __m256 xy0 = _mm256_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0));   // x0 x2 y0 y2
  const __m256 xy1 = _mm256_shuffle_ps(x, y, _MM_SHUFFLE(3, 1, 3, 1));   // x1 x3 y1 y3
  const __m256 zx = _mm256_shuffle_ps(z, x, _MM_SHUFFLE(3, 1, 2, 0));    // z0 z2 x1 x3
  const __m256 yz = _mm256_shuffle_ps(xy1, z, _MM_SHUFFLE(3, 1, 3, 2));  // y1 y3 z1 z3
  const __m256 a = _mm256_shuffle_ps(xy0, zx, _MM_SHUFFLE(2, 0, 2, 0));  // x0 y0 z0 x1
  const __m256 b = _mm256_shuffle_ps(yz, xy0, _MM_SHUFFLE(3, 1, 2, 0));  // y1 z1 x2 y2
  const __m256 c = _mm256_shuffle_ps(zx, yz, _MM_SHUFFLE(3, 1, 3, 1));   // z2 x3 y3 z3
  _mm256_storeu_ps(p, _mm256_permute2f128_ps(a, b, 0x20));
  _mm256_storeu_ps(p + 8, _mm256_blend_ps(c, a, 0xF0));
  _mm256_storeu_ps(p + 16, _mm256_permute2f128_ps(b, c, 0x31));
}

/// Writes 9 entry vectors e[k] (lanes in load8x4f's order) as 8 contiguous 9-float matrix
/// columns at p: entries 0..7 by an 8x8 transpose (in-lane unpacks and shuffles, then one
/// lane swap per column) and one whole store per column, entry 8 by scalar stores.
EIGEN_ALWAYS_INLINE void store9x8f(float* p, const __m256 (&e)[9]) noexcept {
  __m256 s[8];
  for (int k = 0; k < 8; ++k) s[k] = e[k];
  transpose4_halves(s[0], s[1], s[2], s[3]);
  transpose4_halves(s[4], s[5], s[6], s[7]);
  // s[j] holds entries 0..3 (low half) of the column in lane j and of the one in lane j + 4
  // (high half); s[j + 4] entries 4..7 of the same two. Lane j is column 2 j, lane j + 4
  // column 2 j + 1 (load8x4f).
  alignas(32) float e8[8];
  _mm256_store_ps(e8, e[8]);
  for (int j = 0; j < 4; ++j) {
    _mm256_storeu_ps(p + 18 * j, _mm256_permute2f128_ps(s[j], s[j + 4], 0x20));
    _mm256_storeu_ps(p + 18 * j + 9, _mm256_permute2f128_ps(s[j], s[j + 4], 0x31));
    p[18 * j + 8] = e8[j];
    p[18 * j + 17] = e8[j + 4];
  }
}

/// Reads 8 contiguous 9-float columns (column-major 3x3 matrices) from p as the 9 vectors
/// e[k] = (entry k of each column) in load8x4f's lane order (columns 0 2 4 6 | 1 3 5 7), the
/// inverse of store9x8f: one whole load of entries 0..7 per column (none past p + 70), an
/// in-lane 4x4 transpose per half, one lane swap per entry; entry 8 by scalar loads.
EIGEN_ALWAYS_INLINE void load9x8f(const float* p, __m256 (&e)[9]) noexcept {
  __m256 s[8];
  // s[4 h + k] = (entry k of 4 columns | entry k + 4 of them): columns 0 2 4 6 for h = 0,
  // 1 3 5 7 for h = 1.
  for (int h = 0; h < 2; ++h) {
    for (int c = 0; c < 4; ++c) s[4 * h + c] = _mm256_loadu_ps(p + 9 * h + 18 * c);
    transpose4_halves(s[4 * h], s[4 * h + 1], s[4 * h + 2], s[4 * h + 3]);
  }
  for (int k = 0; k < 4; ++k) {
    e[k] = _mm256_permute2f128_ps(s[k], s[4 + k], 0x20);
    e[k + 4] = _mm256_permute2f128_ps(s[k], s[4 + k], 0x31);
  }
  e[8] = _mm256_set_ps(p[71], p[53], p[35], p[17], p[62], p[44], p[26], p[8]);
}

/// The AVX register of T and its transposing loads and stores of contiguous columns, `cols`
/// per register: quaternions (as the rows x, y, z, w; `load` in any lane order, which
/// element-wise kernels do not see and `store` undoes), points (x, y, z) and 3x3 matrices
/// (9 entries); plain unaligned loads and stores of a register (loadu, storeu); plus the masks
/// and selects of Shepperd's pivot. The register kernels below are written once over it; the
/// two specialisations are the same members over the _pd and _ps intrinsics.
template <class T>
struct AvxRegs;
template <>
struct AvxRegs<double> {
  using V = __m256d;
  static constexpr int cols = 4;
  static V splat(double c) noexcept { return _mm256_set1_pd(c); }
  static V loadu(const double* p) noexcept { return _mm256_loadu_pd(p); }
  static void storeu(double* p, V v) noexcept { _mm256_storeu_pd(p, v); }
  static void load(const double* p, V& x, V& y, V& z, V& w) noexcept { load4x4(p, 4, x, y, z, w); }
  static void store(double* p, V x, V y, V z, V w) noexcept { store4x4(p, 4, x, y, z, w); }
  /// load, in the column order of load_points, for any stride s >= 4 between the columns.
  static void load_ordered(const double* p, Index s, V& x, V& y, V& z, V& w) noexcept {
    load4x4(p, s, x, y, z, w);
  }
  static void load_points(const double* p, V& x, V& y, V& z) noexcept { load3x4(p, x, y, z); }
  static void store_points(double* p, V x, V y, V z) noexcept { store3x4(p, x, y, z); }
  /// 9 entry vectors (lanes in load's order) as `cols` contiguous 3x3 column-major matrices.
  static void store_matrices(double* p, V (&e)[9]) noexcept { store9x4(p, e); }
  /// The inverse of store_matrices.
  static void load_matrices(const double* p, V (&e)[9]) noexcept { load9x4(p, e); }
  // Ordered compares (false on NaN), masks and selects, as the scalar code's `&&` and `?:`.
  static V gt(V a, V b) noexcept { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static V ge(V a, V b) noexcept { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
  static V mask_and(V a, V b) noexcept { return _mm256_and_pd(a, b); }
  static V mask_or(V a, V b) noexcept { return _mm256_or_pd(a, b); }
  static V mask_andnot(V a, V b) noexcept { return _mm256_andnot_pd(a, b); }     // ~a & b
  static V select(V m, V a, V b) noexcept { return _mm256_blendv_pd(b, a, m); }  // m ? a : b
  static V sqrt(V a) noexcept { return _mm256_sqrt_pd(a); }
  /// Whether every lane of a is <= c (false for a NaN lane).
  static bool all_le(V a, double c) noexcept {
    return _mm256_movemask_pd(_mm256_cmp_pd(a, splat(c), _CMP_LE_OQ)) == 0xF;
  }
};
template <>
struct AvxRegs<float> {
  using V = __m256;
  static constexpr int cols = 8;
  static V splat(float c) noexcept { return _mm256_set1_ps(c); }
  static V loadu(const float* p) noexcept { return _mm256_loadu_ps(p); }
  static void storeu(float* p, V v) noexcept { _mm256_storeu_ps(p, v); }
  static void load(const float* p, V& x, V& y, V& z, V& w) noexcept { load8x4f(p, x, y, z, w); }
  static void store(float* p, V x, V y, V z, V w) noexcept { store8x4f(p, x, y, z, w); }
  static void load_ordered(const float* p, Index s, V& x, V& y, V& z, V& w) noexcept {
    load8x4f_ordered(p, s, x, y, z, w);
  }
  static void load_points(const float* p, V& x, V& y, V& z) noexcept { load3x8f(p, x, y, z); }
  static void store_points(float* p, V x, V y, V z) noexcept { store3x8f(p, x, y, z); }
  static void store_matrices(float* p, V (&e)[9]) noexcept { store9x8f(p, e); }
  static void load_matrices(const float* p, V (&e)[9]) noexcept { load9x8f(p, e); }
  static V gt(V a, V b) noexcept { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  static V ge(V a, V b) noexcept { return _mm256_cmp_ps(a, b, _CMP_GE_OQ); }
  static V mask_and(V a, V b) noexcept { return _mm256_and_ps(a, b); }
  static V mask_or(V a, V b) noexcept { return _mm256_or_ps(a, b); }
  static V mask_andnot(V a, V b) noexcept { return _mm256_andnot_ps(a, b); }
  static V select(V m, V a, V b) noexcept { return _mm256_blendv_ps(b, a, m); }
  static V sqrt(V a) noexcept { return _mm256_sqrt_ps(a); }
  static bool all_le(V a, float c) noexcept {
    return _mm256_movemask_ps(_mm256_cmp_ps(a, splat(c), _CMP_LE_OQ)) == 0xFF;
  }
};

/// quat_product of 2 AvxRegs<T>::cols contiguous quaternion columns a (or, OneA, the one
/// quaternion a broadcast) and b into o (8 doubles or 16 floats): the columns are transposed
/// in registers, so the loads and stores are whole vectors (the loop vectoriser's own
/// 8-lane interleaving is slower than Eigen). Every column is read before any is written,
/// so o may be a or b.
template <bool OneA, class T>
EIGEN_ALWAYS_INLINE void quat_product_regs(const T* a, const T* b, T* o) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  constexpr int n = 4 * R::cols;  // scalars per group
  // Two groups per call, all loads first: more independent work in flight.
  V ax[2], ay[2], az[2], aw[2], bx[2], by[2], bz[2], bw[2];
  for (int g = 0; g < 2; ++g) {
    if constexpr (OneA) {
      ax[g] = R::splat(a[0]);
      ay[g] = R::splat(a[1]);
      az[g] = R::splat(a[2]);
      aw[g] = R::splat(a[3]);
    } else {
      R::load(a + n * g, ax[g], ay[g], az[g], aw[g]);
    }
    R::load(b + n * g, bx[g], by[g], bz[g], bw[g]);
  }
  const V half = R::splat(T(0.5)), three_halves = R::splat(T(1.5));
  for (int g = 0; g < 2; ++g) {
    const V x = aw[g] * bx[g] + ax[g] * bw[g] + ay[g] * bz[g] - az[g] * by[g];
    const V y = aw[g] * by[g] - ax[g] * bz[g] + ay[g] * bw[g] + az[g] * bx[g];
    const V z = aw[g] * bz[g] + ax[g] * by[g] - ay[g] * bx[g] + az[g] * bw[g];
    const V w = aw[g] * bw[g] - ax[g] * bx[g] - ay[g] * by[g] - az[g] * bz[g];
    const V k = three_halves - half * ((x * x + y * y) + (z * z + w * w));
    R::store(o + n * g, x * k, y * k, z * k, w * k);
  }
}

/// so3_rotate of 2 AvxRegs<T>::cols contiguous points p (8 of doubles, 16 of floats) by the
/// quaternions of as many contiguous columns q or, OneQ, by the one quaternion q broadcast;
/// into o (may be p: every point is read before any is written). Two groups per call, all
/// loads first, as quat_product_regs.
template <bool OneQ, class T>
EIGEN_ALWAYS_INLINE void rotate_points_regs(const T* q, const T* p, T* o) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  constexpr int n = R::cols;
  V x[2], y[2], z[2], w[2], px[2], py[2], pz[2];
  for (int g = 0; g < 2; ++g) {
    if constexpr (OneQ) {
      x[g] = R::splat(q[0]);
      y[g] = R::splat(q[1]);
      z[g] = R::splat(q[2]);
      w[g] = R::splat(q[3]);
    } else {
      R::load_ordered(q + 4 * n * g, 4, x[g], y[g], z[g], w[g]);
    }
    R::load_points(p + 3 * n * g, px[g], py[g], pz[g]);
  }
  for (int g = 0; g < 2; ++g) {
    V ox, oy, oz;
    so3_rotate(x[g], y[g], z[g], w[g], px[g], py[g], pz[g], ox, oy, oz);
    R::store_points(o + 3 * n * g, ox, oy, oz);
  }
}

/// R p + t of 2 AvxRegs<T>::cols contiguous points p for the 3x4 matrix [R t] given row by
/// row in m, as the staged kernel of batch::transform(pose, ...); o may be p.
template <class T>
EIGEN_ALWAYS_INLINE void transform_points_regs(const T (&m)[12], const T* p, T* o) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  constexpr int n = R::cols;
  V px[2], py[2], pz[2];
  for (int g = 0; g < 2; ++g) R::load_points(p + 3 * n * g, px[g], py[g], pz[g]);
  V r[12];
  for (int k = 0; k < 12; ++k) r[k] = R::splat(m[k]);
  for (int g = 0; g < 2; ++g) {
    const V x = px[g], y = py[g], z = pz[g];
    R::store_points(o + 3 * n * g, r[0] * x + r[1] * y + r[2] * z + r[3],
                    r[4] * x + r[5] * y + r[6] * z + r[7], r[8] * x + r[9] * y + r[10] * z + r[11]);
  }
}

/// se3_rotate (R p + t) of AvxRegs<T>::cols contiguous points p by the poses of as many
/// columns at a (stride s >= 7: quaternion, then translation); o may be p. The translations
/// load as entries 4..7 of each column, so for s = 7 one more column must follow the group
/// (the caller leaves the last group to the staged blocks). One group per call: the 10 input
/// rows fill the registers.
template <class T>
EIGEN_ALWAYS_INLINE void transform_poses_regs(const T* a, Index s, const T* p, T* o) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  V x, y, z, w, tx, ty, tz, pad, px, py, pz, ox, oy, oz;
  R::load_ordered(a, s, x, y, z, w);
  R::load_ordered(a + 4, s, tx, ty, tz, pad);
  R::load_points(p, px, py, pz);
  se3_rotate(x, y, z, w, px, py, pz, tx, ty, tz, ox, oy, oz);
  R::store_points(o, ox, oy, oz);
}

/// SO3::matrix of AvxRegs<T>::cols contiguous quaternion columns q (x, y, z, w) into as many
/// 9-scalar matrix columns r (detail::quat_to_matrix_entries).
template <class T>
EIGEN_ALWAYS_INLINE void quat_to_matrix_regs(const T* q, T* r) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  V x, y, z, w, e[9];
  R::load(q, x, y, z, w);
  rigid::detail::quat_to_matrix_entries(x, y, z, w, e, R::splat(T(1)), R::splat(T(2)));
  R::store_matrices(r, e);
}

/// Shepperd's largest pivot (detail::shepperd_row, as SO3::from_matrix) on the 9 entry
/// vectors m of AvxRegs<T>::cols matrices (lanes in load_matrices' order), written as as
/// many contiguous quaternion columns to o.
template <class T>
EIGEN_ALWAYS_INLINE void matrix_to_quat_regs(const typename AvxRegs<T>::V (&m)[9], T* o) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  const V one = R::splat(T(1));
  V x, y, z, w;
  rigid::detail::shepperd_row<R>(m, one, x, y, z, w);
  const V k = one / R::sqrt(x * x + y * y + z * z + w * w);
  R::store(o, x * k, y * k, z * k, w * k);
}
#endif

template <class E>
using EulerAxesOf = rigid::detail::EulerAxes<E::axis0, E::axis1, E::axis2>;

/// Entry (a, b) of P^T R P (Euler::ref_entry) from the column-major lanes of R: lane j as T,
/// or lanes j.. as the lane type V (for_lanes).
template <class E, int A, int B, class V, class T>
EIGEN_ALWAYS_INLINE V ref_lanes(const Lanes<T, 9>& m, int j) noexcept {
  using Axes = EulerAxesOf<E>;
  return signed_by<Axes::s[A] * Axes::s[B]>(ld<V>(m[Axes::p[A] + 3 * Axes::p[B]], j));
}
template <class E, int A, int B, class T>
EIGEN_ALWAYS_INLINE T ref_entry(const Lanes<T, 9>& m, int j) noexcept {
  return ref_lanes<E, A, B, T>(m, j);
}

/// Euler::sin_cos on lanes j.. of the 3xN angles e (as the lane type V): the sines and
/// cosines of f times each angle (f = 1 for the matrix, 1/2 for the quaternion), by
/// sincos_small in double, the third sine signed by the sequence's parity.
template <class E, class V, class T>
EIGEN_ALWAYS_INLINE void euler_sin_cos_lanes(const Lanes<T, 3>& e, int j, T f, V& sa, V& ca, V& sb,
                                             V& cb, V& sc, V& cc) noexcept {
  decltype(widen(V{})) sd[3], cd[3];
  for (int a = 0; a < 3; ++a) sincos_small(widen(V(f * ld<V>(e[a], j))), sd[a], cd[a]);
  sa = narrow<V>(sd[0]), ca = narrow<V>(cd[0]), sb = narrow<V>(sd[1]), cb = narrow<V>(cd[1]);
  cc = narrow<V>(cd[2]);
  sc = signed_by<EulerAxesOf<E>::third_sign>(narrow<V>(sd[2]));
}

}  // namespace rigid::detail::batch

namespace rigid::batch {

namespace detail {
namespace db = rigid::detail::batch;

template <class G>
constexpr bool is_so3 = std::is_same_v<G, SO3<scalar_t<G>>>;
template <class G>
constexpr bool is_se3 = std::is_same_v<G, SE3<scalar_t<G>>>;
template <class G>
constexpr bool is_euler = !is_so3<G> && !is_se3<G>;

/// Rethrows a scalar validation error with the batch function and the column index.
[[noreturn]] inline void rethrow_at(const char* who, Eigen::Index i, const std::exception& e) {
  throw std::invalid_argument(std::string("rigid::batch::") + who + ": column " +
                              std::to_string(i) + ": " + e.what());
}
}  // namespace detail

// ------------------------------------------------------------------------------------------
// exp and log
// ------------------------------------------------------------------------------------------

/// Exponential of each tangent: SO3 (3xN rotation vectors w -> 4xN unit quaternions
/// (cos(t/2), sin(t/2) w/t), t = |w|, as SO3::exp) or SE3 (6xN twists (v, w) -> 7xN poses
/// (exp(w), J_l(w) v), as SE3::exp). Throws only on a size mismatch.
template <class G>
void exp(In<scalar_t<G>, traits<G>::dof> tangents, Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  db::check_cols("exp", tangents.cols(), out.cols());
  if constexpr (detail::is_so3<G>) {
    // (pi/2)^2 rounded down: the domain of the half-angle series (|w| <= pi), as SO3::exp.
    const T lim = T(2.4674);
    db::map1<3, 4>(tangents.data(), tangents.outerStride(), out.data(), out.outerStride(),
                   tangents.cols(),
                   [&](const db::Lanes<T, 3>& RIGID_BATCH_RESTRICT w,
                       db::Lanes<T, 4>& RIGID_BATCH_RESTRICT q, int m, Eigen::Index) {
                     // h2 kept per lane, so that the domain check below is one compare a
                     // lane rather than the norm again (scalar code at -O2).
                     alignas(64) T h2a[kBlock];
                     for (int j = 0; j < kBlock; ++j) {
                       const T w0 = w[0][j], w1 = w[1][j], w2 = w[2][j];
                       const T h2 = (w0 * w0 + w1 * w1 + w2 * w2) / T(4);
                       h2a[j] = h2;
                       T cw, s;
                       rigid::detail::unit_exp_series(h2, cw, s);
                       const T k = s / T(2);
                       q[0][j] = k * w0;
                       q[1][j] = k * w1;
                       q[2][j] = k * w2;
                       q[3][j] = cw;
                     }
                     for (int j = 0; j < m; ++j)
                       if (!(h2a[j] <= lim))
                         db::set_lane(q, j, SO3<T>::exp(db::lane(w, j)).coeffs());
                   });
  } else {
    static_assert(detail::is_se3<G>, "batch::exp takes SO3<T> or SE3<T>");
    db::map1<6, 7>(
        tangents.data(), tangents.outerStride(), out.data(), out.outerStride(), tangents.cols(),
        [&](const db::Lanes<T, 6>& RIGID_BATCH_RESTRICT xi, db::Lanes<T, 7>& RIGID_BATCH_RESTRICT p,
            int m, Eigen::Index) {
          alignas(64) T t2a[kBlock], ta[kBlock];
          for (int j = 0; j < kBlock; ++j) {
            const T w0 = xi[3][j], w1 = xi[4][j], w2 = xi[5][j];
            t2a[j] = (w0 * w0 + w1 * w1) + w2 * w2;
          }
          db::sqrt_lanes(t2a, ta);
          db::for_lanes<T>([&](int j, auto lanes) RIGID_LANES_INLINE {
            using V = decltype(lanes);
            const V v0 = db::ld<V>(xi[0], j), v1 = db::ld<V>(xi[1], j), v2 = db::ld<V>(xi[2], j);
            const V w0 = db::ld<V>(xi[3], j), w1 = db::ld<V>(xi[4], j), w2 = db::ld<V>(xi[5], j);
            const V t2 = db::ld<V>(t2a, j), t = db::ld<V>(ta, j);
            // detail::se3_exp_coefficients: cos and sin of the half angle h (as libm there).
            const V h2 = t2 / T(4);
            const V h = t / T(2);
            decltype(db::widen(lanes)) sd, cd;
            db::sincos_small(db::widen(h), sd, cd);
            const auto tiny = h2 < epsilon<T>();
            const V cos_half = tiny ? V(T(1) - h2 / T(2)) : db::narrow<V>(cd);
            const V sinc_half = tiny ? V(T(1) - h2 / T(6)) : V(db::narrow<V>(sd) / h);
            const V a = sinc_half * sinc_half / T(2);
            const V b_big = (t - T(2) * (sinc_half * h) * cos_half) / (t2 * t);
            const V b_small = rigid::detail::t_minus_sin_over_t3_series(t2);
            const V b = t2 < T(4) ? b_small : b_big;
            const V k = sinc_half / T(2);
            const V c0 = w1 * v2 - w2 * v1, c1 = w2 * v0 - w0 * v2, c2 = w0 * v1 - w1 * v0;
            const V d0 = w1 * c2 - w2 * c1, d1 = w2 * c0 - w0 * c2, d2 = w0 * c1 - w1 * c0;
            db::st(p[0], j, V(k * w0));
            db::st(p[1], j, V(k * w1));
            db::st(p[2], j, V(k * w2));
            db::st(p[3], j, cos_half);
            db::st(p[4], j, V(v0 + a * c0 + b * d0));
            db::st(p[5], j, V(v1 + a * c1 + b * d1));
            db::st(p[6], j, V(v2 + a * c2 + b * d2));
          });
          for (int j = 0; j < m; ++j)
            // Beyond the domain of sincos_small (h > 7, |w| > 14): the scalar path.
            if (!(t2a[j] <= T(196))) db::set_lane(p, j, SE3<T>::exp(db::lane(xi, j)).coeffs());
        });
  }
}

/// Logarithm of each element: SO3 (4xN unit quaternions -> 3xN rotation vectors with |w| in
/// [0, pi], the axis sign at exactly pi as SO3::log) or SE3 (7xN poses -> 6xN twists (v, w),
/// as SE3::log). The angle is 2 atan2(|v|, |w|) by the polynomial of detail/batch_math.hpp.
/// Precondition: unit quaternions (as the scalar log). Throws only on a size mismatch.
template <class G>
void log(In<scalar_t<G>, traits<G>::params> elements, Out<scalar_t<G>, traits<G>::dof> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  db::check_cols("log", elements.cols(), out.cols());
  constexpr int KI = traits<G>::params, KO = traits<G>::dof;
  // w = log(R): k = 2 sign c with c = atan(|v|/|w|)/|v| (detail::unit_log_coefficient).
  auto body = [&](const db::Lanes<T, KI>& RIGID_BATCH_RESTRICT q,
                  db::Lanes<T, KO>& RIGID_BATCH_RESTRICT o, int, Eigen::Index) {
    alignas(64) T n2a[kBlock], na[kBlock];
    for (int j = 0; j < kBlock; ++j) {
      const T x = q[0][j], y = q[1][j], z = q[2][j];
      n2a[j] = x * x + y * y + z * z;
    }
    db::sqrt_lanes(n2a, na);
    db::for_lanes<T>([&](int j, auto lanes) RIGID_LANES_INLINE {  // see for_lanes
      using V = decltype(lanes);
      V w0, w1, w2, c, aw;
      db::so3_log_lanes<T>(db::ld<V>(q[0], j), db::ld<V>(q[1], j), db::ld<V>(q[2], j),
                           db::ld<V>(q[3], j), db::ld<V>(n2a, j), db::ld<V>(na, j), w0, w1, w2, c,
                           aw);
      db::st(o[KO - 3], j, w0);
      db::st(o[KO - 2], j, w1);
      db::st(o[KO - 1], j, w2);
      if constexpr (KO == 6) {
        // v = J_l(w)^-1 t = t - w x t / 2 + cinv w x (w x t), cinv as
        // detail::inverse_jacobian_coefficient_from_cot(|w|^2, c |qw|).
        const V t2 = (w0 * w0 + w1 * w1) + w2 * w2;
        const V cinv_small = rigid::detail::inverse_jacobian_series(t2);
        const V cinv_big = (T(1) - c * aw) / t2;
        const V cinv = t2 < T(4) ? cinv_small : cinv_big;
        const V p0 = db::ld<V>(q[4], j), p1 = db::ld<V>(q[5], j), p2 = db::ld<V>(q[6], j);
        const V c0 = w1 * p2 - w2 * p1, c1 = w2 * p0 - w0 * p2, c2 = w0 * p1 - w1 * p0;
        const V d0 = w1 * c2 - w2 * c1, d1 = w2 * c0 - w0 * c2, d2 = w0 * c1 - w1 * c0;
        db::st(o[0], j, V(p0 - c0 / T(2) + cinv * d0));
        db::st(o[1], j, V(p1 - c1 / T(2) + cinv * d1));
        db::st(o[2], j, V(p2 - c2 / T(2) + cinv * d2));
      }
    });
  };
  static_assert(!detail::is_euler<G>, "batch::log takes SO3<T> or SE3<T>");
  db::map1<KI, KO>(elements.data(), elements.outerStride(), out.data(), out.outerStride(),
                   elements.cols(), body);
}

// ------------------------------------------------------------------------------------------
// Products, inverse, actions
// ------------------------------------------------------------------------------------------

/// Element-wise composition out_i = a_i * b_i (apply b_i first): SO3 (4xN) or SE3 (7xN), as
/// the scalar operator* (Hamilton product and one Newton step towards unit norm; for SE3 also
/// the translation R_a t_b + t_a). out may be a or b (in place). Throws only on a size mismatch.
///
/// SO3 is not staged: gathering the 4-scalar columns into structure-of-arrays blocks and back
/// cost more than the product itself (half the throughput of Eigen's quaternion product
/// loop). Contiguous doubles under AVX go 8 columns at a time through registers
/// (detail::batch::quat_product_regs, the transposes by unpacks and in-lane blends), floats
/// 16 at a time; strided arrays and the last columns take a plain column loop, with the stride 4
/// known at compile time where it is. SE3's 7-scalar columns do not interleave; there the
/// staging pays.
template <class G>
void compose(In<scalar_t<G>, traits<G>::params> a, In<scalar_t<G>, traits<G>::params> b,
             Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  constexpr int K = traits<G>::params;
  static_assert(!detail::is_euler<G>, "batch::compose takes SO3<T> or SE3<T>");
  db::check_cols("compose", a.cols(), b.cols());
  db::check_cols("compose", a.cols(), out.cols());
  if constexpr (K == 4) {
    const T* pa = a.data();
    const T* pb = b.data();
    T* po = out.data();
    const Eigen::Index sa = a.outerStride(), sb = b.outerStride(), so = out.outerStride();
    if (sa == 4 && sb == 4 && so == 4) {
      Eigen::Index i = 0;
#if defined(RIGID_BATCH_AVX_COLUMNS)
      constexpr Eigen::Index step = 2 * db::AvxRegs<T>::cols;
      for (; i + step <= a.cols(); i += step)
        db::quat_product_regs<false>(pa + 4 * i, pb + 4 * i, po + 4 * i);
#endif
      db::compose_columns<4>(pa + 4 * i, 4, pb + 4 * i, 4, po + 4 * i, 4, a.cols() - i);
    } else
      db::compose_columns<0>(pa, sa, pb, sb, po, so, a.cols());
  } else {
    db::map2<K, K, K>(a.data(), a.outerStride(), b.data(), b.outerStride(), out.data(),
                      out.outerStride(), a.cols(),
                      [&](const db::Lanes<T, K>& RIGID_BATCH_RESTRICT x,
                          const db::Lanes<T, K>& RIGID_BATCH_RESTRICT y,
                          db::Lanes<T, K>& RIGID_BATCH_RESTRICT o, int, Eigen::Index) {
                        for (int j = 0; j < kBlock; ++j) {
                          db::quat_product(x[0][j], x[1][j], x[2][j], x[3][j], y[0][j], y[1][j],
                                           y[2][j], y[3][j], o[0][j], o[1][j], o[2][j], o[3][j]);
                          db::se3_rotate(x[0][j], x[1][j], x[2][j], x[3][j], y[4][j], y[5][j],
                                         y[6][j], x[4][j], x[5][j], x[6][j], o[4][j], o[5][j],
                                         o[6][j]);
                        }
                      });
  }
}

/// One-by-many composition out_i = a * b_i (a applied last), as the scalar operator*; out may
/// be b (in place). Laid out as the element-wise compose: SO3 in registers 8 columns at a
/// time (a broadcast once) or a column loop, SE3 staged.
template <class G>
void compose(const G& a, In<scalar_t<G>, traits<G>::params> b,
             Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  constexpr int K = traits<G>::params;
  static_assert(!detail::is_euler<G>, "batch::compose takes SO3<T> or SE3<T>");
  db::check_cols("compose", b.cols(), out.cols());
  T c[K];
  for (int r = 0; r < K; ++r) c[r] = a.coeffs()[r];
  if constexpr (K == 4) {
    const Eigen::Index sb = b.outerStride(), so = out.outerStride();
    if (sb == 4 && so == 4) {
      Eigen::Index i = 0;
#if defined(RIGID_BATCH_AVX_COLUMNS)
      constexpr Eigen::Index step = 2 * db::AvxRegs<T>::cols;
      for (; i + step <= b.cols(); i += step)
        db::quat_product_regs<true>(c, b.data() + 4 * i, out.data() + 4 * i);
#endif
      db::compose_columns<4>(c, 0, b.data() + 4 * i, 4, out.data() + 4 * i, 4, b.cols() - i);
    } else
      db::compose_columns<0>(c, 0, b.data(), sb, out.data(), so, b.cols());
  } else {
    db::map1<K, K>(b.data(), b.outerStride(), out.data(), out.outerStride(), b.cols(),
                   [&](const db::Lanes<T, K>& RIGID_BATCH_RESTRICT y,
                       db::Lanes<T, K>& RIGID_BATCH_RESTRICT o, int, Eigen::Index) {
                     for (int j = 0; j < kBlock; ++j) {
                       db::quat_product(c[0], c[1], c[2], c[3], y[0][j], y[1][j], y[2][j], y[3][j],
                                        o[0][j], o[1][j], o[2][j], o[3][j]);
                       db::se3_rotate(c[0], c[1], c[2], c[3], y[4][j], y[5][j], y[6][j], c[4], c[5],
                                      c[6], o[4][j], o[5][j], o[6][j]);
                     }
                   });
  }
}

/// Inverse of each rotation (4xN): the conjugate quaternion (-x, -y, -z, w), as
/// SO3::inverse. In place when out is q. Throws only on a size mismatch.
template <class G>
void inverse(In<scalar_t<G>, 4> q, Out<scalar_t<G>, 4> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  static_assert(detail::is_so3<G>, "batch::inverse takes SO3<T>");
  db::check_cols("inverse", q.cols(), out.cols());
  // A sign flip needs no staging. Contiguous columns are one flat array: under AVX whole
  // registers (1 double or 2 float columns) times the sign pattern; the loop vectoriser's
  // own interleaving of the scalar loop below took twice the time of Eigen's conjugate()
  // loop. Otherwise column by column through Eigen (a 4-vector is one or two SIMD
  // packets). Every path reads each column before writing it (in place).
  if (q.outerStride() == 4 && out.outerStride() == 4) {
    const T* a = q.data();
    T* o = out.data();
    Eigen::Index k = 0;
#if defined(RIGID_BATCH_AVX_COLUMNS)
    using R = db::AvxRegs<T>;
    constexpr int L = R::cols;  // scalars per register, a multiple of 4
    alignas(32) static constexpr T pattern[8] = {-1, -1, -1, 1, -1, -1, -1, 1};
    const typename R::V sign = R::loadu(pattern);
    for (; k + L <= 4 * q.cols(); k += L) R::storeu(o + k, R::loadu(a + k) * sign);
#endif
    for (; k < 4 * q.cols(); k += 4) {
      const T x = a[k], y = a[k + 1], z = a[k + 2], w = a[k + 3];
      o[k] = -x;
      o[k + 1] = -y;
      o[k + 2] = -z;
      o[k + 3] = w;
    }
    return;
  }
  const Eigen::Matrix<T, 4, 1> sign(T(-1), T(-1), T(-1), T(1));
  for (Eigen::Index i = 0; i < q.cols(); ++i) out.col(i) = q.col(i).cwiseProduct(sign);
}

/// Rescales each quaternion (4xN, in place) to unit norm, q / |q|, as SO3::normalize (undoes
/// the drift of long product chains or of data stored in lower precision). Never throws.
/// Computed as q (1 / |q|): one division a column instead of four (the divider is the
/// bottleneck: one 256-bit division per 4.2 cycles on Zen 3), within an ulp of the scalar's
/// q / |q|. Contiguous columns under AVX go through registers, as compose.
template <class G>
void normalize(Out<scalar_t<G>, 4> q) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  static_assert(detail::is_so3<G>, "batch::normalize takes SO3<T>");
  Eigen::Index base = 0;  // the first column left to the SoA blocks below
#if defined(RIGID_BATCH_AVX_COLUMNS)
  if (q.outerStride() == 4) {
    using R = db::AvxRegs<T>;
    using V = typename R::V;
    for (; base + R::cols <= q.cols(); base += R::cols) {
      T* p = q.data() + 4 * base;
      V x, y, z, w;
      R::load(p, x, y, z, w);
      const V k = R::splat(T(1)) / R::sqrt((x * x + z * z) + (y * y + w * w));
      R::store(p, x * k, y * k, z * k, w * k);
    }
  }
#endif
  T* const p = q.data() + base * q.outerStride();
  db::map1<4, 4>(p, q.outerStride(), p, q.outerStride(), q.cols() - base,
                 [&](const db::Lanes<T, 4>& RIGID_BATCH_RESTRICT x,
                     db::Lanes<T, 4>& RIGID_BATCH_RESTRICT o, int, Eigen::Index) {
                   alignas(64) T n2[kBlock], n[kBlock];
                   for (int j = 0; j < kBlock; ++j)
                     n2[j] = (x[0][j] * x[0][j] + x[2][j] * x[2][j]) +
                             (x[1][j] * x[1][j] + x[3][j] * x[3][j]);
                   db::sqrt_lanes(n2, n);
                   for (int j = 0; j < kBlock; ++j) {
                     const T k = T(1) / n[j];
                     for (int r = 0; r < 4; ++r) o[r][j] = x[r][j] * k;
                   }
                 });
}

/// Rotates each point by its rotation: out_i = R(q_i) p_i (4xN quaternions, 3xN points), as
/// SO3's operator*. out may be p (in place). Throws only on a size mismatch.
template <class G>
void rotate(In<scalar_t<G>, 4> q, In<scalar_t<G>, 3> p, Out<scalar_t<G>, 3> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  static_assert(detail::is_so3<G>, "batch::rotate takes SO3<T>");
  db::check_cols("rotate", q.cols(), p.cols());
  db::check_cols("rotate", q.cols(), out.cols());
  Eigen::Index i0 = 0;  // the first column left to the staged blocks
#if defined(RIGID_BATCH_AVX_COLUMNS)
  constexpr Eigen::Index step = 2 * db::AvxRegs<T>::cols;
  if (q.outerStride() == 4 && p.outerStride() == 3 && out.outerStride() == 3)
    for (; i0 + step <= q.cols(); i0 += step)
      db::rotate_points_regs<false>(q.data() + 4 * i0, p.data() + 3 * i0, out.data() + 3 * i0);
#endif
  db::map2<4, 3, 3>(q.data() + i0 * q.outerStride(), q.outerStride(),
                    p.data() + i0 * p.outerStride(), p.outerStride(),
                    out.data() + i0 * out.outerStride(), out.outerStride(), q.cols() - i0,
                    [&](const db::Lanes<T, 4>& RIGID_BATCH_RESTRICT x,
                        const db::Lanes<T, 3>& RIGID_BATCH_RESTRICT y,
                        db::Lanes<T, 3>& RIGID_BATCH_RESTRICT o, int, Eigen::Index) {
                      for (int j = 0; j < kBlock; ++j)
                        db::so3_rotate(x[0][j], x[1][j], x[2][j], x[3][j], y[0][j], y[1][j],
                                       y[2][j], o[0][j], o[1][j], o[2][j]);
                    });
}

/// Rotates many points by one rotation: out_i = R p_i (3xN), as SO3's operator* (the
/// quaternion form, 15 multiplications a point). out may be p (in place). Throws only on a size
/// mismatch.
template <class G>
void rotate(const G& r, In<scalar_t<G>, 3> p, Out<scalar_t<G>, 3> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  static_assert(detail::is_so3<G>, "batch::rotate takes SO3<T>");
  db::check_cols("rotate", p.cols(), out.cols());
  const T x = r.coeffs()[0], y = r.coeffs()[1], z = r.coeffs()[2], w = r.coeffs()[3];
  Eigen::Index i0 = 0;  // the first column left to the staged blocks
#if defined(RIGID_BATCH_AVX_COLUMNS)
  constexpr Eigen::Index step = 2 * db::AvxRegs<T>::cols;
  const T c[4] = {x, y, z, w};
  if (p.outerStride() == 3 && out.outerStride() == 3)
    for (; i0 + step <= p.cols(); i0 += step)
      db::rotate_points_regs<true>(c, p.data() + 3 * i0, out.data() + 3 * i0);
#endif
  db::map1<3, 3>(p.data() + i0 * p.outerStride(), p.outerStride(),
                 out.data() + i0 * out.outerStride(), out.outerStride(), p.cols() - i0,
                 [&](const db::Lanes<T, 3>& RIGID_BATCH_RESTRICT a,
                     db::Lanes<T, 3>& RIGID_BATCH_RESTRICT o, int, Eigen::Index) {
                   for (int j = 0; j < kBlock; ++j)
                     db::so3_rotate(x, y, z, w, a[0][j], a[1][j], a[2][j], o[0][j], o[1][j],
                                    o[2][j]);
                 });
}

/// Transforms each point by its pose: out_i = R_i p_i + t_i (7xN poses, 3xN points), as SE3's
/// operator* (the quaternion form). out may be p (in place). Throws only on a size mismatch.
template <class G>
void transform(In<scalar_t<G>, 7> poses, In<scalar_t<G>, 3> p, Out<scalar_t<G>, 3> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  static_assert(detail::is_se3<G>, "batch::transform takes SE3<T>");
  db::check_cols("transform", poses.cols(), p.cols());
  db::check_cols("transform", poses.cols(), out.cols());
  Eigen::Index i0 = 0;  // the first column left to the staged blocks
#if defined(RIGID_BATCH_AVX_COLUMNS)
  {
    constexpr Eigen::Index step = db::AvxRegs<T>::cols;
    const Eigen::Index s = poses.outerStride(), n = poses.cols();
    if (s >= 7 && p.outerStride() == 3 && out.outerStride() == 3)
      for (; i0 + step < n || (s >= 8 && i0 + step == n); i0 += step)
        db::transform_poses_regs(poses.data() + s * i0, s, p.data() + 3 * i0, out.data() + 3 * i0);
  }
#endif
  db::map2<7, 3, 3>(
      poses.data() + i0 * poses.outerStride(), poses.outerStride(), p.data() + i0 * p.outerStride(),
      p.outerStride(), out.data() + i0 * out.outerStride(), out.outerStride(), poses.cols() - i0,
      [&](const db::Lanes<T, 7>& RIGID_BATCH_RESTRICT x,
          const db::Lanes<T, 3>& RIGID_BATCH_RESTRICT y, db::Lanes<T, 3>& RIGID_BATCH_RESTRICT o,
          int, Eigen::Index) {
        for (int j = 0; j < kBlock; ++j)
          db::se3_rotate(x[0][j], x[1][j], x[2][j], x[3][j], y[0][j], y[1][j], y[2][j], x[4][j],
                         x[5][j], x[6][j], o[0][j], o[1][j], o[2][j]);
      });
}

/// Transforms many points by one pose: out_i = R p_i + t (3xN), as SE3::transform_points
/// (the pose converted once to [R, t], then 9 multiply-adds a point). out may be p (in
/// place). Throws only on a size mismatch.
template <class G>
void transform(const G& pose, In<scalar_t<G>, 3> p, Out<scalar_t<G>, 3> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  static_assert(detail::is_se3<G>, "batch::transform takes SE3<T>");
  db::check_cols("transform", p.cols(), out.cols());
  const Eigen::Matrix<T, 3, 4> mt = pose.matrix3x4();
  const T r00 = mt(0, 0), r01 = mt(0, 1), r02 = mt(0, 2), t0 = mt(0, 3);
  const T r10 = mt(1, 0), r11 = mt(1, 1), r12 = mt(1, 2), t1 = mt(1, 3);
  const T r20 = mt(2, 0), r21 = mt(2, 1), r22 = mt(2, 2), t2 = mt(2, 3);
  Eigen::Index i0 = 0;  // the first column left to the staged blocks
#if defined(RIGID_BATCH_AVX_COLUMNS)
  constexpr Eigen::Index step = 2 * db::AvxRegs<T>::cols;
  const T m[12] = {r00, r01, r02, t0, r10, r11, r12, t1, r20, r21, r22, t2};
  if (p.outerStride() == 3 && out.outerStride() == 3)
    for (; i0 + step <= p.cols(); i0 += step)
      db::transform_points_regs(m, p.data() + 3 * i0, out.data() + 3 * i0);
#endif
  db::map1<3, 3>(p.data() + i0 * p.outerStride(), p.outerStride(),
                 out.data() + i0 * out.outerStride(), out.outerStride(), p.cols() - i0,
                 [&](const db::Lanes<T, 3>& RIGID_BATCH_RESTRICT a,
                     db::Lanes<T, 3>& RIGID_BATCH_RESTRICT o, int, Eigen::Index) {
                   for (int j = 0; j < kBlock; ++j) {
                     const T x = a[0][j], y = a[1][j], z = a[2][j];
                     o[0][j] = r00 * x + r01 * y + r02 * z + t0;
                     o[1][j] = r10 * x + r11 * y + r12 * z + t1;
                     o[2][j] = r20 * x + r21 * y + r22 * z + t2;
                   }
                 });
}

// ------------------------------------------------------------------------------------------
// Conversions: quaternion <-> matrix, Euler angles <-> quaternion and matrix
// ------------------------------------------------------------------------------------------

/// Each element's rotation matrix, column-major in the 9 rows: SO3 (4xN unit quaternions, as
/// SO3::matrix) or Euler angles (3xN in sequence order, as Euler::matrix; non-finite angles
/// give NaN). Throws only on a size mismatch.
template <class G>
void to_matrix(In<scalar_t<G>, traits<G>::params> in, Out<scalar_t<G>, 9> out) {
  using T = scalar_t<G>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  db::check_cols("to_matrix", in.cols(), out.cols());
  if constexpr (detail::is_so3<G>) {
    Eigen::Index i0 = 0;
#if defined(RIGID_BATCH_AVX_COLUMNS)
    // Contiguous columns (the common case): 4 doubles or 8 floats at a time in registers.
    constexpr Eigen::Index step = db::AvxRegs<T>::cols;
    if (in.outerStride() == 4 && out.outerStride() == 9)
      for (; i0 + step <= in.cols(); i0 += step)
        db::quat_to_matrix_regs(in.data() + 4 * i0, out.data() + 9 * i0);
#endif
    db::map1<4, 9>(in.data() + i0 * in.outerStride(), in.outerStride(),
                   out.data() + i0 * out.outerStride(), out.outerStride(), in.cols() - i0,
                   [&](const db::Lanes<T, 4>& RIGID_BATCH_RESTRICT q,
                       db::Lanes<T, 9>& RIGID_BATCH_RESTRICT r, int, Eigen::Index) {
                     for (int j = 0; j < kBlock; ++j) {
                       T e[9];
                       rigid::detail::quat_to_matrix_entries(q[0][j], q[1][j], q[2][j], q[3][j], e);
#pragma GCC unroll 16  // as gather: at -O2 GCC otherwise keeps the copy a loop
                       for (int k = 0; k < 9; ++k) r[k][j] = e[k];
                     }
                   });
  } else {
    static_assert(detail::is_euler<G>, "batch::to_matrix takes SO3<T> or an Euler type");
    using Axes = db::EulerAxesOf<G>;
    db::map1<3, 9>(in.data(), in.outerStride(), out.data(), out.outerStride(), in.cols(),
                   [&](const db::Lanes<T, 3>& RIGID_BATCH_RESTRICT e,
                       db::Lanes<T, 9>& RIGID_BATCH_RESTRICT r, int m, Eigen::Index) {
                     db::for_lanes<T>([&](int j, auto lanes) RIGID_LANES_INLINE {
                       using V = decltype(lanes);
                       V sa, ca, sb, cb, sc, cc, mm[3][3];
                       db::euler_sin_cos_lanes<G>(e, j, T(1), sa, ca, sb, cb, sc, cc);
                       G::canonical_matrix(sa, ca, sb, cb, sc, cc, mm);
                       for (int a = 0; a < 3; ++a)
                         for (int b = 0; b < 3; ++b)
                           db::st(r[Axes::p[a] + 3 * Axes::p[b]], j,
                                  Axes::s[a] * Axes::s[b] > 0 ? mm[a][b] : V(-mm[a][b]));
                     });
                     for (int j = 0; j < m; ++j) {
                       const T lim = T(7);
                       if (!(std::abs(e[0][j]) <= lim && std::abs(e[1][j]) <= lim &&
                             std::abs(e[2][j]) <= lim) &&
                           std::isfinite(e[0][j]) && std::isfinite(e[1][j]) &&
                           std::isfinite(e[2][j])) {
                         const Matrix3<T> mr = G(e[0][j], e[1][j], e[2][j]).matrix();
                         for (int k = 0; k < 9; ++k) r[k][j] = mr.data()[k];
                       }
                     }
                   });
  }
}

/// Each Euler-angle triple's unit quaternion q_A0(al) q_A1(be) q_A2(ga) (3xN -> 4xN), as
/// Euler::to_quaternion (not canonicalised; non-finite angles give NaN). Throws only on a size
/// mismatch.
template <class E>
void to_quaternion(In<scalar_t<E>, 3> angles, Out<scalar_t<E>, 4> out) {
  using T = scalar_t<E>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  static_assert(detail::is_euler<E>, "batch::to_quaternion takes an Euler type");
  using Axes = db::EulerAxesOf<E>;
  db::check_cols("to_quaternion", angles.cols(), out.cols());
  db::map1<3, 4>(
      angles.data(), angles.outerStride(), out.data(), out.outerStride(), angles.cols(),
      [&](const db::Lanes<T, 3>& RIGID_BATCH_RESTRICT e, db::Lanes<T, 4>& RIGID_BATCH_RESTRICT q,
          int m, Eigen::Index) {
        db::for_lanes<T>([&](int j, auto lanes) RIGID_LANES_INLINE {
          using V = decltype(lanes);
          V sa, ca, sb, cb, sc, cc, v[3], w;
          db::euler_sin_cos_lanes<E>(e, j, T(0.5), sa, ca, sb, cb, sc, cc);
          if constexpr (E::is_proper) {
            const V cs = ca * cc - sa * sc, sp = ca * sc + sa * cc;
            const V cdd = ca * cc + sa * sc, sdd = sa * cc - ca * sc;
            w = cb * cs;
            v[0] = cb * sp;
            v[1] = sb * cdd;
            v[2] = sb * sdd;
          } else {
            const V cacb = ca * cb, sasb = sa * sb, sacb = sa * cb, casb = ca * sb;
            w = cacb * cc - sasb * sc;
            v[0] = sacb * cc + casb * sc;
            v[1] = casb * cc - sacb * sc;
            v[2] = cacb * sc + sasb * cc;
          }
          db::st(q[Axes::i], j, v[0]);
          db::st(q[Axes::j], j, v[1]);
          db::st(q[Axes::k], j, rigid::detail::signed_by<Axes::parity>(v[2]));
          db::st(q[3], j, w);
        });
        for (int j = 0; j < m; ++j) {
          // Half angles beyond the reduction's domain (|angle| > 14): the scalar path.
          const T lim = T(14);
          if (!(std::abs(e[0][j]) <= lim && std::abs(e[1][j]) <= lim && std::abs(e[2][j]) <= lim) &&
              std::isfinite(e[0][j]) && std::isfinite(e[1][j]) && std::isfinite(e[2][j]))
            db::set_lane(q, j, E(e[0][j], e[1][j], e[2][j]).to_quaternion().xyzw());
        }
      });
}

/// The principal Euler angles (3xN, sequence order) of each quaternion (4xN, any non-zero
/// finite norm; q and -q give the same angles), as Euler::from_quaternion, including the
/// gimbal-lock convention. Throws std::invalid_argument, naming the column, for a zero or
/// non-finite quaternion (the columns before it may have been written).
template <class E>
void from_quaternion(In<scalar_t<E>, 4> q, Out<scalar_t<E>, 3> out) {
  using T = scalar_t<E>;
  namespace db = rigid::detail::batch;
  using db::kBlock;
  static_assert(detail::is_euler<E>, "batch::from_quaternion takes an Euler type");
  using Axes = db::EulerAxesOf<E>;
  db::check_cols("from_quaternion", q.cols(), out.cols());
  const T lo = std::numeric_limits<T>::min() / epsilon<T>();
  const T hi = std::numeric_limits<T>::max() * epsilon<T>();
  const T near = T(2) * E::lock_tolerance();
  db::map1<4, 3>(
      q.data(), q.outerStride(), out.data(), out.outerStride(), q.cols(),
      [&](const db::Lanes<T, 4>& RIGID_BATCH_RESTRICT c, db::Lanes<T, 3>& RIGID_BATCH_RESTRICT o,
          int m, Eigen::Index i0) {
        alignas(64) T s2a[2][kBlock], sa[2][kBlock];
        for (int j = 0; j < kBlock; ++j) {
          const T v2 = rigid::detail::signed_by<Axes::parity>(T(c[Axes::k][j]));
          T qw, qx, qy, qz;
          E::method_quaternion(c[3][j], c[Axes::i][j], c[Axes::j][j], v2, qw, qx, qy, qz);
          s2a[0][j] = qw * qw + qx * qx;
          s2a[1][j] = qy * qy + qz * qz;
        }
        db::sqrt_lanes(s2a[0], sa[0]);
        db::sqrt_lanes(s2a[1], sa[1]);
        db::for_lanes<T>([&](int j, auto lanes) RIGID_LANES_INLINE {
          using V = decltype(lanes);
          const V w = db::ld<V>(c[3], j);
          const V v0 = db::ld<V>(c[Axes::i], j), v1 = db::ld<V>(c[Axes::j], j);
          const V v2 = rigid::detail::signed_by<Axes::parity>(db::ld<V>(c[Axes::k], j));
          V qw, qx, qy, qz;
          E::method_quaternion(w, v0, v1, v2, qw, qx, qy, qz);
          const V n_wx = db::ld<V>(sa[0], j), n_yz = db::ld<V>(sa[1], j);
          V y[3], x[3], a[3];
          E::quaternion_angle_args(w, v0, v1, v2, qw, qx, qy, qz, n_wx, n_yz, y, x);
          for (int r = 0; r < 3; ++r)
            a[r] = db::narrow<V>(db::atan2_trig3(db::widen(y[r]), db::widen(x[r])));
          V al, be, ga;
          E::angles_from_atan2(a, al, be, ga);
          db::st(o[0], j, db::wrap_once_select(al));
          db::st(o[1], j, be);
          db::st(o[2], j, db::wrap_once_select(ga));
        });
        for (int j = 0; j < m; ++j) {
          const T n2 =
              c[0][j] * c[0][j] + c[1][j] * c[1][j] + c[2][j] * c[2][j] + c[3][j] * c[3][j];
          const T n_wx = sa[0][j], n_yz = sa[1][j];
          if (!(n2 > lo && n2 < hi) || n_yz <= near * n_wx || n_wx <= near * n_yz) {
            try {
              const auto qj = Quaternion<T>::from_xyzw(c[0][j], c[1][j], c[2][j], c[3][j]);
              db::set_lane(o, j, E::from_quaternion(qj).angles());
            } catch (const std::invalid_argument& ex) {
              detail::rethrow_at("from_quaternion", i0 + j, ex);
            }
          }
        }
      });
}

namespace detail {

/// matrix -> SO3 or Euler for the lanes of one block; `checked` adds the rotation test.
template <class G, bool Checked>
void from_matrix_impl(In<scalar_t<G>, 9> m, Out<scalar_t<G>, traits<G>::params> out,
                      scalar_t<G> tol, const char* who) {
  using T = scalar_t<G>;
  using db::kBlock;
  constexpr int KO = traits<G>::params;
  db::check_cols(who, m.cols(), out.cols());
  [[maybe_unused]] const T tol2 = tol * tol;
  Eigen::Index base = 0;  // the first column left to the SoA blocks below
#if defined(RIGID_BATCH_AVX_COLUMNS)
  if constexpr (is_so3<G>) {
    // Contiguous columns: 4 doubles or 8 floats at a time in registers.
    using R = db::AvxRegs<T>;
    using V = typename R::V;
    constexpr Eigen::Index step = R::cols;
    if (m.outerStride() == 9 && out.outerStride() == 4) {
      for (; base + step <= m.cols(); base += step) {
        const T* p = m.data() + 9 * base;
        T* o = out.data() + 4 * base;
        V e[9];
        R::load_matrices(p, e);
        if constexpr (Checked) {
          if (!R::all_le(rigid::detail::rotation_error2(e, R::splat(T(1)), R::splat(T(2))), tol2)) {
            // A failed test (rare: it throws): the group column by column through the scalar
            // factory, which names the first bad column as the SoA path does.
            for (Eigen::Index c = 0; c < step; ++c) {
              try {
                const Matrix3<T> mj = Eigen::Map<const Matrix3<T>>(p + 9 * c);
                Eigen::Map<Eigen::Matrix<T, 4, 1>>(o + 4 * c) =
                    SO3<T>::from_matrix(mj, tol).coeffs();
              } catch (const std::invalid_argument& ex) {
                rethrow_at(who, base + c, ex);
              }
            }
            continue;
          }
        }
        db::matrix_to_quat_regs<T>(e, o);
      }
    }
  }
#endif
  db::map1<9, KO>(
      m.data() + base * m.outerStride(), m.outerStride(), out.data() + base * out.outerStride(),
      out.outerStride(), m.cols() - base,
      [&](const db::Lanes<T, 9>& RIGID_BATCH_RESTRICT r, db::Lanes<T, KO>& RIGID_BATCH_RESTRICT o,
          int mm, Eigen::Index i0) {
        alignas(64) T s2[kBlock], s[kBlock];
        // The lanes that need the scalar path: a failed test (validated) or a lock (Euler).
        [[maybe_unused]] alignas(64) T e2[kBlock];
        if constexpr (Checked) {
          for (int j = 0; j < kBlock; ++j) {
            T mj[9];
#pragma GCC unroll 16  // as gather
            for (int k = 0; k < 9; ++k) mj[k] = r[k][j];
            e2[j] = rigid::detail::rotation_error2(mj);
          }
        }
        if constexpr (is_so3<G>) {
          // Shepperd's largest pivot, as SO3::from_matrix (detail::shepperd_row).
          for (int j = 0; j < kBlock; ++j) {
            T mj[9], x, y, z, w;
#pragma GCC unroll 16  // as gather
            for (int k = 0; k < 9; ++k) mj[k] = r[k][j];
            rigid::detail::shepperd_row<rigid::detail::ScalarMasks<T>>(mj, T(1), x, y, z, w);
            o[0][j] = x;
            o[1][j] = y;
            o[2][j] = z;
            o[3][j] = w;
            s2[j] = x * x + y * y + z * z + w * w;
          }
          db::sqrt_lanes(s2, s);
          for (int j = 0; j < kBlock; ++j) {
            const T k = T(1) / s[j];
            for (int c = 0; c < 4; ++c) o[c][j] = o[c][j] * k;
          }
          if constexpr (Checked) {
            for (int j = 0; j < mm; ++j) {
              if (!(e2[j] <= tol2)) {
                try {
                  const Eigen::Matrix<T, 9, 1> v = db::lane(r, j);
                  const Matrix3<T> mj = Eigen::Map<const Matrix3<T>>(v.data());
                  db::set_lane(o, j, SO3<T>::from_matrix(mj, tol).coeffs());
                } catch (const std::invalid_argument& ex) {
                  rethrow_at(who, base + i0 + j, ex);
                }
              }
            }
          }
        } else {
          using Axes = db::EulerAxesOf<G>;
          const T lt = G::lock_tolerance();
          for (int j = 0; j < kBlock; ++j) {
            const T m01 = db::ref_entry<G, 0, 1>(r, j), m02 = db::ref_entry<G, 0, 2>(r, j);
            const T m00 = db::ref_entry<G, 0, 0>(r, j);
            s2[j] = G::is_proper ? T(m01 * m01 + m02 * m02) : T(m00 * m00 + m01 * m01);
          }
          db::sqrt_lanes(s2, s);
          db::for_lanes<T>([&](int j, auto lanes) RIGID_LANES_INLINE {
            using V = decltype(lanes);
            const auto atan2v = [](V y, V x) {
              return db::narrow<V>(db::atan2_trig3(db::widen(y), db::widen(x)));
            };
            const V m00 = db::ref_lanes<G, 0, 0, V>(r, j), m01 = db::ref_lanes<G, 0, 1, V>(r, j),
                    m02 = db::ref_lanes<G, 0, 2, V>(r, j);
            const V n = db::ld<V>(s, j);
            const V one = db::splat_as(n, 1.0), minus_one = db::splat_as(n, -1.0);
            if constexpr (G::is_proper) {
              const V sg = m00 >= T(0) ? one : minus_one;
              const V y2 = db::ref_lanes<G, 2, 1, V>(r, j) - sg * db::ref_lanes<G, 1, 2, V>(r, j);
              const V x2 = db::ref_lanes<G, 1, 1, V>(r, j) + sg * db::ref_lanes<G, 2, 2, V>(r, j);
              const V a0 = atan2v(n, m00), a1 = atan2v(m01, m02), a2 = atan2v(y2, x2);
              const V ga = db::wrap_once_select(a1);
              db::st(o[0], j, db::wrap_once_select(V(a2 - sg * ga)));
              db::st(o[1], j, a0);
              db::st(o[2], j, ga);
            } else {
              const V sg = m02 >= T(0) ? one : minus_one;
              const V y2 = db::ref_lanes<G, 1, 0, V>(r, j) + sg * db::ref_lanes<G, 2, 1, V>(r, j);
              const V x2 = db::ref_lanes<G, 1, 1, V>(r, j) - sg * db::ref_lanes<G, 2, 0, V>(r, j);
              const V a0 = atan2v(m02, n), g = atan2v(-m01, m00), a2 = atan2v(y2, x2);
              db::st(o[0], j, db::wrap_once_select(V(sg * (a2 - g))));
              db::st(o[1], j, a0);
              db::st(o[2], j, db::wrap_once_select(rigid::detail::signed_by<Axes::parity>(g)));
            }
          });
          for (int j = 0; j < mm; ++j) {
            const bool bad = Checked && !(e2[j] <= tol2);
            if (bad || s[j] <= T(4) * lt) {
              const Eigen::Matrix<T, 9, 1> v = db::lane(r, j);
              const Matrix3<T> mj = Eigen::Map<const Matrix3<T>>(v.data());
              if (bad) {
                try {
                  db::set_lane(o, j, G::from_matrix(mj, tol).angles());
                } catch (const std::invalid_argument& ex) {
                  rethrow_at(who, base + i0 + j, ex);
                }
              } else {
                db::set_lane(o, j, G::from_matrix_unchecked(mj).angles());
              }
            }
          }
        }
      });
}

}  // namespace detail

/// From rotation matrices (9xN, column-major), validated as the scalar from_matrix: throws
/// std::invalid_argument, naming the column and the failed test (non-finite, not orthonormal
/// within tol, reflection), unless each is within tol of a rotation (the columns before a bad
/// one may have been written). G = SO3<T> (4xN unit quaternions by Shepperd's method, as
/// SO3::from_matrix) or an Euler type (3xN principal angles, as Euler::from_matrix).
template <class G>
void from_matrix(In<scalar_t<G>, 9> m, Out<scalar_t<G>, traits<G>::params> out,
                 scalar_t<G> tol = default_tolerance<scalar_t<G>>()) {
  static_assert(!detail::is_se3<G>, "batch::from_matrix takes SO3<T> or an Euler type");
  detail::from_matrix_impl<G, true>(m, out, tol, "from_matrix");
}

/// From matrices assumed to be rotations (not checked), as the scalar from_matrix_unchecked.
/// noexcept apart from the column-count check.
template <class G>
void from_matrix_unchecked(In<scalar_t<G>, 9> m, Out<scalar_t<G>, traits<G>::params> out) {
  static_assert(!detail::is_se3<G>, "batch::from_matrix_unchecked takes SO3<T> or an Euler type");
  detail::from_matrix_impl<G, false>(m, out, scalar_t<G>(0), "from_matrix_unchecked");
}

}  // namespace rigid::batch
