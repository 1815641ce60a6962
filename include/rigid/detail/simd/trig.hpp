// rigid — internal: the one sin/cos and atan2 of rigid, branch-free functions of a lane
// type (detail/simd/lanes.hpp: selects on values, no calls, no loops), and the 3-wide forms
// sincos3 / atan2_3 of the scalar Euler conversions over them. On scalars a loop over a
// block of lanes that calls them is vectorised by the compiler where it can if-convert the
// selects; on VecD they are vector code by construction.
//
// Both are evaluated in double (float callers round the result, < 1 ulp of float) with
// fdlibm's polynomials:
// - poly_sincos(x): |x| < 1e5 (precondition). Cody-Waite reduction by pi/2 in three parts
//   (k p1, k p2 exact for |k| < 2^20), the remainder r + rl kept as a double-double with
//   |r| <= pi/4 (+ 2^-50), then fdlibm's __kernel_sin / __kernel_cos (minimax on
//   [-pi/4, pi/4], relative error < 2^-58, evaluated by Estrin's scheme) and the quadrant
//   k mod 4 chosen by comparisons. Error < 1 ulp; tests/test_batch.cpp sweeps [-7, 7] against
//   long double std::sin/std::cos and asserts the maximum.
// - poly_atan2(y, x): finite y, x below 1e300 in magnitude (precondition). One division: the
//   ratio min/max reduced to |u| <= 7/16 around atan 0, atan 1/2 or atan 1 with the ratio
//   folded into the reduction's numerator and denominator, fdlibm's atan polynomial (error
//   < 2^-57 on |u| <= 7/16; its two halves by Estrin's scheme), then the base angle of the
//   octant and the reduction as one two-part constant, so that the result is rounded once;
//   atan2(0, 0) = 0 and the sign of a zero y is kept. Error < 1.5 ulp (the test sweeps the
//   unit circle and the ratio range against long double std::atan2, on scalars and VecD).
//   poly_atan2<true> is the same for x, y >= +0 with fewer selects. The log and the Euler
//   conversions (scalar atan2_3 and the batch kernels alike) call it.
// - sincos3, atan2_3: three values at once in one VecD (4 lanes with AVX, else 2 x 2), for
//   float and double under GCC or Clang without -ffast-math (which would fold the rounding
//   tricks) and without x87 excess precision; elsewhere, and for |x| >= 1e5, std::sin,
//   std::cos, std::atan2. Other scalars (long double, ceres::Jet) use their own functions
//   (found by `using std::...;` and ADL).
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <cmath>
#include <type_traits>

#include "rigid/detail/simd/lanes.hpp"

/// 1 where sincos3 and atan2_3 evaluate the polynomials on VecD, else 0 (std functions).
#if RIGID_DETAIL_VECTOR_EXT && !defined(__FAST_MATH__) && defined(__FLT_EVAL_METHOD__) && \
    __FLT_EVAL_METHOD__ == 0
#define RIGID_DETAIL_TRIG3_VECTOR 1
#else
#define RIGID_DETAIL_TRIG3_VECTOR 0
#endif

namespace rigid::detail {

/// sin(x) and cos(x) for |x| < 1e5 (precondition), < 1 ulp; see the header comment. (These
/// three are forced inline: GCC -O2 otherwise calls them from the lane loops.)
template <class V>
EIGEN_ALWAYS_INLINE void poly_sincos(V x, V& s, V& c) noexcept {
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
  // Adding 1.5 * 2^52 rounds to the nearest integer: k = round(x 2/pi) and the quadrant
  // m = k - 4 round(k/4) in {-2, -1, 0, 1, 2} (k mod 4). -ffast-math may fold that away (and
  // the compensated sums below, which then lose their extra bits), so it gets nearbyint.
  const auto K = [&](double v) { return splat_as(x, v); };  // a constant as a V
#if defined(__FAST_MATH__)
  V k = x * two_over_pi, q = k;
  if constexpr (std::is_same_v<V, double>) {
    k = std::nearbyint(k);
    q = std::nearbyint(0.25 * k);
  } else {
    for (int i = 0; i < kVecLanes; ++i) k[i] = std::nearbyint(k[i]);
    for (int i = 0; i < kVecLanes; ++i) q[i] = std::nearbyint(0.25 * k[i]);
  }
  const V m = k - 4.0 * q;
#else
  constexpr double magic = 6755399441055744.0;
  const V k = (x * two_over_pi + magic) - magic;
  const V m = k - 4.0 * ((k * 0.25 + magic) - magic);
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
  // The quadrant m = k mod 4: sin = (s, c, -s, -c), cos = (c, -s, -c, s) for m = 0, 1, 2, 3
  // (m = -1 is 3, m = -2 is 2). (Selects of constants and of values computed anyway: a
  // select between two arithmetic results would be turned into a branch, which no
  // vectoriser accepts without AVX-512.)
  const auto odd = lane_abs(m) == 1.0;
  const V sv = odd ? pc : ps;
  const V cv = odd ? ps : pc;
  const V sr = sv * (lane_abs(m - 0.5) > 1.0 ? K(-1.0) : K(1.0));
  c = cv * (lane_abs(m + 0.5) > 1.0 ? K(-1.0) : K(1.0));
  s = x == 0.0 ? x : sr;  // sin(-0) = -0
}

/// fdlibm's atan polynomial (aT[0..10] of s_atan.c) of poly_atan2.
inline constexpr double kAtanCoefficients[11] = {
    3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
    -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
    6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
    -3.65315727442169155270e-02, 1.62858201153657823623e-02};

/// The octant reduction of poly_atan2: mx = max(|x|, |y|) and mn = min (swap: |y| > |x|),
/// then fdlibm's reduction of t = mn/mx in [0, 1] to u = t, (2t - 1)/(2 + t) or
/// (t - 1)/(t + 1), |u| <= 7/16 (mid: t > 7/16, high: t > 11/16), with t folded into one
/// division: u = mn/mx, (2 mn - mx)/(2 mx + mn) or (mn - mx)/(mn + mx), whose numerators are
/// exact (Sterbenz), so u takes two roundings. Written as one formula each (2 a = a + a; the
/// other terms 0 or an operand) so that no arithmetic sits inside a select; atan2(0, 0) = 0
/// from u = 0/1.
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

/// atan2(y, x) for finite y, x below 1e300 in magnitude (precondition), < 1.5 ulp; see the
/// header comment. Quadrants and signed zeros as std::atan2, atan2(+-0, 0) = +-0.
/// NonNegative: the precondition x, y >= +0 as well, and the same result by fewer selects.
template <bool NonNegative = false, class V>
EIGEN_ALWAYS_INLINE V poly_atan2(V y, V x) noexcept {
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

/// s[n] = sin(x[n]), c[n] = cos(x[n]) for n = 0, 1, 2 (see the header comment for accuracy).
template <class T>
void sincos3(const T (&x)[3], T (&s)[3], T (&c)[3]) noexcept {
  using std::abs;
  using std::cos;
  using std::sin;
#if RIGID_DETAIL_TRIG3_VECTOR
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    // One test for the three (a NaN may take either path; both return NaN).
    const T m01 = abs(x[0]) > abs(x[1]) ? abs(x[0]) : abs(x[1]);
    const T m = m01 > abs(x[2]) ? m01 : abs(x[2]);
    if (m < T(1e5)) {
#if RIGID_DETAIL_AVX  // kVecLanes = 4
      VecD sv, cv;
      poly_sincos(VecD{double(x[0]), double(x[1]), double(x[2]), 0.0}, sv, cv);
      for (int n = 0; n < 3; ++n) s[n] = T(sv[n]), c[n] = T(cv[n]);
#else
      VecD sa, ca, sb, cb;
      poly_sincos(VecD{double(x[0]), double(x[1])}, sa, ca);
      poly_sincos(VecD{double(x[2]), 0.0}, sb, cb);
      s[0] = T(sa[0]), s[1] = T(sa[1]), s[2] = T(sb[0]);
      c[0] = T(ca[0]), c[1] = T(ca[1]), c[2] = T(cb[0]);
#endif
      return;
    }
  }
#endif
  for (int n = 0; n < 3; ++n) {
    s[n] = sin(x[n]);
    c[n] = cos(x[n]);
  }
}

/// r[n] = atan2(y[n], x[n]) for n = 0, 1, 2 (see the header comment for accuracy).
template <class T>
void atan2_3(const T (&y)[3], const T (&x)[3], T (&r)[3]) noexcept {
  using std::atan2;
#if RIGID_DETAIL_TRIG3_VECTOR
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
#if RIGID_DETAIL_AVX  // kVecLanes = 4
    const VecD v = poly_atan2(VecD{double(y[0]), double(y[1]), double(y[2]), 0.0},
                              VecD{double(x[0]), double(x[1]), double(x[2]), 1.0});
    for (int n = 0; n < 3; ++n) r[n] = T(v[n]);
#else
    const VecD a = poly_atan2(VecD{double(y[0]), double(y[1])}, VecD{double(x[0]), double(x[1])});
    const VecD b = poly_atan2(VecD{double(y[2]), 0.0}, VecD{double(x[2]), 1.0});
    r[0] = T(a[0]), r[1] = T(a[1]), r[2] = T(b[0]);
#endif
    return;
  }
#endif
  for (int n = 0; n < 3; ++n) r[n] = atan2(y[n], x[n]);
}

}  // namespace rigid::detail
