// rigid::batch — the SO2 kernels: exp, log, compose and rotate, over 2xN arrays of unit
// complex numbers (cos t, sin t) and 1xN arrays of angles (see rigid/batch.hpp).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <vector>

#include "rigid/batch/common.hpp"
#include "rigid/common.hpp"
#include "rigid/detail/batch/driver.hpp"
#include "rigid/detail/formulas/planar.hpp"
#include "rigid/detail/simd/lanes.hpp"
#include "rigid/detail/simd/trig.hpp"
#include "rigid/detail/traits.hpp"
#include "rigid/so2.hpp"

namespace rigid::batch {

/// A std::vector<SO2<T>> as the 2xN array of its unit complex numbers (cos t, sin t), without
/// a copy.
template <class T>
Eigen::Map<Eigen::Matrix<T, 2, Eigen::Dynamic>> as_matrix(std::vector<SO2<T>>& v) noexcept {
  static_assert(sizeof(SO2<T>) == 2 * sizeof(T), "SO2<T> must be exactly its 2 scalars");
  return {v.empty() ? nullptr : v.front().data(), 2, static_cast<Eigen::Index>(v.size())};
}
/// A const std::vector<SO2<T>> as a read-only 2xN array.
template <class T>
Eigen::Map<const Eigen::Matrix<T, 2, Eigen::Dynamic>> as_matrix(
    const std::vector<SO2<T>>& v) noexcept {
  static_assert(sizeof(SO2<T>) == 2 * sizeof(T), "SO2<T> must be exactly its 2 scalars");
  return {v.empty() ? nullptr : v.front().data(), 2, static_cast<Eigen::Index>(v.size())};
}

/// Exponential of each angle (1xN radians -> 2xN (cos t, sin t)), as SO2::exp, by the sine
/// and cosine polynomial of detail/simd/trig.hpp (< 1 ulp; angles beyond 1e5 rad by libm, as
/// the scalar). Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_so2<G>, int> = 0>
void exp(In<scalar_t<G>, traits<G>::dof> tangents, Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  detail::check_cols("exp", tangents.cols(), out.cols());
  // A 1xN array is a row vector: its columns are innerStride() apart.
  detail::map1<1, 2>(
      tangents.data(), tangents.innerStride(), out.data(), out.outerStride(), tangents.cols(),
      [&](const detail::Lanes<T, 1>& RIGID_DETAIL_RESTRICT t,
          detail::Lanes<T, 2>& RIGID_DETAIL_RESTRICT z, int m, Eigen::Index) {
        detail::for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {
          using V = decltype(lanes);
          decltype(detail::widen(lanes)) sd, cd;
          detail::poly_sincos(detail::widen(detail::ld<V>(t[0], j)), sd, cd);
          detail::st(z[0], j, detail::narrow<V>(cd));
          detail::st(z[1], j, detail::narrow<V>(sd));
        });
        for (int j = 0; j < m; ++j)
          if (!(std::abs(t[0][j]) < T(1e5)))  // the polynomial's domain; NaN to the scalar
            detail::set_lane(z, j, SO2<T>::exp(t[0][j]).coeffs());
      });
}

/// Logarithm of each rotation (2xN unit complex numbers -> 1xN angles atan2(s, c) in
/// (-pi, pi], the half turn +pi as SO2::log), by the atan2 polynomial of detail/simd/trig.hpp
/// (< 1.5 ulp). Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_so2<G>, int> = 0>
void log(In<scalar_t<G>, traits<G>::params> elements, Out<scalar_t<G>, traits<G>::dof> out) {
  using T = scalar_t<G>;
  detail::check_cols("log", elements.cols(), out.cols());
  detail::map1<2, 1>(
      elements.data(), elements.outerStride(), out.data(), out.innerStride(), elements.cols(),
      [&](const detail::Lanes<T, 2>& RIGID_DETAIL_RESTRICT z,
          detail::Lanes<T, 1>& RIGID_DETAIL_RESTRICT t, int, Eigen::Index) {
        detail::for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {
          using V = decltype(lanes);
          const V c = detail::ld<V>(z[0], j), s = detail::ld<V>(z[1], j);
          detail::st(
              t[0], j, detail::so2_angle(c, s, [](V y, V x) {
                return detail::narrow<V>(detail::poly_atan2(detail::widen(y), detail::widen(x)));
              }));
        });
      });
}

/// Element-wise composition out_i = a_i * b_i of 2xN rotations, as SO2's operator* (the
/// complex product with its norm step). out may be a or b (in place). Throws only on a size
/// mismatch.
template <class G, std::enable_if_t<detail::is_so2<G>, int> = 0>
void compose(In<scalar_t<G>, traits<G>::params> a, In<scalar_t<G>, traits<G>::params> b,
             Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  using detail::kBlock;
  detail::check_cols("compose", a.cols(), b.cols());
  detail::check_cols("compose", a.cols(), out.cols());
  detail::map2<2, 2, 2>(
      a.data(), a.outerStride(), b.data(), b.outerStride(), out.data(), out.outerStride(), a.cols(),
      [&](const detail::Lanes<T, 2>& RIGID_DETAIL_RESTRICT x,
          const detail::Lanes<T, 2>& RIGID_DETAIL_RESTRICT y,
          detail::Lanes<T, 2>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
        for (int j = 0; j < kBlock; ++j)
          detail::so2_product(x[0][j], x[1][j], y[0][j], y[1][j], o[0][j], o[1][j]);
      });
}

/// Rotates the points (or vectors) in the columns of a 2xN array by one rotation:
/// out_i = R p_i, as SO2's operator*. out may be p (in place). Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_so2<G>, int> = 0>
void transform(const G& r, In<scalar_t<G>, 2> p, Out<scalar_t<G>, 2> out) {
  using T = scalar_t<G>;
  using detail::kBlock;
  detail::check_cols("transform", p.cols(), out.cols());
  const T c = r.coeffs()[0], s = r.coeffs()[1];
  detail::map1<2, 2>(p.data(), p.outerStride(), out.data(), out.outerStride(), p.cols(),
                     [&](const detail::Lanes<T, 2>& RIGID_DETAIL_RESTRICT x,
                         detail::Lanes<T, 2>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
                       for (int j = 0; j < kBlock; ++j)
                         detail::so2_apply(c, s, x[0][j], x[1][j], T(0), T(0), o[0][j], o[1][j]);
                     });
}

}  // namespace rigid::batch
