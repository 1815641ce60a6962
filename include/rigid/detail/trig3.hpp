// rigid — internal numerics: sin/cos and atan2 of three values at once.
//
// The Euler-angle conversions need three sine-cosine pairs (angles -> rotation) or three
// arctangents (rotation -> angles), and nothing else of consequence: one libm call each makes
// them no faster than composing three AngleAxis. For float and double under GCC or Clang the
// three evaluations share one SIMD register (GCC vector extensions: 4 lanes with AVX, else
// 2 x 2 lanes), computed in double with fdlibm's polynomials:
// - sincos3: |error| < 1 ulp (measured 0.85) for |x| < 1e5 (Cody-Waite reduction by pi/2
//   in three parts, the remainder kept as a double-double; fdlibm's __kernel_sin and
//   __kernel_cos polynomials, evaluated by Estrin's scheme); outside that range, or under
//   -ffast-math (which would fold the rounding tricks) or with x87 excess precision,
//   std::sin/std::cos.
// - atan2_3: |error| < 2 ulp (measured 1.52) for finite arguments below 1e300 in magnitude
//   (one division: t = min/max in [0, 1] reduced to |u| <= 7/16 around atan 0, atan 1/2 or
//   atan 1; fdlibm's atan polynomial; the base angle and quadrant added with two-part
//   constants); the signs of zeros as std::atan2, and atan2(0, 0) = 0.
// With AVX each call is one 4-lane evaluation (about 7 ns for the three sincos on the
// benchmark machine, against 32 ns for three libm sin/cos pairs).
// float results are the double results rounded (< 1 ulp). Other scalars (long double,
// ceres::Jet) use their own sin, cos, atan2 (found by `using std::...;` and ADL).
#pragma once

#include <cmath>
#include <type_traits>

#if defined(__GNUC__) && !defined(__FAST_MATH__) && defined(__FLT_EVAL_METHOD__) && \
    __FLT_EVAL_METHOD__ == 0
#define RIGID_DETAIL_TRIG3_VECTOR 1
#else
#define RIGID_DETAIL_TRIG3_VECTOR 0
#endif

namespace rigid::detail {

#if RIGID_DETAIL_TRIG3_VECTOR
namespace trig3 {

#if defined(__AVX__)
#define RIGID_DETAIL_TRIG3_LANES 4
#else
#define RIGID_DETAIL_TRIG3_LANES 2
#endif
typedef double vd __attribute__((vector_size(8 * RIGID_DETAIL_TRIG3_LANES)));
typedef long long vi __attribute__((vector_size(8 * RIGID_DETAIL_TRIG3_LANES)));

inline constexpr long long sign_bit = static_cast<long long>(0x8000000000000000ULL);

// Bit casts between the two vector types (GCC's vector casts reinterpret the bits).
inline vi bits_of(vd v) noexcept { return (vi)v; }
inline vd from_bits(vi v) noexcept { return (vd)v; }

/// sin and cos lane by lane, |x| < 1e5 (precondition).
inline void sincos(vd x, vd& s, vd& c) noexcept {
  // pi/2 = p1 + p2 + p3: p1, p2 of 33 significant bits, so k p1 and k p2 are exact for
  // |k| < 2^20, p3 the rest rounded (fdlibm's pio2_1, pio2_2, pio2_2t).
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double p1 = 1.57079632673412561417e+00;
  constexpr double p2 = 6.07710050630396597660e-11;
  constexpr double p3 = 2.02226624879595063154e-21;
  // fdlibm __kernel_sin and __kernel_cos: minimax on [-pi/4, pi/4], error < 2^-58.
  constexpr double s1 = -1.66666666666666324348e-01, s2 = 8.33333333332248946124e-03,
                   s3 = -1.98412698298579493134e-04, s4 = 2.75573137070700676789e-06,
                   s5 = -2.50507602534068634195e-08, s6 = 1.58969099521155010221e-10;
  constexpr double c1 = 4.16666666666666019037e-02, c2 = -1.38888888888741095749e-03,
                   c3 = 2.48015872894767294178e-05, c4 = -2.75573143513906633035e-07,
                   c5 = 2.08757232129817482790e-09, c6 = -1.13596475577881948265e-11;
  // Adding 1.5 * 2^52 rounds to an integer k (round to nearest), readable in the low bits.
  constexpr double magic = 6755399441055744.0;
  const vd kd = x * two_over_pi + magic;
  const vi bits = bits_of(kd);
  const vd k = kd - magic;
  const vd y = x - k * p1;  // exact (Sterbenz)
  const vd t = k * p2;      // exact
  // r + rl = x - k pi/2 (TwoSum for y - t, then the third part).
  const vd r = y - t;
  const vd bv = r - y;
  const vd rl = ((y - (r - bv)) - (t + bv)) - k * p3;
  const vd z = r * r;
  const vd hz = 0.5 * z;
  // sin(r + rl) = r + r^3 S(z) + rl (1 - z/2); cos(r + rl) = 1 - z/2 + z^2 C(z) - r rl with
  // 1 - z/2 compensated (fdlibm's w + ((1 - w) - hz)).
  // The polynomials by Estrin's scheme (powers z, z^2, z^4: a short dependency chain).
  const vd z2 = z * z;
  const vd z4 = z2 * z2;
  const vd sp = (s1 + z * s2) + z2 * (s3 + z * s4) + z4 * (s5 + z * s6);
  const vd cp = (c1 + z * c2) + z2 * (c3 + z * c4) + z4 * (c5 + z * c6);
  const vd ps = r + (r * z * sp + (rl - rl * hz));
  const vd w = 1.0 - hz;
  const vd pc = w + ((((1.0 - w) - hz) + z2 * cp) - r * rl);
  // Quadrant k mod 4: sin = (s, c, -s, -c), cos = (c, -s, -c, s).
  const vi odd = (bits & 1) != 0;
  const vd sv = odd ? pc : ps;
  const vd cv = odd ? ps : pc;
  const vi sneg = (bits & 2) << 62;
  const vi cneg = ((bits + 1) & 2) << 62;
  const vi si = bits_of(sv) ^ sneg;
  const vi ci = bits_of(cv) ^ cneg;
  const vd sr = from_bits(si);
  s = x == 0.0 ? x : sr;  // sin(-0) = -0
  c = from_bits(ci);
}

/// atan2(y, x) lane by lane for finite y, x below 1e300 in magnitude.
inline vd atan2(vd y, vd x) noexcept {
  // fdlibm atan: atan(u) = u - u (z S1(z^2) + z^2 S2(z^2)), z = u^2, for |u| <= 7/16.
  constexpr double a0 = 3.33333333333329318027e-01, a1 = -1.99999999998764832476e-01,
                   a2 = 1.42857142725034663711e-01, a3 = -1.11111104054623557880e-01,
                   a4 = 9.09088713343650656196e-02, a5 = -7.69187620504482999495e-02,
                   a6 = 6.66107313738753120669e-02, a7 = -5.83357013379057348645e-02,
                   a8 = 4.97687799461593236017e-02, a9 = -3.65315727442169155270e-02,
                   a10 = 1.62858201153657823623e-02;
  // Two-part constants: atan(1/2), pi/4, pi/2, pi.
  constexpr double half_hi = 4.63647609000806093515e-01, half_lo = 2.26987774529616870924e-17;
  constexpr double pio4_hi = 7.85398163397448278999e-01, pio4_lo = 3.06161699786838301793e-17;
  constexpr double pio2_hi = 1.57079632679489655800e+00, pio2_lo = 6.12323399573676603587e-17;
  constexpr double pi_hi = 3.14159265358979311600e+00, pi_lo = 1.22464679914735317720e-16;
  const vi yb = bits_of(y);
  const vi xb = bits_of(x);
  const vi ayb = yb & ~sign_bit, axb = xb & ~sign_bit;
  const vd ax = from_bits(axb);
  const vd ay = from_bits(ayb);
  const vi swap = ay > ax;
  const vd mx = swap ? ay : ax;
  const vd mn = swap ? ax : ay;
  // t = mn/mx in [0, 1]; u = t, (2t - 1)/(2 + t) or (t - 1)/(t + 1): |u| <= 7/16.
  const vi mid = mn > 0.4375 * mx;
  const vi high = mn > 0.6875 * mx;
  const vd num = high ? mn - mx : (mid ? 2.0 * mn - mx : mn);
  vd den = high ? mn + mx : (mid ? 2.0 * mx + mn : mx);
  den = den == 0.0 ? den + 1.0 : den;  // atan2(0, 0) = 0
  const vd u = num / den;
  const vd z = u * u;
  const vd w = z * z;
  const vd t1 = z * (a0 + w * (a2 + w * (a4 + w * (a6 + w * (a8 + w * a10)))));
  const vd t2 = w * (a1 + w * (a3 + w * (a5 + w * (a7 + w * a9))));
  const vd zero = {};
  const vd b_hi = high ? zero + pio4_hi : (mid ? zero + half_hi : zero);
  const vd b_lo = high ? zero + pio4_lo : (mid ? zero + half_lo : zero);
  const vd r0 = b_hi + ((u - u * (t1 + t2)) + b_lo);  // atan(mn/mx) in [0, pi/4]
  // atan2(|y|, x) = c + r0 or c - r0 with c in {0, pi/2, pi}.
  const vi xneg = xb < 0;
  const vd c_hi = swap ? zero + pio2_hi : (xneg ? zero + pi_hi : zero);
  const vd c_lo = swap ? zero + pio2_lo : (xneg ? zero + pi_lo : zero);
  const vi r0i = bits_of(r0) ^ ((swap ^ xneg) & sign_bit);
  const vd res = (c_hi + from_bits(r0i)) + c_lo;
  const vi out = bits_of(res) | (yb & sign_bit);
  return from_bits(out);
}

}  // namespace trig3
#endif  // RIGID_DETAIL_TRIG3_VECTOR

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
      using trig3::vd;
#if RIGID_DETAIL_TRIG3_LANES == 4
      vd sv, cv;
      trig3::sincos(vd{double(x[0]), double(x[1]), double(x[2]), 0.0}, sv, cv);
      for (int n = 0; n < 3; ++n) s[n] = T(sv[n]), c[n] = T(cv[n]);
#else
      vd sa, ca, sb, cb;
      trig3::sincos(vd{double(x[0]), double(x[1])}, sa, ca);
      trig3::sincos(vd{double(x[2]), 0.0}, sb, cb);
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
    using trig3::vd;
#if RIGID_DETAIL_TRIG3_LANES == 4
    const vd v = trig3::atan2(vd{double(y[0]), double(y[1]), double(y[2]), 0.0},
                              vd{double(x[0]), double(x[1]), double(x[2]), 1.0});
    for (int n = 0; n < 3; ++n) r[n] = T(v[n]);
#else
    const vd a = trig3::atan2(vd{double(y[0]), double(y[1])}, vd{double(x[0]), double(x[1])});
    const vd b = trig3::atan2(vd{double(y[2]), 0.0}, vd{double(x[2]), 1.0});
    r[0] = T(a[0]), r[1] = T(a[1]), r[2] = T(b[0]);
#endif
    return;
  }
#endif
  for (int n = 0; n < 3; ++n) r[n] = atan2(y[n], x[n]);
}

}  // namespace rigid::detail
