// rigid — internal: the Euler-angle formulas shared by rigid::Euler and the batch kernels:
// the compile-time axis sequence, the angle wrap, and the canonical (x-y-z / x-y-x) matrix
// and quaternion from sines and cosines. Each is written once over its lane type.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <cmath>

#include "rigid/common.hpp"
#include "rigid/detail/simd/lanes.hpp"

namespace rigid::detail {

/// Compile-time description of an axis sequence (see the header comment for P and e).
template <int A0, int A1, int A2>
struct EulerAxes {
  static constexpr bool valid =
      A0 >= 0 && A0 <= 2 && A1 >= 0 && A1 <= 2 && A2 >= 0 && A2 <= 2 && A0 != A1 && A1 != A2;
  static constexpr bool proper = A0 == A2;
  static constexpr int i = A0;
  static constexpr int j = A1;
  static constexpr int k = 3 - A0 - A1;
  /// +1 when (i, j, k) is a cyclic permutation of (0, 1, 2), else -1.
  static constexpr int parity = (j == (i + 1) % 3) ? 1 : -1;
  /// Reference axis r (x, y, z) maps to axis p[r] of the sequence, with sign s[r].
  static constexpr int p[3] = {i, j, k};
  static constexpr int s[3] = {1, 1, parity};
  /// The third angle of the reference sequence is third_sign times ga (e for Tait-Bryan).
  static constexpr int third_sign = proper ? 1 : parity;
  /// "ZXY" and the extrinsic name "yxz" (the reversed sequence about fixed axes).
  static constexpr char name[4] = {char('X' + A0), char('X' + A1), char('X' + A2), '\0'};
  static constexpr char extrinsic_name[4] = {char('x' + A2), char('x' + A1), char('x' + A0), '\0'};
  /// "rigid::EulerZXY::from_matrix", the prefix of from_matrix's error messages.
  static constexpr char from_matrix_name[] = {'r',
                                              'i',
                                              'g',
                                              'i',
                                              'd',
                                              ':',
                                              ':',
                                              'E',
                                              'u',
                                              'l',
                                              'e',
                                              'r',
                                              char('X' + A0),
                                              char('X' + A1),
                                              char('X' + A2),
                                              ':',
                                              ':',
                                              'f',
                                              'r',
                                              'o',
                                              'm',
                                              '_',
                                              'm',
                                              'a',
                                              't',
                                              'r',
                                              'i',
                                              'x',
                                              '\0'};
};

/// x or -x by a compile-time sign: folds to nothing or a negation.
template <int S, class T>
EIGEN_ALWAYS_INLINE T signed_by(const T& x) noexcept {
  if constexpr (S > 0) {
    return x;
  } else {
    return -x;
  }
}

/// Wraps x from (-3 pi, 3 pi] into (-pi, pi] by one step of 2 pi (exact: 2 pi in T is twice
/// pi in T, so x = -pi maps to +pi exactly). Selects, not branches: T is a scalar or a lane
/// type (the batch kernels), and the step x - 2 pi is the same rounding on both.
template <class V>
EIGEN_ALWAYS_INLINE V wrap_angle_once(const V& x) noexcept {
  using S = lane_scalar_t<V>;
  const S p = pi<S>();
  const V two_pi = splat_as(x, 0.0) + S(2) * p;
  return x - (x > p ? two_pi : (x <= -p ? V(-two_pi) : splat_as(x, 0.0)));
}

/// Wraps any finite x into (-pi, pi] (x - 2 pi round(x / 2 pi), rounded in T).
template <class T>
T wrap_angle(const T& x) noexcept {
  using std::floor;
  const T p = pi<T>();
  if (x > -p && x <= p) return x;
  const T two_pi = T(2) * p;
  const T y = x - two_pi * floor(T((x + p) / two_pi));
  return wrap_angle_once(y);
}

/// The entries m[i][j] of the canonical rotation R_x(al) R_y(be) R_z(ga) (Tait-Bryan) or
/// R_x(al) R_y(be) R_x(ga) (Proper), from the sines and cosines of the three angles (the
/// third sine already signed by the sequence's parity): Euler::matrix and the batch kernels.
/// V is a scalar or a lane type.
template <bool Proper, class V>
EIGEN_ALWAYS_INLINE void euler_canonical_matrix(V sa, V ca, V sb, V cb, V sc, V cc,
                                                V (&m)[3][3]) noexcept {
  if constexpr (Proper) {
    m[0][0] = cb;
    m[0][1] = sb * sc;
    m[0][2] = sb * cc;
    m[1][0] = sa * sb;
    m[1][1] = ca * cc - sa * cb * sc;
    m[1][2] = -ca * sc - sa * cb * cc;
    m[2][0] = -ca * sb;
    m[2][1] = sa * cc + ca * cb * sc;
    m[2][2] = -sa * sc + ca * cb * cc;
  } else {
    const V sasb = sa * sb, casb = ca * sb;
    m[0][0] = cb * cc;
    m[0][1] = -cb * sc;
    m[0][2] = sb;
    m[1][0] = ca * sc + sasb * cc;
    m[1][1] = ca * cc - sasb * sc;
    m[1][2] = -sa * cb;
    m[2][0] = sa * sc - casb * cc;
    m[2][1] = sa * cc + casb * sc;
    m[2][2] = ca * cb;
  }
}

/// The canonical quaternion q_x(al) q_y(be) q_z(ga) (Tait-Bryan) or q_x(al) q_y(be) q_x(ga)
/// (Proper) as (v, w), from the sines and cosines of the half angles (the third sine signed
/// as for euler_canonical_matrix): the three half-angle quaternions multiplied with the zeros
/// folded. Euler::to_quaternion and the batch kernels; V is a scalar or a lane type.
template <bool Proper, class V>
EIGEN_ALWAYS_INLINE void euler_canonical_quaternion(V sa, V ca, V sb, V cb, V sc, V cc, V (&v)[3],
                                                    V& w) noexcept {
  if constexpr (Proper) {
    const V cs = ca * cc - sa * sc, sp = ca * sc + sa * cc;  // cos, sin of (al + ga)/2
    const V cd = ca * cc + sa * sc, sd = sa * cc - ca * sc;  // cos, sin of (al - ga)/2
    w = cb * cs;
    v[0] = cb * sp;
    v[1] = sb * cd;
    v[2] = sb * sd;
  } else {
    const V cacb = ca * cb, sasb = sa * sb, sacb = sa * cb, casb = ca * sb;
    w = cacb * cc - sasb * sc;
    v[0] = sacb * cc + casb * sc;
    v[1] = casb * cc - sacb * sc;
    v[2] = cacb * sc + sasb * cc;
  }
}

/// The atan2 arguments (y[r], x[r]) of the matrix method, from the entries m_ab of M = P^T R P
/// (R in the reference sequence's axes) and n = hypot(M01, M02) (Proper, |sin be|) or
/// hypot(M00, M01) (Tait-Bryan, |cos be|); sg = sign M00 (Proper) or sign M02 (Tait-Bryan),
/// +1 at +-0. Proper (x-y-x): be, ga and al + sg ga from (n, M00), (M01, M02) and
/// (M21 - sg M12, M11 + sg M22); Tait-Bryan (x-y-z): be, the reference third angle g = e ga and
/// g + sg al from (M02, n), (-M01, M00) and (M10 + sg M21, M11 - sg M20). The third pair has
/// size 1 + |cos be| (Proper) or 1 + |sin be| (Tait-Bryan) >= 1, so the angle that stays
/// determined at the lock never comes from a cancellation. Euler::from_matrix_unchecked and the
/// batch kernels; V is a scalar or a lane type.
template <bool Proper, class V>
EIGEN_ALWAYS_INLINE void euler_matrix_angle_args(V m00, V m01, V m02, V m10, V m11, V m12, V m20,
                                                 V m21, V m22, V n, V& sg, V (&y)[3],
                                                 V (&x)[3]) noexcept {
  const V zero = splat_as(n, 0.0), one = splat_as(n, 1.0), minus_one = splat_as(n, -1.0);
  if constexpr (Proper) {
    sg = m00 >= zero ? one : minus_one;
    y[0] = n, x[0] = m00;
    y[1] = m01, x[1] = m02;
    y[2] = m21 - sg * m12, x[2] = m11 + sg * m22;
  } else {
    sg = m02 >= zero ? one : minus_one;
    y[0] = m02, x[0] = n;
    y[1] = -m01, x[1] = m00;
    y[2] = m10 + sg * m21, x[2] = m11 - sg * m20;
  }
}

/// The angles (al, be, ga), wrapped, from a[r] = atan2(y[r], x[r]) of euler_matrix_angle_args
/// and its sg. `locked` (a bool or a lane mask: the returned be at the lock, see
/// Euler::lock_tolerance) applies the convention ga = 0, so that al carries the free sum or
/// difference.
template <bool Proper, int Parity, class V, class L>
EIGEN_ALWAYS_INLINE void euler_angles_from_matrix_atan2(const V (&a)[3], V sg, L locked, V& al,
                                                        V& be, V& ga) noexcept {
  const V zero = splat_as(sg, 0.0);
  be = a[0];
  if constexpr (Proper) {
    ga = locked ? zero : wrap_angle_once(a[1]);
    al = wrap_angle_once(V(a[2] - sg * ga));
  } else {
    const V g = locked ? zero : a[1];
    al = wrap_angle_once(V(sg * (a[2] - g)));
    ga = locked ? zero : wrap_angle_once(signed_by<Parity>(g));
  }
}

/// The quaternion (w, vi, vj, vk) (its components on the sequence's axes i, j, k) as the
/// reference x-y-x quaternion (qw, qx, qy, qz) = (cos(be'/2) (cos h, sin h), sin(be'/2)
/// (cos d, sin d)) with h = (al + ga')/2, d = (al - ga')/2: for Proper the components
/// permuted (vk signed by the parity), for Tait-Bryan also multiplied by the quarter turn
/// q_y(pi/2) (times sqrt 2), where be' = be + pi/2 and ga' = -e ga. The sums and differences
/// are exact where they cancel (Sterbenz). Euler::from_quaternion and the batch kernels.
template <bool Proper, int Parity, class V>
EIGEN_ALWAYS_INLINE void euler_reference_quaternion(V w, V vi, V vj, V vk, V& qw, V& qx, V& qy,
                                                    V& qz) noexcept {
  const V v2 = signed_by<Parity>(vk);
  if constexpr (Proper) {
    qw = w, qx = vi, qy = vj, qz = v2;
  } else {
    qw = w - vj, qx = vi - v2, qy = vj + w, qz = v2 + vi;
  }
}

/// The atan2 arguments (y[r], x[r]) of the three angles of the quaternion method, from the
/// components (w, vi, vj, vk) of q on the sequence's axes, the reference quaternion (qw, qx,
/// qy, qz) of euler_reference_quaternion and n_wx = hypot(qw, qx), n_yz = hypot(qy, qz);
/// euler_angles_from_atan2 turns their atan2 into (al, be, ga).
/// - Middle: Proper be / 2 = atan2(n_yz, n_wx); Tait-Bryan be = atan2(2 (w vj + vi v2),
///   n_wx n_yz) (v2 = e vk), the sine and cosine of be times |q|^2 directly rather than
///   2 atan2(n_yz, n_wx) - pi/2, which cancels for small be: a small be keeps its relative
///   precision.
/// - First and reference third angle: h + d and h - d (h = atan2(qx, qw), d = atan2(qz, qy))
///   as one atan2 each, of the products (qw + i qx)(qy +- i qz): cosines qw qy -+ qx qz and
///   sines qx qy +- qw qz. For Tait-Bryan the sines also equal 2 (w vi - vj v2) and
///   2 (vi vj - w v2), which do not cancel for small angles (where the products do) but do
///   near the lock (where the products do not): each sine takes the form whose terms are
///   smaller, so small outer angles keep their relative precision too.
/// Euler::from_quaternion and the batch kernels; V is a scalar or a lane type.
template <bool Proper, int Parity, class V>
EIGEN_ALWAYS_INLINE void euler_quaternion_angle_args(V w, V vi, V vj, V vk, V qw, V qx, V qy, V qz,
                                                     V n_wx, V n_yz, V (&y)[3],
                                                     V (&x)[3]) noexcept {
  using S = lane_scalar_t<V>;
  const V xy = qx * qy, wz = qw * qz;
  y[1] = xy + wz;
  y[2] = xy - wz;
  x[1] = qw * qy - qx * qz;
  x[2] = qw * qy + qx * qz;
  if constexpr (Proper) {
    y[0] = n_yz;
    x[0] = n_wx;
  } else {
    // Both forms computed, one selected: the choice depends on the data (unpredictable), so
    // it is lane_select (no branch on scalars) over values that are there anyway.
    const V v2 = signed_by<Parity>(vk);
    const V wv0 = w * vi, v1v2 = vj * v2, v0v1 = vi * vj, wv2 = w * v2;
    const V m = lane_abs(xy) + lane_abs(wz);
    y[0] = S(2) * (w * vj + vi * v2);
    x[0] = n_wx * n_yz;
    const V alt1 = S(2) * (wv0 - v1v2), alt2 = S(2) * (v0v1 - wv2);
    y[1] = lane_select(S(2) * (lane_abs(wv0) + lane_abs(v1v2)) < m, alt1, y[1]);
    y[2] = lane_select(S(2) * (lane_abs(v0v1) + lane_abs(wv2)) < m, alt2, y[2]);
  }
}

/// The angles (al, be, ga) from a[r] = atan2(y[r], x[r]) of euler_quaternion_angle_args: not
/// wrapped, and without the gimbal-lock convention (the callers apply both).
template <bool Proper, int Parity, class V>
EIGEN_ALWAYS_INLINE void euler_angles_from_atan2(const V (&a)[3], V& al, V& be, V& ga) noexcept {
  using S = lane_scalar_t<V>;
  al = a[1];
  if constexpr (Proper) {
    be = S(2) * a[0];
    ga = a[2];
  } else {
    be = a[0];
    ga = signed_by<-Parity>(a[2]);
  }
}

}  // namespace rigid::detail
