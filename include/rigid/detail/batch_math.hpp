// rigid — internal numerics of the batch kernels (rigid/batch.hpp): the block size of the
// structure-of-arrays staging, and sin/cos and atan2 written as branch-free scalar functions
// (selects on values, no calls, no loops) so that a loop over a block of lanes that calls
// them is vectorised by the compiler.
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
// - atan2(y, x): finite y, x below 1e300 in magnitude (precondition). One division:
//   t = min/max in [0, 1], reduced to |u| <= 7/16 around atan 0, atan 1/2 or atan 1, fdlibm's
//   atan polynomial (error < 2^-57 on |u| <= 7/16), then the base angle of the octant and the
//   reduction as one two-part constant, so that the result is rounded once; atan2(0, 0) = 0
//   and the sign of a zero y is kept. Error < 1.5 ulp (the test sweeps the unit circle and
//   the ratio range against long double std::atan2). For the log kernels, whose scalar path
//   calls libm's atan.
// - atan2_trig3(y, x): trig3.hpp's own atan2 (one division, < 2 ulp), for the Euler kernels,
//   so that they round exactly as the scalar Euler conversions do.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace rigid::detail::batch {

/// Elements per structure-of-arrays block: 16 lanes fill 4 AVX2 (2 AVX-512, 8 SSE2)
/// registers of doubles per input row, enough independent work to hide the latency of the
/// polynomials, and a block of 9 rows (a rotation matrix) is still only 1.2 kB of stack.
inline constexpr int kBlock = 16;

/// sin(x) and cos(x) for |x| <= 7 (precondition), < 1 ulp; see the header comment. (These
/// three are forced inline: GCC -O2 otherwise calls them from the lane loops.)
EIGEN_ALWAYS_INLINE void sincos_small(double x, double& s, double& c) noexcept {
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
#if defined(__FAST_MATH__)
  const double k = std::nearbyint(x * two_over_pi);
#else
  constexpr double magic = 6755399441055744.0;
  const double k = (x * two_over_pi + magic) - magic;
#endif
  const double y = x - k * p1;  // exact (Sterbenz)
  const double t = k * p2;      // exact
  const double r = y - t;
  const double bv = r - y;
  const double rl = ((y - (r - bv)) - (t + bv)) - k * p3;
  const double z = r * r;
  const double hz = 0.5 * z;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  const double sp = (s1 + z * s2) + z2 * (s3 + z * s4) + z4 * (s5 + z * s6);
  const double cp = (c1 + z * c2) + z2 * (c3 + z * c4) + z4 * (c5 + z * c6);
  const double ps = r + (r * z * sp + (rl - rl * hz));
  const double w = 1.0 - hz;
  const double pc = w + ((((1.0 - w) - hz) + z2 * cp) - r * rl);
  // The quadrant m = k mod 4 in {0, 1, 2, 3}: sin = (s, c, -s, -c), cos = (c, -s, -c, s).
  // (Selects of constants and of values computed anyway: a select between two arithmetic
  // results would be turned into a branch, which no vectoriser accepts without AVX-512.)
  const double m0 = k + (k < 0.0 ? 4.0 : 0.0);
  const double m = m0 - (m0 > 3.5 ? 4.0 : 0.0);
  const bool odd = std::abs(m - 2.0) == 1.0;
  const double sv = odd ? pc : ps;
  const double cv = odd ? ps : pc;
  const double sr = sv * (m > 1.5 ? -1.0 : 1.0);
  c = cv * (std::abs(m - 1.5) < 1.0 ? -1.0 : 1.0);
  s = x == 0.0 ? x : sr;  // sin(-0) = -0
}

/// atan2(y, x) for finite y, x below 1e300 in magnitude (precondition), < 2 ulp; see the
/// header comment. Quadrants and signed zeros as std::atan2, atan2(+-0, 0) = +-0.
EIGEN_ALWAYS_INLINE double atan2(double y, double x) noexcept {
  constexpr double a0 = 3.33333333333329318027e-01, a1 = -1.99999999998764832476e-01,
                   a2 = 1.42857142725034663711e-01, a3 = -1.11111104054623557880e-01,
                   a4 = 9.09088713343650656196e-02, a5 = -7.69187620504482999495e-02,
                   a6 = 6.66107313738753120669e-02, a7 = -5.83357013379057348645e-02,
                   a8 = 4.97687799461593236017e-02, a9 = -3.65315727442169155270e-02,
                   a10 = 1.62858201153657823623e-02;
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
  const double ax = std::abs(x), ay = std::abs(y);
  const bool swap = ay > ax;
  const double mx = swap ? ay : ax;
  const double mn = swap ? ax : ay;
  // t = mn/mx in [0, 1] (one rounding, as atan(y/x) would have), then fdlibm's reduction
  // u = t, (2t - 1)/(2 + t) or (t - 1)/(t + 1), |u| <= 7/16, whose numerators are exact
  // (Sterbenz). Written as one formula each (2t = t + t; the other terms 0, 1, 2 or t) so that
  // no arithmetic sits inside a select. atan2(0, 0) = 0 from t = 0/1.
  const double t = mn / (mx + (mx == 0.0 ? 1.0 : 0.0));
  const bool mid = t > 0.4375;
  const bool high = t > 0.6875;
  const bool mid_only = mid && !high;
  const double num = (t + (mid_only ? t : 0.0)) - (mid ? 1.0 : 0.0);
  const double den = (mid ? t : 0.0) + (mid_only ? 2.0 : 1.0);
  const double u = num / den;
  const double z = u * u;
  const double w = z * z;
  const double t1 = z * (a0 + w * (a2 + w * (a4 + w * (a6 + w * (a8 + w * a10)))));
  const double t2 = w * (a1 + w * (a3 + w * (a5 + w * (a7 + w * a9))));
  const double p = u - u * (t1 + t2);  // atan(u)
  // atan2(|y|, x) = c + sg (b + p) with b in {0, atan 1/2, pi/4} (the reduction), c in
  // {0, pi/2, pi} and sg = +-1 (the octant). The base angle c + sg b is one two-part constant
  // per case, so that the result takes a single rounding of size: C_hi + (C_lo + sg p).
  // sx = -1 for x < 0 or x = -0, else 1 (a factor, and compared once for all the selects).
  const double sx = std::copysign(1.0, x);
  const bool xneg = sx < 0.0;
  const double sg = swap ? -sx : sx;
  const double low_hi = swap ? pio2_hi : (xneg ? pi_hi : 0.0);
  const double low_lo = swap ? pio2_lo : (xneg ? pi_lo : 0.0);
  const double mid_hi =
      swap ? (xneg ? pio2_p_half_hi : pio2_m_half_hi) : (xneg ? pi_m_half_hi : half_hi);
  const double mid_lo =
      swap ? (xneg ? pio2_p_half_lo : pio2_m_half_lo) : (xneg ? pi_m_half_lo : half_lo);
  const double high_hi = xneg ? three_pio4_hi : pio4_hi;
  const double high_lo = xneg ? three_pio4_lo : pio4_lo;
  const double c_hi = high ? high_hi : (mid ? mid_hi : low_hi);
  const double c_lo = high ? high_lo : (mid ? mid_lo : low_lo);
  return std::copysign(c_hi + (c_lo + sg * p), y);
}

/// atan2(y, x) exactly as detail/trig3.hpp evaluates it (the scalar Euler conversions' path):
/// t = min/max folded into the numerator and denominator of fdlibm's reduction, base angle and
/// quadrant added with two-part constants; < 2 ulp. The Euler batch kernels use it so that
/// they round as the scalar ones do; `atan2` above is the more accurate one for log.
EIGEN_ALWAYS_INLINE double atan2_trig3(double y, double x) noexcept {
  constexpr double a0 = 3.33333333333329318027e-01, a1 = -1.99999999998764832476e-01,
                   a2 = 1.42857142725034663711e-01, a3 = -1.11111104054623557880e-01,
                   a4 = 9.09088713343650656196e-02, a5 = -7.69187620504482999495e-02,
                   a6 = 6.66107313738753120669e-02, a7 = -5.83357013379057348645e-02,
                   a8 = 4.97687799461593236017e-02, a9 = -3.65315727442169155270e-02,
                   a10 = 1.62858201153657823623e-02;
  constexpr double half_hi = 4.63647609000806093515e-01, half_lo = 2.26987774529616870924e-17;
  constexpr double pio4_hi = 7.85398163397448278999e-01, pio4_lo = 3.06161699786838301793e-17;
  constexpr double pio2_hi = 1.57079632679489655800e+00, pio2_lo = 6.12323399573676603587e-17;
  constexpr double pi_hi = 3.14159265358979311600e+00, pi_lo = 1.22464679914735317720e-16;
  const double ax = std::abs(x), ay = std::abs(y);
  const bool swap = ay > ax;
  const double mx = swap ? ay : ax;
  const double mn = swap ? ax : ay;
  const bool mid = mn > 0.4375 * mx;
  const bool high = mn > 0.6875 * mx;
  // trig3's num = high ? mn - mx : (mid ? 2 mn - mx : mn) and den = high ? mn + mx :
  // (mid ? 2 mx + mn : mx) as one formula each (2 a = a + a; the other terms 0 or an operand).
  const bool mid_only = mid && !high;
  const double num = (mn + (mid_only ? mn : 0.0)) - (mid ? mx : 0.0);
  const double den0 = (mx + (mid_only ? mx : 0.0)) + (mid ? mn : 0.0);
  const double den = den0 + (den0 == 0.0 ? 1.0 : 0.0);  // atan2(0, 0) = 0
  const double u = num / den;
  const double z = u * u;
  const double w = z * z;
  const double t1 = z * (a0 + w * (a2 + w * (a4 + w * (a6 + w * (a8 + w * a10)))));
  const double t2 = w * (a1 + w * (a3 + w * (a5 + w * (a7 + w * a9))));
  const double b_hi = high ? pio4_hi : (mid ? half_hi : 0.0);
  const double b_lo = high ? pio4_lo : (mid ? half_lo : 0.0);
  const double r0 = b_hi + ((u - u * (t1 + t2)) + b_lo);  // atan(mn/mx) in [0, pi/4]
  const double sx = std::copysign(1.0, x);
  const bool xneg = sx < 0.0;
  const double c_hi = swap ? pio2_hi : (xneg ? pi_hi : 0.0);
  const double c_lo = swap ? pio2_lo : (xneg ? pi_lo : 0.0);
  const double r1 = r0 * (swap ? -sx : sx);
  return std::copysign((c_hi + r1) + c_lo, y);
}

}  // namespace rigid::detail::batch
