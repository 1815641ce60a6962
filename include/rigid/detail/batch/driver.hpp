// rigid — internal: the staging driver of the batch kernels. The columns are staged block by
// block (kBlock = 16) into structure-of-arrays buffers on the stack (gather), a kernel body
// runs over the block's lanes in code without branches (for_lanes: the lane types of
// detail/simd/lanes.hpp), and the outputs are written back (scatter); map1 and map2 drive it
// for kernels of one and two inputs. Lanes whose input lies outside a polynomial's domain
// (rare) are recomputed by the scalar API after the block (lane, set_lane), so that every
// case has exactly the scalar semantics.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <type_traits>
#if defined(__SSE2__) || defined(__AVX__)
#include <immintrin.h>
#endif

#include "rigid/common.hpp"
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/simd/lanes.hpp"

// The staged lanes a kernel body reads and writes are distinct local arrays; saying so lets the
// vectoriser skip its run-time overlap test, which GCC's -O2 cost model does not allow.
#if defined(__GNUC__) || defined(_MSC_VER)
#define RIGID_DETAIL_RESTRICT __restrict
#else
#define RIGID_DETAIL_RESTRICT
#endif

namespace rigid::detail {

using Index = Eigen::Index;

/// Elements per structure-of-arrays block: 16 lanes fill 4 AVX2 (2 AVX-512, 8 SSE2)
/// registers of doubles per input row, enough independent work to hide the latency of the
/// polynomials, and a block of 9 rows (a rotation matrix) is still only 1.2 kB of stack.
inline constexpr int kBlock = 16;

template <class T, int K>
using Lanes = T[K][kBlock];

[[noreturn]] inline void throw_size_mismatch(const char* who, Index a, Index b) {
  RIGID_THROW(std::invalid_argument, std::string("rigid::batch::") + who + ": the arrays have " +
                                         std::to_string(a) + " and " + std::to_string(b) +
                                         " columns; expected the same number of elements");
}

/// Throws the validation error of column i: the batch function, the column, then the scalar
/// factory's message (what failed and what was expected).
[[noreturn]] inline void throw_at_column(const char* who, Index i, const std::string& message) {
  RIGID_THROW(std::invalid_argument, std::string("rigid::batch::") + who + ": column " +
                                         std::to_string(i) + ": " + message);
}

inline void check_cols(const char* who, Index a, Index b) {
  if (a != b) throw_size_mismatch(who, a, b);
}

// Gather/scatter of the block starting at column i0 (m <= kBlock columns). Stride > 0 is the
// outer stride known at compile time (contiguous columns, the common case: the compiler then
// turns the transposition into vector loads and shuffles), Stride = 0 the runtime `stride`. The
// loop over the K rows is unrolled by hand: -O2 (GCC 12) keeps it as a loop of about five
// instructions per scalar, a large part of a staged kernel's time.
template <int K, int Stride, class T>
EIGEN_ALWAYS_INLINE void gather(const T* p, Index stride, Index i0, int m,
                                Lanes<T, K>& a) noexcept {
  const Index s = Stride > 0 ? Index(Stride) : stride;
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

template <int K, int Stride, class T>
EIGEN_ALWAYS_INLINE void scatter(T* p, Index stride, Index i0, int m,
                                 const Lanes<T, K>& a) noexcept {
  const Index s = Stride > 0 ? Index(Stride) : stride;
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

template <int KA, int KO, int StrideA, int StrideOut, class T, class Body>
EIGEN_ALWAYS_INLINE void map1_impl(const T* a, Index sa, T* o, Index so, Index n, Body& body) {
  alignas(64) Lanes<T, KA> in = {};
  alignas(64) Lanes<T, KO> out = {};
  for (Index i0 = 0; i0 < n; i0 += kBlock) {
    const int m = n - i0 < kBlock ? static_cast<int>(n - i0) : kBlock;
    gather<KA, StrideA>(a, sa, i0, m, in);
    body(in, out, m, i0);
    scatter<KO, StrideOut>(o, so, i0, m, out);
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

template <int KA, int KB, int KO, int StrideA, int StrideB, int StrideOut, class T, class Body>
EIGEN_ALWAYS_INLINE void map2_impl(const T* a, Index sa, const T* b, Index sb, T* o, Index so,
                                   Index n, Body& body) {
  alignas(64) Lanes<T, KA> ina = {};
  alignas(64) Lanes<T, KB> inb = {};
  alignas(64) Lanes<T, KO> out = {};
  for (Index i0 = 0; i0 < n; i0 += kBlock) {
    const int m = n - i0 < kBlock ? static_cast<int>(n - i0) : kBlock;
    gather<KA, StrideA>(a, sa, i0, m, ina);
    gather<KB, StrideB>(b, sb, i0, m, inb);
    body(ina, inb, out, m, i0);
    scatter<KO, StrideOut>(o, so, i0, m, out);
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

// The plain-loop tier: for the kernels whose columns are a few multiply-adds (products,
// rotations and transforms of points), a loop over the columns calling the formula on scalars,
// which the loop vectoriser turns into transposing loads and stores of the register width
// (512 bits under AVX-512) by itself. With the strides known at compile time (contiguous
// columns, the common case) its interleaved accesses need no gather. The formula writes the
// output column itself, not through local temporaries: through a local array GCC 12 instead
// packs the columns of one product into a register with lane-crossing permutes, the slower
// code (docs/benchmarks.md). In place stays correct because f reads every input scalar that
// shares its place in the column with an output before it writes that output, and the
// vectoriser's run-time overlap test takes the scalar loop for overlapping arrays.
template <int SA, int SB, int SO, class T, class F>
EIGEN_ALWAYS_INLINE void columns2_impl(const T* a, Index sa, const T* b, Index sb, T* o, Index so,
                                       Index n, F& f) noexcept {
  const Index ta = SA > 0 ? Index(SA) : sa, tb = SB > 0 ? Index(SB) : sb;
  const Index to = SO > 0 ? Index(SO) : so;
  for (Index i = 0; i < n; ++i) f(a + i * ta, b + i * tb, o + i * to);
}

/// The outer stride of K-scalar columns in the storage of rigid's own types: 8 for the 7
/// scalars of an SE3 (which stores one padding scalar: batch::as_matrix of a
/// std::vector<SE3>), else K. A power-of-two stride lets the vectoriser transpose whole
/// registers; the padded case is compiled only for 7-row arrays.
template <int K>
inline constexpr int storage_stride = K == 7 ? 8 : K;

/// o_i = f(a_i, b_i) over n columns in a plain loop (the plain-loop tier above): f(x, y, r)
/// reads the KA scalars of column x and the KB of column y and writes the KO results to the
/// column r, which may be x or y (in place): then each output is written only after the
/// inputs at its place in the column are read. Strides known at compile time:
/// the column heights (dense arrays) and, for arrays of 7 rows, storage_stride (arrays of
/// SE3); any other stride at run time.
template <int KA, int KB, int KO, class T, class F>
EIGEN_ALWAYS_INLINE void columns2(const T* a, Index sa, const T* b, Index sb, T* o, Index so,
                                  Index n, F&& f) noexcept {
  constexpr int PA = storage_stride<KA>, PB = storage_stride<KB>, PO = storage_stride<KO>;
  if (sa == KA && sb == KB && so == KO) {
    columns2_impl<KA, KB, KO>(a, sa, b, sb, o, so, n, f);
    return;
  }
  if constexpr (PA != KA || PB != KB || PO != KO) {
    if (sa == PA && sb == PB && so == PO) {
      columns2_impl<PA, PB, PO>(a, sa, b, sb, o, so, n, f);
      return;
    }
  }
  columns2_impl<0, 0, 0>(a, sa, b, sb, o, so, n, f);
}

/// o_i = f(a_i) over n columns in a plain loop, as columns2 with one input: f(x, r).
template <int KA, int KO, class T, class F>
EIGEN_ALWAYS_INLINE void columns1(const T* a, Index sa, T* o, Index so, Index n, F&& f) noexcept {
  auto g = [&f](const T* x, const T*, T* r) RIGID_DETAIL_LANES_INLINE { f(x, r); };
  constexpr int PA = storage_stride<KA>, PO = storage_stride<KO>;
  if (sa == KA && so == KO) {
    columns2_impl<KA, 0, KO>(a, sa, a, 0, o, so, n, g);
    return;
  }
  if constexpr (PA != KA || PO != KO) {
    if (sa == PA && so == PO) {
      columns2_impl<PA, 0, PO>(a, sa, a, 0, o, so, n, g);
      return;
    }
  }
  columns2_impl<0, 0, 0>(a, sa, a, 0, o, so, n, g);
}

/// The lane loop of a block: f(j, V{}) for each group of lanes starting at j, with V = VecD
/// for double and VecF for float (kVecLanes lanes) where the vector extensions exist, else
/// V = T (one lane). The kernels' lane code is written once, generic in V, reads and writes
/// lanes by ld and st, and goes to double and back by widen and narrow. (With V = float the
/// loop vectoriser left these lanes scalar: the selects, as for double.)
template <class T, class F>
EIGEN_ALWAYS_INLINE void for_lanes(F&& f) {
#if RIGID_DETAIL_VECTOR_EXT
  if constexpr (std::is_same_v<T, double>) {
    for (int j = 0; j < kBlock; j += kVecLanes) f(j, VecD{});
    return;
  } else if constexpr (std::is_same_v<T, float>) {
    for (int j = 0; j < kBlock; j += kVecLanes) f(j, VecF{});
    return;
  }
#endif
  for (int j = 0; j < kBlock; ++j) f(j, T{});
}
}  // namespace rigid::detail
