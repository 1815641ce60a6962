// rigid — internal: the AVX register kernels of rigid::batch. Where a column is only a few
// multiply-adds (quaternion products, rotations of points, quaternion <-> matrix), staging it
// through the structure-of-arrays blocks costs more than the arithmetic; these kernels work
// on contiguous columns in registers instead, 4 doubles or 8 floats a register (AvxRegs: the
// transposes by blends of whole and broadcast loads, unpacks and in-lane shuffles), and
// evaluate the same formulas of detail/formulas/ on the register type.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>
#if RIGID_DETAIL_AVX_REGS
#include <immintrin.h>
#endif

#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/formulas/rotation_matrix.hpp"
#include "rigid/detail/simd/dispatch.hpp"
#include "rigid/detail/simd/lanes.hpp"

namespace rigid::detail {

using Index = Eigen::Index;

#if RIGID_DETAIL_AVX_REGS
#if RIGID_DETAIL_DISPATCH
// The dispatched copies under names of their own, apart from those of a translation unit built
// for an AVX target (which may use wider instructions) in the same program.
inline namespace dispatched_avx {
#endif
// Four contiguous columns at a time in AVX registers, for the conversions whose staging
// through the SoA buffers costs more than their arithmetic (4 <-> 9 scalars a column): the
// transposes are done in registers (unpack + lane permute), so the columns are read and
// written as whole vectors. GCC and Clang both define __m256d as a vector type with the
// arithmetic operators, so the formulas below read as the scalar ones.

/// In-register transpose of the 4x4 block whose rows are a0..a3.
RIGID_DETAIL_AVX_INLINE void transpose4(__m256d& a0, __m256d& a1, __m256d& a2,
                                        __m256d& a3) noexcept {
  const __m256d t0 = _mm256_unpacklo_pd(a0, a1), t1 = _mm256_unpackhi_pd(a0, a1);
  const __m256d t2 = _mm256_unpacklo_pd(a2, a3), t3 = _mm256_unpackhi_pd(a2, a3);
  a0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  a1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  a2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  a3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

/// The 128-bit pair p[0], p[1] in both halves of a register: a load, no shuffle.
RIGID_DETAIL_AVX_INLINE __m256d load_pair2(const double* p) noexcept {
  return _mm256_broadcast_pd(reinterpret_cast<const __m128d*>(p));
}

/// Loads entries 0..3 of the 4 columns at p, p + s, p + 2 s, p + 3 s (s >= 4) as the rows
/// e_k = (entry k of column 0, ..., entry k of column 3). Each row pair is built from one
/// whole-column load and one broadcast pair joined by an in-lane blend, then one unpack per
/// row: no lane-crossing shuffle at all, since those (vinsertf128, vperm2f128) have half the
/// issue rate of blends and unpacks on some x86 cores.
RIGID_DETAIL_AVX_INLINE void load4x4(const double* p, Index s, __m256d& e0, __m256d& e1,
                                     __m256d& e2, __m256d& e3) noexcept {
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
RIGID_DETAIL_AVX_INLINE void store4x4(double* p, Index s, __m256d e0, __m256d e1, __m256d e2,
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
RIGID_DETAIL_AVX_INLINE void load3x4(const double* p, __m256d& x, __m256d& y, __m256d& z) noexcept {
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
RIGID_DETAIL_AVX_INLINE void store3x4(double* p, __m256d x, __m256d y, __m256d z) noexcept {
  const __m256d r0 = _mm256_unpacklo_pd(x, y);   // x0 y0 | x2 y2
  const __m256d r1 = _mm256_unpackhi_pd(x, y);   // x1 y1 | x3 y3
  const __m256d zx = _mm256_unpacklo_pd(z, r1);  // z0 x1 | z2 x3
  const __m256d yz = _mm256_unpackhi_pd(r1, z);  // y1 z1 | y3 z3
  _mm256_storeu_pd(p, _mm256_permute2f128_pd(r0, zx, 0x20));
  _mm256_storeu_pd(p + 4, _mm256_blend_pd(yz, r0, 0xC));
  _mm256_storeu_pd(p + 8, _mm256_permute2f128_pd(zx, yz, 0x31));
}

/// As load4x4 from 128-bit loads and inserts, for the 9-scalar matrix columns: at that
/// stride load4x4's whole-column loads often straddle cache lines.
RIGID_DETAIL_AVX_INLINE void load4x4_halves(const double* p, Index s, __m256d& e0, __m256d& e1,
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
RIGID_DETAIL_AVX_INLINE void load9x4(const double* p, __m256d (&e)[9]) noexcept {
  load4x4_halves(p, 9, e[0], e[1], e[2], e[3]);
  load4x4_halves(p + 4, 9, e[4], e[5], e[6], e[7]);
  e[8] = _mm256_set_pd(p[35], p[26], p[17], p[8]);
}

/// The inverse of load9x4: 8 vector stores and 4 scalar ones instead of 36 scalar stores.
RIGID_DETAIL_AVX_INLINE void store9x4(double* p, __m256d (&e)[9]) noexcept {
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
RIGID_DETAIL_AVX_INLINE void transpose4_halves(__m256& r0, __m256& r1, __m256& r2,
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
/// no shuffle crosses halves (those have half the issue rate of in-lane ones). An
/// element-wise kernel does not see the order, and store8x4f puts the columns back.
RIGID_DETAIL_AVX_INLINE void load8x4f(const float* p, __m256& e0, __m256& e1, __m256& e2,
                                      __m256& e3) noexcept {
  // Register r holds columns 2r (low half) and 2r + 1 (high half).
  e0 = _mm256_loadu_ps(p);
  e1 = _mm256_loadu_ps(p + 8);
  e2 = _mm256_loadu_ps(p + 16);
  e3 = _mm256_loadu_ps(p + 24);
  transpose4_halves(e0, e1, e2, e3);
}

/// The inverse of load8x4f: the 8 columns written back to p as 4 whole registers.
RIGID_DETAIL_AVX_INLINE void store8x4f(float* p, __m256 e0, __m256 e1, __m256 e2,
                                       __m256 e3) noexcept {
  transpose4_halves(e0, e1, e2, e3);  // its own inverse
  _mm256_storeu_ps(p, e0);
  _mm256_storeu_ps(p + 8, e1);
  _mm256_storeu_ps(p + 16, e2);
  _mm256_storeu_ps(p + 24, e3);
}

/// The 4 floats p[0..3] in both halves of a register: a load, no shuffle.
RIGID_DETAIL_AVX_INLINE __m256 load_quad2(const float* p) noexcept {
  return _mm256_broadcast_ps(reinterpret_cast<const __m128*>(p));
}

/// (column c | column c + 4) of the 4-float columns at stride s from p, for load8x4f_ordered.
RIGID_DETAIL_AVX_INLINE __m256 load_column_pair8f(const float* p, Index s, int c) noexcept {
  return _mm256_blend_ps(_mm256_loadu_ps(p + s * c), load_quad2(p + s * (c + 4)), 0xF0);
}

/// As load8x4f, but in column order (0 1 2 3 | 4 5 6 7), the order of load3x8f's points,
/// and for any stride s >= 4 between the columns (entries 0..3 of each are read): register r
/// is first built as (column r | column r + 4) by a blend of a whole-register load and a
/// broadcast half. For the kernels that pair quaternions with points. Reads up to p + 7 s + 3
/// and, through the whole-register loads, p + 3 s + 7.
RIGID_DETAIL_AVX_INLINE void load8x4f_ordered(const float* p, Index s, __m256& e0, __m256& e1,
                                              __m256& e2, __m256& e3) noexcept {
  e0 = load_column_pair8f(p, s, 0);
  e1 = load_column_pair8f(p, s, 1);
  e2 = load_column_pair8f(p, s, 2);
  e3 = load_column_pair8f(p, s, 3);
  transpose4_halves(e0, e1, e2, e3);
}

/// Loads the 8 contiguous 3-float columns (points) at p (24 floats) as the rows x, y, z in
/// column order. The 12-float runs of points 0-3 and 4-7 are first put side by side in the
/// two halves (blends of whole-register and broadcast loads, none past p + 23); then 5
/// in-lane shuffles transpose both halves at once.
RIGID_DETAIL_AVX_INLINE void load3x8f(const float* p, __m256& x, __m256& y, __m256& z) noexcept {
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
RIGID_DETAIL_AVX_INLINE void store3x8f(float* p, __m256 x, __m256 y, __m256 z) noexcept {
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
RIGID_DETAIL_AVX_INLINE void store9x8f(float* p, const __m256 (&e)[9]) noexcept {
  __m256 s[8];
  for (int k = 0; k < 8; ++k) s[k] = e[k];
  transpose4_halves(s[0], s[1], s[2], s[3]);
  transpose4_halves(s[4], s[5], s[6], s[7]);
  // s[j] holds entries 0..3 (low half) of the column in lane j and of the one in lane j + 4
  // (high half); s[j + 4] entries 4..7 of the same two. Lane j is column 2 j, lane j + 4
  // column 2 j + 1 (load8x4f).
  alignas(32) float e8[8];
  _mm256_store_ps(e8, e[8]);
  for (Index j = 0; j < 4; ++j) {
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
RIGID_DETAIL_AVX_INLINE void load9x8f(const float* p, __m256 (&e)[9]) noexcept {
  __m256 s[8];
  // s[4 h + k] = (entry k of 4 columns | entry k + 4 of them): columns 0 2 4 6 for h = 0,
  // 1 3 5 7 for h = 1.
  for (Index h = 0; h < 2; ++h) {
    for (Index c = 0; c < 4; ++c) s[4 * h + c] = _mm256_loadu_ps(p + 9 * h + 18 * c);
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
  static RIGID_DETAIL_AVX_FN V splat(double c) noexcept { return _mm256_set1_pd(c); }
  static RIGID_DETAIL_AVX_FN V loadu(const double* p) noexcept { return _mm256_loadu_pd(p); }
  static RIGID_DETAIL_AVX_FN void storeu(double* p, V v) noexcept { _mm256_storeu_pd(p, v); }
  static RIGID_DETAIL_AVX_FN void load(const double* p, V& x, V& y, V& z, V& w) noexcept {
    load4x4(p, 4, x, y, z, w);
  }
  static RIGID_DETAIL_AVX_FN void store(double* p, V x, V y, V z, V w) noexcept {
    store4x4(p, 4, x, y, z, w);
  }
  /// load, in the column order of load_points, for any stride s >= 4 between the columns.
  static RIGID_DETAIL_AVX_FN void load_ordered(const double* p, Index s, V& x, V& y, V& z,
                                               V& w) noexcept {
    load4x4(p, s, x, y, z, w);
  }
  static RIGID_DETAIL_AVX_FN void load_points(const double* p, V& x, V& y, V& z) noexcept {
    load3x4(p, x, y, z);
  }
  static RIGID_DETAIL_AVX_FN void store_points(double* p, V x, V y, V z) noexcept {
    store3x4(p, x, y, z);
  }
  /// 9 entry vectors (lanes in load's order) as `cols` contiguous 3x3 column-major matrices.
  static RIGID_DETAIL_AVX_FN void store_matrices(double* p, V (&e)[9]) noexcept { store9x4(p, e); }
  /// The inverse of store_matrices.
  static RIGID_DETAIL_AVX_FN void load_matrices(const double* p, V (&e)[9]) noexcept {
    load9x4(p, e);
  }
  // Ordered compares (false on NaN), masks and selects, as the scalar code's `&&` and `?:`.
  static RIGID_DETAIL_AVX_FN V gt(V a, V b) noexcept { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static RIGID_DETAIL_AVX_FN V ge(V a, V b) noexcept { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
  static RIGID_DETAIL_AVX_FN V mask_and(V a, V b) noexcept { return _mm256_and_pd(a, b); }
  static RIGID_DETAIL_AVX_FN V mask_or(V a, V b) noexcept { return _mm256_or_pd(a, b); }
  static RIGID_DETAIL_AVX_FN V mask_andnot(V a, V b) noexcept {
    return _mm256_andnot_pd(a, b);
  }  // ~a & b
  static RIGID_DETAIL_AVX_FN V select(V m, V a, V b) noexcept {
    return _mm256_blendv_pd(b, a, m);
  }  // m ? a : b
  static RIGID_DETAIL_AVX_FN V sqrt(V a) noexcept { return _mm256_sqrt_pd(a); }
  /// Whether every lane of a is <= c (false for a NaN lane).
  static RIGID_DETAIL_AVX_FN bool all_le(V a, double c) noexcept {
    return _mm256_movemask_pd(_mm256_cmp_pd(a, splat(c), _CMP_LE_OQ)) == 0xF;
  }
};
template <>
struct AvxRegs<float> {
  using V = __m256;
  static constexpr int cols = 8;
  static RIGID_DETAIL_AVX_FN V splat(float c) noexcept { return _mm256_set1_ps(c); }
  static RIGID_DETAIL_AVX_FN V loadu(const float* p) noexcept { return _mm256_loadu_ps(p); }
  static RIGID_DETAIL_AVX_FN void storeu(float* p, V v) noexcept { _mm256_storeu_ps(p, v); }
  static RIGID_DETAIL_AVX_FN void load(const float* p, V& x, V& y, V& z, V& w) noexcept {
    load8x4f(p, x, y, z, w);
  }
  static RIGID_DETAIL_AVX_FN void store(float* p, V x, V y, V z, V w) noexcept {
    store8x4f(p, x, y, z, w);
  }
  static RIGID_DETAIL_AVX_FN void load_ordered(const float* p, Index s, V& x, V& y, V& z,
                                               V& w) noexcept {
    load8x4f_ordered(p, s, x, y, z, w);
  }
  static RIGID_DETAIL_AVX_FN void load_points(const float* p, V& x, V& y, V& z) noexcept {
    load3x8f(p, x, y, z);
  }
  static RIGID_DETAIL_AVX_FN void store_points(float* p, V x, V y, V z) noexcept {
    store3x8f(p, x, y, z);
  }
  static RIGID_DETAIL_AVX_FN void store_matrices(float* p, V (&e)[9]) noexcept { store9x8f(p, e); }
  static RIGID_DETAIL_AVX_FN void load_matrices(const float* p, V (&e)[9]) noexcept {
    load9x8f(p, e);
  }
  static RIGID_DETAIL_AVX_FN V gt(V a, V b) noexcept { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  static RIGID_DETAIL_AVX_FN V ge(V a, V b) noexcept { return _mm256_cmp_ps(a, b, _CMP_GE_OQ); }
  static RIGID_DETAIL_AVX_FN V mask_and(V a, V b) noexcept { return _mm256_and_ps(a, b); }
  static RIGID_DETAIL_AVX_FN V mask_or(V a, V b) noexcept { return _mm256_or_ps(a, b); }
  static RIGID_DETAIL_AVX_FN V mask_andnot(V a, V b) noexcept { return _mm256_andnot_ps(a, b); }
  static RIGID_DETAIL_AVX_FN V select(V m, V a, V b) noexcept { return _mm256_blendv_ps(b, a, m); }
  static RIGID_DETAIL_AVX_FN V sqrt(V a) noexcept { return _mm256_sqrt_ps(a); }
  static RIGID_DETAIL_AVX_FN bool all_le(V a, float c) noexcept {
    return _mm256_movemask_ps(_mm256_cmp_ps(a, splat(c), _CMP_LE_OQ)) == 0xFF;
  }
};

/// quat_product of 2 AvxRegs<T>::cols contiguous quaternion columns a (or, OneA, the one
/// quaternion a broadcast) and b into o (8 doubles or 16 floats): the columns are transposed
/// in registers, so the loads and stores are whole vectors (the loop vectoriser's own
/// 8-lane interleaving is slower than Eigen). Every column is read before any is written,
/// so o may be a or b.
template <bool OneA, class T>
RIGID_DETAIL_AVX_INLINE void quat_product_regs(const T* a, const T* b, T* o) noexcept {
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
  for (int g = 0; g < 2; ++g) {
    V x, y, z, w;
    quat_product(ax[g], ay[g], az[g], aw[g], bx[g], by[g], bz[g], bw[g], x, y, z, w);
    R::store(o + n * g, x, y, z, w);
  }
}

/// quat_rotate of 2 AvxRegs<T>::cols contiguous points p (8 of doubles, 16 of floats) by the
/// quaternions of as many contiguous columns q or, OneQ, by the one quaternion q broadcast;
/// into o (may be p: every point is read before any is written). Two groups per call, all
/// loads first, as quat_product_regs.
template <bool OneQ, class T>
RIGID_DETAIL_AVX_INLINE void rotate_points_regs(const T* q, const T* p, T* o) noexcept {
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
    quat_rotate(x[g], y[g], z[g], w[g], px[g], py[g], pz[g], ox, oy, oz);
    R::store_points(o + 3 * n * g, ox, oy, oz);
  }
}

/// R p + t of 2 AvxRegs<T>::cols contiguous points p for the 3x4 matrix [R t] given row by
/// row in m, as the staged kernel of batch::transform(pose, ...); o may be p.
template <class T>
RIGID_DETAIL_AVX_INLINE void transform_points_regs(const T (&m)[12], const T* p, T* o) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  constexpr int n = R::cols;
  V px[2], py[2], pz[2];
  for (int g = 0; g < 2; ++g) R::load_points(p + 3 * n * g, px[g], py[g], pz[g]);
  V r[12];
  for (int k = 0; k < 12; ++k) r[k] = R::splat(m[k]);
  for (int g = 0; g < 2; ++g) {
    V ox, oy, oz;
    affine_apply(r, px[g], py[g], pz[g], ox, oy, oz);
    R::store_points(o + 3 * n * g, ox, oy, oz);
  }
}

/// pose_apply (R p + t) of AvxRegs<T>::cols contiguous points p by the poses of as many
/// columns at a (stride s >= 7: quaternion, then translation); o may be p. The translations
/// load as entries 4..7 of each column, so for s = 7 one more column must follow the group
/// (the caller leaves the last group to the staged blocks). One group per call: the 10 input
/// rows fill the registers.
template <class T>
RIGID_DETAIL_AVX_INLINE void transform_poses_regs(const T* a, Index s, const T* p, T* o) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  V x, y, z, w, tx, ty, tz, pad, px, py, pz, ox, oy, oz;
  R::load_ordered(a, s, x, y, z, w);
  R::load_ordered(a + 4, s, tx, ty, tz, pad);
  R::load_points(p, px, py, pz);
  pose_apply(x, y, z, w, px, py, pz, tx, ty, tz, ox, oy, oz);
  R::store_points(o, ox, oy, oz);
}

/// SO3::matrix of AvxRegs<T>::cols contiguous quaternion columns q (x, y, z, w) into as many
/// 9-scalar matrix columns r (detail::quat_to_matrix_entries).
template <class T>
RIGID_DETAIL_AVX_INLINE void quat_to_matrix_regs(const T* q, T* r) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  V x, y, z, w, e[9];
  R::load(q, x, y, z, w);
  detail::quat_to_matrix_entries(x, y, z, w, e, R::splat(T(1)), R::splat(T(2)));
  R::store_matrices(r, e);
}

/// Shepperd's largest pivot (detail::shepperd_row, as SO3::from_matrix) on the 9 entry
/// vectors m of AvxRegs<T>::cols matrices (lanes in load_matrices' order), written as as
/// many contiguous quaternion columns to o.
template <class T>
RIGID_DETAIL_AVX_INLINE void matrix_to_quat_regs(const typename AvxRegs<T>::V (&m)[9],
                                                 T* o) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  const V one = R::splat(T(1));
  V x, y, z, w;
  detail::shepperd_row<R>(m, one, x, y, z, w);
  const V k = one / R::sqrt(x * x + y * y + z * z + w * w);
  R::store(o, x * k, y * k, z * k, w * k);
}

// The loops of the register tier, one per batch kernel that has the tier: each runs its
// register kernel over the leading groups of n contiguous columns and returns the number of
// columns done, a multiple of the group; the kernel leaves the rest to its other tiers. Under
// dispatch these are the functions a portable build calls when the CPU has AVX.

/// quat_product_regs over contiguous quaternion columns: o_i = a_i b_i, or (OneA) o_i = a b_i.
template <bool OneA, class T>
RIGID_DETAIL_AVX_LOOP Index quat_product_loop(const T* a, const T* b, T* o, Index n) noexcept {
  constexpr Index step = 2 * AvxRegs<T>::cols;
  Index i = 0;
  for (; i + step <= n; i += step)
    quat_product_regs<OneA>(OneA ? a : a + 4 * i, b + 4 * i, o + 4 * i);
  return i;
}

/// rotate_points_regs over contiguous columns: o_i = R(q_i) p_i, or (OneQ) o_i = R(q) p_i.
template <bool OneQ, class T>
RIGID_DETAIL_AVX_LOOP Index rotate_points_loop(const T* q, const T* p, T* o, Index n) noexcept {
  constexpr Index step = 2 * AvxRegs<T>::cols;
  Index i = 0;
  for (; i + step <= n; i += step)
    rotate_points_regs<OneQ>(OneQ ? q : q + 4 * i, p + 3 * i, o + 3 * i);
  return i;
}

/// transform_points_regs over contiguous points: o_i = R p_i + t for [R t] row by row in m.
template <class T>
RIGID_DETAIL_AVX_LOOP Index transform_points_loop(const T (&m)[12], const T* p, T* o,
                                                  Index n) noexcept {
  constexpr Index step = 2 * AvxRegs<T>::cols;
  Index i = 0;
  for (; i + step <= n; i += step) transform_points_regs(m, p + 3 * i, o + 3 * i);
  return i;
}

/// transform_poses_regs over poses at stride s >= 7 and contiguous points: o_i = R_i p_i + t_i.
/// At s = 7 the last group stays with the caller (its translation loads read one column on).
template <class T>
RIGID_DETAIL_AVX_LOOP Index transform_poses_loop(const T* a, Index s, const T* p, T* o,
                                                 Index n) noexcept {
  constexpr Index step = AvxRegs<T>::cols;
  Index i = 0;
  for (; i + step < n || (s >= 8 && i + step == n); i += step)
    transform_poses_regs(a + s * i, s, p + 3 * i, o + 3 * i);
  return i;
}

/// quat_to_matrix_regs over contiguous columns: the 9-scalar matrix of each quaternion.
template <class T>
RIGID_DETAIL_AVX_LOOP Index quat_to_matrix_loop(const T* q, T* r, Index n) noexcept {
  constexpr Index step = AvxRegs<T>::cols;
  Index i = 0;
  for (; i + step <= n; i += step) quat_to_matrix_regs(q + 4 * i, r + 9 * i);
  return i;
}

/// The conjugates of contiguous quaternion columns, (-x, -y, -z, w): whole registers times the
/// sign pattern over the first of the n columns; o may be a.
template <class T>
RIGID_DETAIL_AVX_LOOP Index conjugate_loop(const T* a, T* o, Index n) noexcept {
  using R = AvxRegs<T>;
  constexpr int L = R::cols;  // scalars per register, a multiple of 4
  alignas(32) static constexpr T pattern[8] = {-1, -1, -1, 1, -1, -1, -1, 1};
  const typename R::V sign = R::loadu(pattern);
  Index k = 0;
  for (; k + L <= 4 * n; k += L) R::storeu(o + k, R::loadu(a + k) * sign);
  return k / 4;
}

/// Contiguous quaternion columns in place to unit norm, q (1 / |q|), a register of them at a
/// time.
template <class T>
RIGID_DETAIL_AVX_LOOP Index normalize_loop(T* q, Index n) noexcept {
  using R = AvxRegs<T>;
  using V = typename R::V;
  Index i = 0;
  for (; i + R::cols <= n; i += R::cols) {
    T* p = q + 4 * i;
    V x, y, z, w;
    R::load(p, x, y, z, w);
    const V k = R::splat(T(1)) / R::sqrt((x * x + z * z) + (y * y + w * w));
    R::store(p, x * k, y * k, z * k, w * k);
  }
  return i;
}
#if RIGID_DETAIL_DISPATCH
}  // namespace dispatched_avx
#endif
#endif

}  // namespace rigid::detail
