// rigid — internal: the Euler-angle helpers of the batch kernels on staged lanes.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include "rigid/detail/batch/driver.hpp"
#include "rigid/detail/formulas/euler.hpp"
#include "rigid/detail/simd/lanes.hpp"
#include "rigid/detail/simd/trig.hpp"

namespace rigid::detail {

template <class E>
using EulerAxesOf = EulerAxes<E::axis0, E::axis1, E::axis2>;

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
/// poly_sincos in double, the third sine signed by the sequence's parity.
template <class E, class V, class T>
EIGEN_ALWAYS_INLINE void euler_sin_cos_lanes(const Lanes<T, 3>& e, int j, T f, V& sa, V& ca, V& sb,
                                             V& cb, V& sc, V& cc) noexcept {
  decltype(widen(V{})) sd[3], cd[3];
  for (int a = 0; a < 3; ++a) poly_sincos(widen(V(f * ld<V>(e[a], j))), sd[a], cd[a]);
  sa = narrow<V>(sd[0]), ca = narrow<V>(cd[0]), sb = narrow<V>(sd[1]), cb = narrow<V>(cd[1]);
  cc = narrow<V>(cd[2]);
  sc = signed_by<EulerAxesOf<E>::third_sign>(narrow<V>(sd[2]));
}

}  // namespace rigid::detail
