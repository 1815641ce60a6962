// rigid — internal: the quaternion formulas shared by the scalar API (SO3, SE3) and every
// batch tier (staged lanes, AVX registers). Each is a template over its lane type T (a
// scalar, an autodiff scalar, or a SIMD lane type of detail/simd/lanes.hpp).
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include "rigid/detail/math.hpp"
#include "rigid/detail/simd/lanes.hpp"

namespace rigid::detail {

// The lane-generic formulas take their inputs by const reference and give their results
// through reference arguments: under dispatch they run on 256-bit registers in builds without
// AVX, where a vector passed or returned by value would have another calling convention (GCC
// flags each such function, -Wpsabi). Each reads its inputs into locals before it writes an
// output, so that an output may be an input (in place).

/// R(q) p for the unit quaternion q = (x, y, z, w): t = 2 v x p, then p + w t + v x t (15
/// multiplications), the rotation of SO3's operator* and of every batch tier. T is a scalar
/// or a lane type.
template <class T>
EIGEN_ALWAYS_INLINE void quat_rotate(const T& qx, const T& qy, const T& qz, const T& qw,
                                     const T& px, const T& py, const T& pz, T& o0, T& o1,
                                     T& o2) noexcept {
  const T x = qx, y = qy, z = qz, w = qw, p0 = px, p1 = py, p2 = pz;
  T two;
  splat_to(two, 2.0);
  const T tx = two * (y * p2 - z * p1);
  const T ty = two * (z * p0 - x * p2);
  const T tz = two * (x * p1 - y * p0);
  o0 = p0 + w * tx + (y * tz - z * ty);
  o1 = p1 + w * ty + (z * tx - x * tz);
  o2 = p2 + w * tz + (x * ty - y * tx);
}

/// R(q) p + o for the unit quaternion q = (x, y, z, w) (the action of a pose on a point, o its
/// translation): p + 2 (w c + v x c) + o with c = v x p, as SE3's operator* and every batch
/// tier compute it. T is a scalar or a lane type.
template <class T>
EIGEN_ALWAYS_INLINE void pose_apply(const T& qx, const T& qy, const T& qz, const T& qw, const T& p0,
                                    const T& p1, const T& p2, const T& o0, const T& o1, const T& o2,
                                    T& r0, T& r1, T& r2) noexcept {
  const T x = qx, y = qy, z = qz, w = qw, px = p0, py = p1, pz = p2, ox = o0, oy = o1, oz = o2;
  const T cx = y * pz - z * py, cy = z * px - x * pz, cz = x * py - y * px;
  const T ex = w * cx + (y * cz - z * cy);
  const T ey = w * cy + (z * cx - x * cz);
  const T ez = w * cz + (x * cy - y * cx);
  T two;
  splat_to(two, 2.0);
  r0 = px + two * ex + ox;
  r1 = py + two * ey + oy;
  r2 = pz + two * ez + oz;
}

/// The Hamilton product o = a b of (x, y, z, w) quaternions, followed by one Newton step
/// towards unit norm (unit_norm_correction of the squared norm summed as a tree): the product
/// of SO3's and SE3's operator* and of every batch tier. T is a scalar or a lane type. The
/// inputs are references: GCC 12 then vectorises a caller's loop over stored rotations
/// across products, as for the product written out on the stored coefficients (with the
/// inputs taken by value it packs two products per register with lane-crossing permutes).
template <class T>
EIGEN_ALWAYS_INLINE void quat_product(const T& ax, const T& ay, const T& az, const T& aw,
                                      const T& bx, const T& by, const T& bz, const T& bw, T& ox,
                                      T& oy, T& oz, T& ow) noexcept {
  const T x = aw * bx + ax * bw + ay * bz - az * by;
  const T y = aw * by - ax * bz + ay * bw + az * bx;
  const T z = aw * bz + ax * by - ay * bx + az * bw;
  const T w = aw * bw - ax * bx - ay * by - az * bz;
  T k;
  unit_norm_correction<T>((x * x + y * y) + (z * z + w * w), k);
  ox = x * k;
  oy = y * k;
  oz = z * k;
  ow = w * k;
}

/// +1 or -1: the sign that makes the quaternion (x, y, z, w) canonical (w >= 0). At w = 0 (a
/// half turn, where q and -q are both canonical) the first non-zero of x, y, z is made
/// positive, so that log and axis_angle depend on the rotation only, not on its storage.
/// Selects on values: T is a scalar (SO3::log) or a lane type (the batch log). For a
/// floating-point scalar the sign of w is taken by copysign, not by a branch: the sign of a
/// stored w is random (q and -q are one rotation), so a branch on it mispredicts about half
/// the time in a loop over stored rotations. The one branch left, on w = 0, is taken only at
/// an exact half turn and so predicts well.
template <class T>
EIGEN_ALWAYS_INLINE T canonical_sign(T x, T y, T z, T w) noexcept {
  const T zero = splat_as(x, 0.0), one = splat_as(x, 1.0), minus_one = splat_as(x, -1.0);
  if constexpr (std::is_floating_point_v<T>) {
    using std::copysign;
    if (w != zero) return copysign(one, w);
    const T first = x != zero ? x : (y != zero ? y : z);
    return first < zero ? minus_one : one;
  } else {
    const T first = x != zero ? x : (y != zero ? y : z);
    const T s0 = first < zero ? minus_one : one;
    return w > zero ? one : (w < zero ? minus_one : s0);
  }
}

}  // namespace rigid::detail
