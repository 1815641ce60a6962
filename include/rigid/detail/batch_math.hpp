// rigid — internal numerics of the batch kernels (rigid/batch.hpp): the block size of the
// structure-of-arrays staging, the lane types (a scalar, or VecD: a register of doubles by
// GCC's and Clang's vector extensions) and the lane loop for_lanes, and sin/cos and atan2
// written as branch-free functions of a lane type (selects on values, no calls, no loops).
// On scalars, a loop over a block of lanes that calls them is vectorised by the compiler
// where it can if-convert the selects; on VecD they are vector code by construction.
//
// Both are evaluated in double (float callers round the result, < 1 ulp of float) with
// fdlibm's polynomials, the same coefficients and reduction as detail/trig3.hpp (which
// evaluates three values in one GCC vector register for the scalar Euler code):
// - sincos_small(x): |x| <= 7 (precondition; the batch kernels send larger angles to the
//   scalar path). Cody-Waite reduction by pi/2 in three parts (k p1, k p2 exact for
//   |k| < 2^20), the remainder r + rl kept as a double-double with |r| <= pi/4 (+ 2^-50), then
//   fdlibm's __kernel_sin / __kernel_cos (minimax on [-pi/4, pi/4], relative error < 2^-58)
//   and the quadrant k mod 4 chosen by comparisons. Error < 1 ulp; tests/test_batch.cpp
//   sweeps [-7, 7] against long double std::sin/std::cos and asserts the maximum.
// - atan2(y, x): finite y, x below 1e300 in magnitude (precondition). One division: the ratio
//   min/max reduced to |u| <= 7/16 around atan 0, atan 1/2 or atan 1 with the ratio folded
//   into the reduction's numerator and denominator, fdlibm's atan polynomial (error < 2^-57
//   on |u| <= 7/16; its two halves by Estrin's scheme), then the base angle of the octant and
//   the reduction as one two-part constant, so that the result is rounded once;
//   atan2(0, 0) = 0 and the sign of a zero y is kept. Error < 1.5 ulp (the test sweeps the
//   unit circle and the ratio range against long double std::atan2, on scalars and VecD). For
//   the log kernels, whose scalar path calls libm's atan; atan2<true> is the same for
//   x, y >= +0 with fewer selects.
// - atan2_trig3(y, x): trig3.hpp's own atan2 (one division, < 2 ulp), for the Euler kernels,
//   so that they round exactly as the scalar Euler conversions do.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "rigid/detail/math.hpp"

namespace rigid::detail::batch {

/// Elements per structure-of-arrays block: 16 lanes fill 4 AVX2 (2 AVX-512, 8 SSE2)
/// registers of doubles per input row, enough independent work to hide the latency of the
/// polynomials, and a block of 9 rows (a rotation matrix) is still only 1.2 kB of stack.
inline constexpr int kBlock = 16;

// GCC's and Clang's vector extensions: VecD is a native register of doubles (2 lanes, 4 under
// AVX), whose arithmetic and comparisons are written as on scalars and compiled to SIMD
// instructions wherever the target has them (SSE2, AVX, NEON; plain scalar code elsewhere).
// For the kernels that the loop vectoriser leaves scalar without AVX-512 (whose masked
// operations it needs) and at -O2: GCC 12 does not if-convert a select whose arms hold
// floating-point operations (-ftrapping-math), and its
// jump threading and PRE put such operations back into the arms however the select is
// written, so written as vectors the selects stay selects. Comparisons give VecL masks of all
// ones or zeros per lane; `m ? a : b` selects lane by lane in both compilers.
#if defined(__GNUC__)
#define RIGID_BATCH_VECTOR_EXT 1
#if defined(__AVX__)
inline constexpr int kVecLanes = 4;
#else
inline constexpr int kVecLanes = 2;
#endif
typedef double VecD __attribute__((vector_size(8 * kVecLanes)));
typedef long long VecL __attribute__((vector_size(8 * kVecLanes)));
/// The float lanes of the same kernels: kVecLanes floats, which widen to one VecD (the
/// polynomials run in double, as for float scalars) and narrow back.
typedef float VecF __attribute__((vector_size(4 * kVecLanes)));
typedef int VecI __attribute__((vector_size(4 * kVecLanes)));

EIGEN_ALWAYS_INLINE VecD splat(double c) noexcept {
  VecD v{};  // (not VecD{} + c, which turns -0.0 into +0.0)
  for (int i = 0; i < kVecLanes; ++i) v[i] = c;
  return v;
}
EIGEN_ALWAYS_INLINE VecD vload(const double* p) noexcept {
  VecD v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
EIGEN_ALWAYS_INLINE void vstore(double* p, VecD v) noexcept { __builtin_memcpy(p, &v, sizeof v); }
EIGEN_ALWAYS_INLINE VecF vload(const float* p) noexcept {
  VecF v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
EIGEN_ALWAYS_INLINE void vstore(float* p, VecF v) noexcept { __builtin_memcpy(p, &v, sizeof v); }
#endif

/// The scalar of a lane type: float, double, or double for VecD.
template <class V>
struct lane_scalar {
  using type = V;
};
#if defined(RIGID_BATCH_VECTOR_EXT)
template <>
struct lane_scalar<VecD> {
  using type = double;
};
template <>
struct lane_scalar<VecF> {
  using type = float;
};
#endif
template <class V>
using lane_scalar_t = typename lane_scalar<V>::type;

/// Lane-generic helpers of the template kernels: on scalars the std functions, on VecD the
/// same operations by sign-bit masks (abs, copysign); splat_as(x, c) is c in x's lane type.
EIGEN_ALWAYS_INLINE float splat_as(float, double c) noexcept { return static_cast<float>(c); }
EIGEN_ALWAYS_INLINE double splat_as(double, double c) noexcept { return c; }
/// The lanes in double: float widened (the kernels evaluate sin/cos/atan2 in double), double
/// and VecD as they are.
EIGEN_ALWAYS_INLINE double widen(float x) noexcept { return x; }
EIGEN_ALWAYS_INLINE double widen(double x) noexcept { return x; }
EIGEN_ALWAYS_INLINE float lane_abs(float x) noexcept { return std::abs(x); }
EIGEN_ALWAYS_INLINE double lane_abs(double x) noexcept { return std::abs(x); }
EIGEN_ALWAYS_INLINE double lane_copysign(double m, double s) noexcept {
  return std::copysign(m, s);
}
#if defined(RIGID_BATCH_VECTOR_EXT)
EIGEN_ALWAYS_INLINE VecD splat_as(VecD, double c) noexcept { return splat(c); }
#if defined(__AVX__)
/// A register of 8 floats (the same type as __m256), for batch.hpp's AVX register kernels.
typedef float VecF8 __attribute__((vector_size(32)));
EIGEN_ALWAYS_INLINE VecF8 splat_as(VecF8, double c) noexcept {
  const float f = static_cast<float>(c);
  return VecF8{f, f, f, f, f, f, f, f};
}
#endif
EIGEN_ALWAYS_INLINE VecD widen(VecD x) noexcept { return x; }
EIGEN_ALWAYS_INLINE VecD widen(VecF x) noexcept { return __builtin_convertvector(x, VecD); }
EIGEN_ALWAYS_INLINE VecF splat_as(VecF, double c) noexcept {
  return __builtin_convertvector(splat(c), VecF);
}
EIGEN_ALWAYS_INLINE VecD lane_abs(VecD x) noexcept {
  return reinterpret_cast<VecD>(reinterpret_cast<VecL>(x) & ~reinterpret_cast<VecL>(splat(-0.0)));
}
EIGEN_ALWAYS_INLINE VecF lane_abs(VecF x) noexcept {
  return reinterpret_cast<VecF>(reinterpret_cast<VecI>(x) &
                                ~reinterpret_cast<VecI>(splat_as(VecF{}, -0.0)));
}
EIGEN_ALWAYS_INLINE VecD lane_copysign(VecD m, VecD s) noexcept {
  const VecL sign = reinterpret_cast<VecL>(splat(-0.0));
  return reinterpret_cast<VecD>((reinterpret_cast<VecL>(lane_abs(m))) |
                                (reinterpret_cast<VecL>(s) & sign));
}
#endif

/// The inverse of widen for the lane type V: a double (or VecD) result of the double
/// polynomials rounded to V's lanes (float, VecF), or kept (double, VecD).
template <class V, class W>
EIGEN_ALWAYS_INLINE V narrow(W x) noexcept {
  if constexpr (std::is_same_v<V, W>) {
    return x;
#if defined(RIGID_BATCH_VECTOR_EXT)
  } else if constexpr (std::is_same_v<V, VecF>) {
    return __builtin_convertvector(x, VecF);
#endif
  } else {
    return static_cast<V>(x);
  }
}

/// sin(x) and cos(x) for |x| <= 7 (precondition), < 1 ulp; see the header comment. (These
/// three are forced inline: GCC -O2 otherwise calls them from the lane loops.)
template <class V>
EIGEN_ALWAYS_INLINE void sincos_small(V x, V& s, V& c) noexcept {
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double p1 = 1.57079632673412561417e+00;
  constexpr double p2 = 6.07710050630396597660e-11;
  constexpr double p3 = 2.02226624879595063154e-21;
  constexpr double s1 = -1.66666666666666324348e-01, s2 = 8.33333333332248946124e-03,
                   s3 = -1.98412698298579493134e-04, s4 = 2.75573137070700676789e-06,
                   s5 = -2.50507602534068634195e-08, s6 = 1.58969099521155010221e-10;
  constexpr double c1 = 4.16666666666666019037e-02, c2 = -1.38888888888741095749e-03,
                   c3 = 2.48015872894767294178e-05, c4 = -2.75573143513906633035e-07,
                   c5 = 2.08757232129817482790e-09, c6 = -1.13596475577881948265e-11;
  // Adding 1.5 * 2^52 rounds x 2/pi to the nearest integer k (|k| <= 4 here). -ffast-math may
  // fold that away (and the compensated sums below, which then lose their extra bits), so it
  // gets nearbyint instead.
  const auto K = [&](double v) { return splat_as(x, v); };  // a constant as a V
#if defined(__FAST_MATH__)
  V k = x * two_over_pi;
  if constexpr (std::is_same_v<V, double>) {
    k = std::nearbyint(k);
  } else {
    for (int i = 0; i < kVecLanes; ++i) k[i] = std::nearbyint(k[i]);
  }
#else
  constexpr double magic = 6755399441055744.0;
  const V k = (x * two_over_pi + magic) - magic;
#endif
  const V y = x - k * p1;  // exact (Sterbenz)
  const V t = k * p2;      // exact
  const V r = y - t;
  const V bv = r - y;
  const V rl = ((y - (r - bv)) - (t + bv)) - k * p3;
  const V z = r * r;
  const V hz = 0.5 * z;
  const V z2 = z * z;
  const V z4 = z2 * z2;
  const V sp = (s1 + z * s2) + z2 * (s3 + z * s4) + z4 * (s5 + z * s6);
  const V cp = (c1 + z * c2) + z2 * (c3 + z * c4) + z4 * (c5 + z * c6);
  const V ps = r + (r * z * sp + (rl - rl * hz));
  const V w = 1.0 - hz;
  const V pc = w + ((((1.0 - w) - hz) + z2 * cp) - r * rl);
  // The quadrant m = k mod 4 in {0, 1, 2, 3}: sin = (s, c, -s, -c), cos = (c, -s, -c, s).
  // (Selects of constants and of values computed anyway: a select between two arithmetic
  // results would be turned into a branch, which no vectoriser accepts without AVX-512.)
  const V m0 = k + (k < 0.0 ? K(4.0) : K(0.0));
  const V m = m0 - (m0 > 3.5 ? K(4.0) : K(0.0));
  const auto odd = lane_abs(m - 2.0) == 1.0;
  const V sv = odd ? pc : ps;
  const V cv = odd ? ps : pc;
  const V sr = sv * (m > 1.5 ? K(-1.0) : K(1.0));
  c = cv * (lane_abs(m - 1.5) < 1.0 ? K(-1.0) : K(1.0));
  s = x == 0.0 ? x : sr;  // sin(-0) = -0
}

/// fdlibm's atan polynomial (aT[0..10] of s_atan.c), shared by both atan2 below.
inline constexpr double kAtanCoefficients[11] = {
    3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
    -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
    6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
    -3.65315727442169155270e-02, 1.62858201153657823623e-02};

/// The octant reduction of both atan2 below: mx = max(|x|, |y|) and mn = min (swap: |y| > |x|),
/// then fdlibm's reduction of t = mn/mx in [0, 1] to u = t, (2t - 1)/(2 + t) or
/// (t - 1)/(t + 1), |u| <= 7/16 (mid: t > 7/16, high: t > 11/16), with t folded into one
/// division: u = mn/mx, (2 mn - mx)/(2 mx + mn) or (mn - mx)/(mn + mx), whose numerators are
/// exact (Sterbenz), so u takes two roundings. Written as one formula each (2 a = a + a; the
/// other terms 0 or an operand) so that no arithmetic sits inside a select; atan2(0, 0) = 0
/// from u = 0/1. (trig3.hpp's reduction, the same operations.)
template <class V>
struct AtanOctant {
  decltype(V{} > V{}) swap, mid, high;
  V u;
};
template <class V>
EIGEN_ALWAYS_INLINE AtanOctant<V> atan_octant(V y, V x) noexcept {
  const auto k = [&](double c) { return splat_as(x, c); };  // a constant as a V
  const V ax = lane_abs(x), ay = lane_abs(y);
  const auto swap = ay > ax;
  const V mx = swap ? ay : ax;
  const V mn = swap ? ax : ay;
  const auto mid = mn > 0.4375 * mx;
  const auto high = mn > 0.6875 * mx;
  const auto mid_only = (mn > 0.4375 * mx) & (mn <= 0.6875 * mx);  // finite: mid && !high
  const V num = (mn + (mid_only ? mn : k(0.0))) - (mid ? mx : k(0.0));
  const V den0 = (mx + (mid_only ? mx : k(0.0))) + (mid ? mn : k(0.0));
  return {swap, mid, high, num / (den0 + (den0 == 0.0 ? k(1.0) : k(0.0)))};
}

/// atan2(y, x) for finite y, x below 1e300 in magnitude (precondition), < 2 ulp; see the
/// header comment. Quadrants and signed zeros as std::atan2, atan2(+-0, 0) = +-0.
/// NonNegative: the precondition x, y >= +0 as well, and the same result by fewer selects.
template <bool NonNegative = false, class V>
EIGEN_ALWAYS_INLINE V atan2(V y, V x) noexcept {
  const auto& a = kAtanCoefficients;
  constexpr double half_hi = 4.63647609000806093515e-01, half_lo = 2.26987774529616870924e-17;
  constexpr double pio4_hi = 7.85398163397448278999e-01, pio4_lo = 3.06161699786838301793e-17;
  constexpr double pio2_hi = 1.57079632679489655800e+00, pio2_lo = 6.12323399573676603587e-17;
  constexpr double pi_hi = 3.14159265358979311600e+00, pi_lo = 1.22464679914735317720e-16;
  // Sums of the above, rounded from long double to two parts (error < 2e-19, 0.001 ulp).
  constexpr double pio2_m_half_hi = 1.107148717794090408972e+00,
                   pio2_m_half_lo = 9.400032835449323442845e-17;  // pi/2 - atan 1/2 = atan 2
  constexpr double pi_m_half_hi = 2.677945044588986966971e+00,
                   pi_m_half_lo = 1.552577510999242349499e-16;  // pi - atan 1/2
  constexpr double pio2_p_half_hi = 2.034443935795702707026e+00,
                   pio2_p_half_lo = 2.840609691912021617100e-17;  // pi/2 + atan 1/2
  constexpr double three_pio4_hi = 2.356194490192344836998e+00,
                   three_pio4_lo = 9.194034422677077600383e-17;  // 3 pi/4
  const auto k = [&](double c) { return splat_as(x, c); };       // a constant as a V
  const AtanOctant<V> r = atan_octant(y, x);
  const auto swap = r.swap, mid = r.mid, high = r.high;
  const V u = r.u;
  const V z = u * u;
  const V w = z * z;
  // fdlibm's two halves of the polynomial in w = u^4, each by Estrin's scheme (depth 3 instead
  // of Horner's 5: the kernel is latency-bound); all coefficients of a half have one sign.
  const V w2 = w * w;
  const V t1 = z * (((a[0] + w * a[2]) + w2 * (a[4] + w * a[6])) + (w2 * w2) * (a[8] + w * a[10]));
  const V t2 = w * (((a[1] + w * a[3]) + w2 * (a[5] + w * a[7])) + (w2 * w2) * a[9]);
  const V p = u - u * (t1 + t2);  // atan(u)
  // atan2(|y|, x) = c + sg (b + p) with b in {0, atan 1/2, pi/4} (the reduction), c in
  // {0, pi/2, pi} and sg = +-1 (the octant). The base angle c + sg b is one two-part constant
  // per case, so that the result takes a single rounding of size: C_hi + (C_lo + sg p).
  // sx = -1 for x < 0 or x = -0, else 1 (a factor, and compared once for all the selects).
  if constexpr (NonNegative) {
    // x, y >= +0 (the log kernels' |v|, |w|): sx = 1, so half of the cases below go away.
    const V sg = swap ? k(-1.0) : k(1.0);
    const V mid_hi = swap ? k(pio2_m_half_hi) : k(half_hi);
    const V mid_lo = swap ? k(pio2_m_half_lo) : k(half_lo);
    const V low_hi = swap ? k(pio2_hi) : k(0.0);
    const V low_lo = swap ? k(pio2_lo) : k(0.0);
    const V c_hi = high ? k(pio4_hi) : (mid ? mid_hi : low_hi);
    const V c_lo = high ? k(pio4_lo) : (mid ? mid_lo : low_lo);
    return c_hi + (c_lo + sg * p);
  }
  const V sx = lane_copysign(k(1.0), x);
  const auto xneg = sx < 0.0;
  const V sg = swap ? -sx : sx;
  const V low_hi = swap ? k(pio2_hi) : (xneg ? k(pi_hi) : k(0.0));
  const V low_lo = swap ? k(pio2_lo) : (xneg ? k(pi_lo) : k(0.0));
  const V mid_hi =
      swap ? (xneg ? k(pio2_p_half_hi) : k(pio2_m_half_hi)) : (xneg ? k(pi_m_half_hi) : k(half_hi));
  const V mid_lo =
      swap ? (xneg ? k(pio2_p_half_lo) : k(pio2_m_half_lo)) : (xneg ? k(pi_m_half_lo) : k(half_lo));
  const V high_hi = xneg ? k(three_pio4_hi) : k(pio4_hi);
  const V high_lo = xneg ? k(three_pio4_lo) : k(pio4_lo);
  const V c_hi = high ? high_hi : (mid ? mid_hi : low_hi);
  const V c_lo = high ? high_lo : (mid ? mid_lo : low_lo);
  return lane_copysign(c_hi + (c_lo + sg * p), y);
}

/// atan2(y, x) exactly as detail/trig3.hpp evaluates it (the scalar Euler conversions' path):
/// t = min/max folded into the numerator and denominator of fdlibm's reduction, base angle and
/// quadrant added with two-part constants; < 2 ulp. The Euler batch kernels use it so that
/// they round as the scalar ones do; `atan2` above is the more accurate one for log.
template <class V>
EIGEN_ALWAYS_INLINE V atan2_trig3(V y, V x) noexcept {
  const auto& a = kAtanCoefficients;
  constexpr double half_hi = 4.63647609000806093515e-01, half_lo = 2.26987774529616870924e-17;
  constexpr double pio4_hi = 7.85398163397448278999e-01, pio4_lo = 3.06161699786838301793e-17;
  constexpr double pio2_hi = 1.57079632679489655800e+00, pio2_lo = 6.12323399573676603587e-17;
  constexpr double pi_hi = 3.14159265358979311600e+00, pi_lo = 1.22464679914735317720e-16;
  const auto k = [&](double c) { return splat_as(x, c); };  // a constant as a V
  const AtanOctant<V> r = atan_octant(y, x);
  const auto swap = r.swap, mid = r.mid, high = r.high;
  const V u = r.u;
  const V z = u * u;
  const V w = z * z;
  const V t1 = z * (a[0] + w * (a[2] + w * (a[4] + w * (a[6] + w * (a[8] + w * a[10])))));
  const V t2 = w * (a[1] + w * (a[3] + w * (a[5] + w * (a[7] + w * a[9]))));
  const V b_hi = high ? k(pio4_hi) : (mid ? k(half_hi) : k(0.0));
  const V b_lo = high ? k(pio4_lo) : (mid ? k(half_lo) : k(0.0));
  const V r0 = b_hi + ((u - u * (t1 + t2)) + b_lo);  // atan(mn/mx) in [0, pi/4]
  const V sx = lane_copysign(k(1.0), x);
  const auto xneg = sx < 0.0;
  const V c_hi = swap ? k(pio2_hi) : (xneg ? k(pi_hi) : k(0.0));
  const V c_lo = swap ? k(pio2_lo) : (xneg ? k(pi_lo) : k(0.0));
  const V r1 = r0 * (swap ? -sx : sx);
  return lane_copysign((c_hi + r1) + c_lo, y);
}

/// Forces a lambda inline (after its parameter list): the lane lambdas of for_lanes are large,
/// and GCC 12 otherwise calls them out of line once per register of lanes (batch::log<SO3>:
/// 2.5 instead of 4.4 times Eigen's loop at -O3 with AVX2).
#if defined(__GNUC__)
#define RIGID_LANES_INLINE __attribute__((always_inline))
#else
#define RIGID_LANES_INLINE
#endif

/// The lane loop of a block: f(j, V{}) for each group of lanes starting at j, with V = VecD
/// for double and VecF for float (kVecLanes lanes) where the vector extensions exist, else
/// V = T (one lane). The kernels' lane code is written once, generic in V, reads and writes
/// lanes by ld and st, and goes to double and back by widen and narrow. (With V = float the
/// loop vectoriser left these lanes scalar: the selects, as for double.)
template <class T, class F>
EIGEN_ALWAYS_INLINE void for_lanes(F&& f) {
#if defined(RIGID_BATCH_VECTOR_EXT)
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
template <class V, class T>
EIGEN_ALWAYS_INLINE V ld(const T* p, int j) noexcept {
  if constexpr (std::is_same_v<V, T>) {
    return p[j];
  } else {
    return vload(p + j);
  }
}
template <class V, class T>
EIGEN_ALWAYS_INLINE void st(T* p, int j, V v) noexcept {
  if constexpr (std::is_same_v<V, T>) {
    p[j] = v;
  } else {
    vstore(p + j, v);
  }
}

}  // namespace rigid::detail::batch

namespace rigid::detail {
#if defined(RIGID_BATCH_VECTOR_EXT)
/// The series constants of detail/math.hpp in the lane types: rounded once to the lane's
/// scalar, as T(v) there.
template <>
struct LaneConstant<batch::VecD> {
  static batch::VecD of(long double v) noexcept { return batch::splat(static_cast<double>(v)); }
};
template <>
struct LaneConstant<batch::VecF> {
  static batch::VecF of(long double v) noexcept {
    const float f = static_cast<float>(v);
    batch::VecF r{};
    for (int i = 0; i < batch::kVecLanes; ++i) r[i] = f;
    return r;
  }
};
#endif
}  // namespace rigid::detail
