// rigid — internal: the rotation-matrix formulas shared by the scalar API (SO3, SE3, Euler)
// and the batch tiers: the rotation test, quaternion -> matrix, Shepperd's pivot, and the
// Jacobian form of SO3. Each is written once over its lane type T (a scalar or a SIMD type).
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "rigid/common.hpp"

namespace rigid::detail {

/// e^2 = (|r0|^2 - 1)^2 + (|r1|^2 - 1)^2 + 2 (r0.r1)^2 + |r2 - r0 x r1|^2 for the columns
/// r0, r1, r2 of R, given as its 9 entries in column-major order; the one formula of every
/// rotation-matrix test (scalar factories and batch kernels alike, so they accept the same
/// matrices). T is a scalar or a SIMD vector of lanes (then `one`, `two` the broadcast
/// constants). Written on scalars: built from Eigen's Vector3 operations, GCC stores the
/// cross product as two scalars and reloads it as one vector, a failed store forwarding.
template <class T>
EIGEN_ALWAYS_INLINE T rotation_error2(const T* m, T one = T(1), T two = T(2)) noexcept {
  const T d00 = ((m[0] * m[0] + m[1] * m[1]) + m[2] * m[2]) - one;
  const T d11 = ((m[3] * m[3] + m[4] * m[4]) + m[5] * m[5]) - one;
  const T d01 = (m[0] * m[3] + m[1] * m[4]) + m[2] * m[5];
  const T e0 = m[6] - (m[1] * m[5] - m[2] * m[4]);
  const T e1 = m[7] - (m[2] * m[3] - m[0] * m[5]);
  const T e2 = m[8] - (m[0] * m[4] - m[1] * m[3]);
  return d00 * d00 + d11 * d11 + two * d01 * d01 + ((e0 * e0 + e1 * e1) + e2 * e2);
}

/// R(q) for q = (x, y, z, w), written to e as its 9 entries in column-major order: the one
/// formula of SO3::matrix and of the batch kernels. T is a scalar or a SIMD vector of lanes
/// (then `one`, `two` the broadcast constants), by reference as the formulas of
/// detail/formulas/quaternion.hpp.
template <class T>
EIGEN_ALWAYS_INLINE void quat_to_matrix_entries(const T& x, const T& y, const T& z, const T& w,
                                                T* e, const T& one = T(1),
                                                const T& two = T(2)) noexcept {
  const T tx = two * x, ty = two * y, tz = two * z;
  const T twx = tx * w, twy = ty * w, twz = tz * w;
  const T txx = tx * x, txy = ty * x, txz = tz * x;
  const T tyy = ty * y, tyz = tz * y, tzz = tz * z;
  e[0] = one - (tyy + tzz);
  e[1] = txy + twz;
  e[2] = txz - twy;
  e[3] = txy - twz;
  e[4] = one - (txx + tzz);
  e[5] = tyz + twx;
  e[6] = txz + twy;
  e[7] = tyz - twx;
  e[8] = one - (txx + tyy);
}

/// The compares, masks and select of shepperd_row on scalars of any type (bool masks, which
/// the compiler may turn into branches); AvxRegs (detail/arch/avx.hpp) has the same members
/// on SIMD lanes.
template <class T>
struct BoolMasks {
  static bool gt(T a, T b) noexcept { return a > b; }
  static bool ge(T a, T b) noexcept { return a >= b; }
  static bool mask_and(bool a, bool b) noexcept { return a && b; }
  static bool mask_or(bool a, bool b) noexcept { return a || b; }
  static bool mask_andnot(bool a, bool b) noexcept { return !a && b; }
  static T select(bool m, T a, T b) noexcept { return m ? a : b; }
};

/// The members of BoolMasks on float or double without branches: a mask is an unsigned
/// integer of the scalar's width, all ones or zero, combined by bitwise operations (no
/// short circuit) and applied to the scalars' bits. Shepperd's pivot depends on the matrix,
/// so on a stream of matrices a branch on it mispredicts often; these do not branch.
template <class T>
struct BitMasks {
  static_assert(std::is_floating_point_v<T> && (sizeof(T) == 4 || sizeof(T) == 8),
                "BitMasks is for float and double");
  /// The unsigned integer of T's width that holds a mask.
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  static U gt(T a, T b) noexcept { return U(0) - static_cast<U>(a > b); }
  static U ge(T a, T b) noexcept { return U(0) - static_cast<U>(a >= b); }
  static U mask_and(U a, U b) noexcept { return a & b; }
  static U mask_or(U a, U b) noexcept { return a | b; }
  static U mask_andnot(U a, U b) noexcept { return ~a & b; }
  static T select(U m, T a, T b) noexcept {
    U ua, ub;
    std::memcpy(&ua, &a, sizeof(T));
    std::memcpy(&ub, &b, sizeof(T));
    const U r = (ua & m) | (ub & ~m);
    T out;
    std::memcpy(&out, &r, sizeof(T));
    return out;
  }
};

/// The masks of shepperd_row on a scalar T: BitMasks for float and double, BoolMasks for
/// any other scalar (long double, autodiff scalars).
template <class T>
using ScalarMasks = std::conditional_t<std::is_same_v<T, double> || std::is_same_v<T, float>,
                                       BitMasks<T>, BoolMasks<T>>;

/// Shepperd's largest pivot for R given as its 9 entries m in column-major order, the one
/// formula of SO3::from_matrix (SO3::shepperd) and of the batch kernels (SoA lanes and AVX
/// registers). With d_w = 1 + tr R and d_x = 1 + R00 - R11 - R22 (d_y, d_z alike), 4 q_p q
/// is, for the pivot p:
/// w -> (A, B, C, d_w), x -> (d_x, D, E, A), y -> (D, d_y, F, B), z -> (E, F, d_z, C), where
/// A, B, C = R21 - R12, R02 - R20, R10 - R01 and D, E, F = R01 + R10, R02 + R20, R12 + R21.
/// The largest d (>= 1, as the four sum to 4; ties to w, then x, y) is the pivot, so no
/// component comes from cancellation; the row is returned unnormalised in (x, y, z, w).
/// Selects instead of branches: the pivot is unpredictable (on SIMD lanes they stay selects;
/// on float and double scalars ScalarMasks is BitMasks, bitwise and branch-free). M supplies
/// the compares (ordered: false on NaN), masks and select over T (ScalarMasks, or AvxRegs).
template <class M, class T>
EIGEN_ALWAYS_INLINE void shepperd_row(const T* m, T one, T& x, T& y, T& z, T& w) noexcept {
  const T dw = one + m[0] + m[4] + m[8];
  const T dx = one + m[0] - m[4] - m[8];
  const T dy = one - m[0] + m[4] - m[8];
  const T dz = one - m[0] - m[4] + m[8];
  const T a = m[5] - m[7], b = m[6] - m[2], c = m[1] - m[3];
  const T d = m[3] + m[1], e = m[6] + m[2], f = m[7] + m[5];
  const auto px = M::mask_and(M::gt(dx, dw), M::mask_and(M::ge(dx, dy), M::ge(dx, dz)));
  const auto py = M::mask_andnot(px, M::mask_and(M::gt(dy, dw), M::ge(dy, dz)));
  const auto pz = M::mask_andnot(M::mask_or(px, py), M::gt(dz, dw));
  auto sel = [&](T vx, T vy, T vz, T vw) {
    return M::select(px, vx, M::select(py, vy, M::select(pz, vz, vw)));
  };
  x = sel(dx, d, e, a);
  y = sel(d, dy, f, b);
  z = sel(e, f, dz, c);
  w = sel(a, b, c, dw);
}

/// o = R p + t for the affine map [R t] given row by row as m (12 entries): one pose applied
/// to many points once it is a matrix (9 multiply-adds a point), as SE3::transform_points and
/// every batch tier of batch::transform(pose, points). M is the entries' type (a scalar, or
/// the lane type V for registers of broadcast entries), V a scalar or a lane type.
template <class M, class V>
EIGEN_ALWAYS_INLINE void affine_apply(const M (&m)[12], const V& px, const V& py, const V& pz,
                                      V& o0, V& o1, V& o2) noexcept {
  // The point read into locals first: o may be p (in place). By reference, as the formulas of
  // detail/formulas/quaternion.hpp.
  const V x = px, y = py, z = pz;
  o0 = m[0] * x + m[1] * y + m[2] * z + m[3];
  o1 = m[4] * x + m[5] * y + m[6] * z + m[7];
  o2 = m[8] * x + m[9] * y + m[10] * z + m[11];
}

/// d I + m u u^T + a hat(v) for v = (x, y, z), u u^T = v v^T r with r = 1/|v|^2 (0 for
/// v = 0). The SO3 Jacobians I + alpha hat(w) + beta hat(w)^2 take this form through
/// hat(w)^2 = t^2 (u u^T - I): d = 1 - beta t^2, m = beta t^2, e.g. J_r(w) for exp.
/// 21 operations. (log writes its J_r^-1 in another form, see SO3Base::log.)
template <class T>
Matrix3<T> so3_jacobian(T x, T y, T z, T r, T d, T m, T a) noexcept {
  const T mr = m * r;
  const T mx = mr * x, my = mr * y, mz = mr * z;
  const T mxy = mx * y, mxz = mx * z, myz = my * z;
  const T ax = a * x, ay = a * y, az = a * z;
  Matrix3<T> j;
  j << d + mx * x, mxy - az, mxz + ay,  //
      mxy + az, d + my * y, myz - ax,   //
      mxz - ay, myz + ax, d + mz * z;
  return j;
}

}  // namespace rigid::detail
