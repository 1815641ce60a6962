// rigid::batch — the SE2 kernels: exp, log, compose and transform, over 4xN arrays of planar
// poses (cos t, sin t, x, y) and 3xN twists (vx, vy, w) (see rigid/batch.hpp).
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
#include "rigid/se2.hpp"

namespace rigid::batch {

/// A std::vector<SE2<T>> as the 4xN array of its poses (cos t, sin t, x, y), without a copy.
template <class T>
Eigen::Map<Eigen::Matrix<T, 4, Eigen::Dynamic>> as_matrix(std::vector<SE2<T>>& v) noexcept {
  static_assert(sizeof(SE2<T>) == 4 * sizeof(T), "SE2<T> must be exactly its 4 scalars");
  return {v.empty() ? nullptr : v.front().data(), 4, static_cast<Eigen::Index>(v.size())};
}
/// A const std::vector<SE2<T>> as a read-only 4xN array.
template <class T>
Eigen::Map<const Eigen::Matrix<T, 4, Eigen::Dynamic>> as_matrix(
    const std::vector<SE2<T>>& v) noexcept {
  static_assert(sizeof(SE2<T>) == 4 * sizeof(T), "SE2<T> must be exactly its 4 scalars");
  return {v.empty() ? nullptr : v.front().data(), 4, static_cast<Eigen::Index>(v.size())};
}

/// Exponential of each twist (3xN (vx, vy, w) -> 4xN poses (exp(w), V(w) v)), as SE2::exp:
/// detail::se2_exp_coefficients with the sine and cosine polynomial of detail/simd/trig.hpp
/// (< 1 ulp; angles beyond 1e5 rad by the scalar path). Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_se2<G>, int> = 0>
void exp(In<scalar_t<G>, traits<G>::dof> tangents, Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  detail::check_cols("exp", tangents.cols(), out.cols());
  detail::map1<3, 4>(
      tangents.data(), tangents.outerStride(), out.data(), out.outerStride(), tangents.cols(),
      [&](const detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT xi,
          detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT p, int m, Eigen::Index) {
        detail::for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {
          using V = decltype(lanes);
          const V v1 = detail::ld<V>(xi[0], j), v2 = detail::ld<V>(xi[1], j),
                  w = detail::ld<V>(xi[2], j);
          decltype(detail::widen(lanes)) sd, cd;
          detail::poly_sincos(detail::widen(w), sd, cd);
          const V c = detail::narrow<V>(cd), s = detail::narrow<V>(sd);
          V a, b;
          detail::se2_exp_coefficients(w, c, s, a, b);
          detail::st(p[0], j, c);
          detail::st(p[1], j, s);
          detail::st(p[2], j, V(a * v1 - b * v2));
          detail::st(p[3], j, V(b * v1 + a * v2));
        });
        for (int j = 0; j < m; ++j)
          if (!(std::abs(xi[2][j]) < T(1e5)))  // the polynomial's domain; NaN to the scalar
            detail::set_lane(p, j, SE2<T>::exp(detail::lane(xi, j)).coeffs());
      });
}

/// Logarithm of each pose (4xN -> 3xN twists (v, w), w = atan2(s, c) in (-pi, pi]), as
/// SE2::log: detail::se2_log_coefficient with the atan2 polynomial of detail/simd/trig.hpp
/// (< 1.5 ulp). Precondition: unit complex numbers (as the scalar log). Throws only on a size
/// mismatch.
template <class G, std::enable_if_t<detail::is_se2<G>, int> = 0>
void log(In<scalar_t<G>, traits<G>::params> elements, Out<scalar_t<G>, traits<G>::dof> out) {
  using T = scalar_t<G>;
  detail::check_cols("log", elements.cols(), out.cols());
  detail::map1<4, 3>(
      elements.data(), elements.outerStride(), out.data(), out.outerStride(), elements.cols(),
      [&](const detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT p,
          detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT xi, int, Eigen::Index) {
        detail::for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {
          using V = decltype(lanes);
          const V c = detail::ld<V>(p[0], j), s = detail::ld<V>(p[1], j);
          const V x = detail::ld<V>(p[2], j), y = detail::ld<V>(p[3], j);
          const V w = detail::so2_angle(c, s, [](V sy, V sx) {
            return detail::narrow<V>(detail::poly_atan2(detail::widen(sy), detail::widen(sx)));
          });
          const V alpha = detail::se2_log_coefficient(w, c, s);
          const V h = w / T(2);
          detail::st(xi[0], j, V(alpha * x + h * y));
          detail::st(xi[1], j, V(alpha * y - h * x));
          detail::st(xi[2], j, w);
        });
      });
}

/// Element-wise composition out_i = a_i * b_i (apply b_i first) of 4xN poses, as SE2's
/// operator* (the rotations as SO2's, the translation R_a t_b + t_a). out may be a or b (in
/// place). Throws only on a size mismatch. The plain column loop where
/// RIGID_DETAIL_COLUMN_LOOP, and for doubles everywhere (se2_plain_loop); else staged.
template <class G, std::enable_if_t<detail::is_se2<G>, int> = 0>
void compose(In<scalar_t<G>, traits<G>::params> a, In<scalar_t<G>, traits<G>::params> b,
             Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  detail::check_cols("compose", a.cols(), b.cols());
  detail::check_cols("compose", a.cols(), out.cols());
  if constexpr (detail::se2_plain_loop<T>) {
    detail::columns2<4, 4, 4>(a.data(), a.outerStride(), b.data(), b.outerStride(), out.data(),
                              out.outerStride(), a.cols(),
                              [](const T* x, const T* y, T* r) RIGID_DETAIL_LANES_INLINE {
                                // The translation first: it reads the rotation of x, which the
                                // product overwrites when r is x.
                                detail::so2_apply(x[0], x[1], y[2], y[3], x[2], x[3], r[2], r[3]);
                                detail::so2_product(x[0], x[1], y[0], y[1], r[0], r[1]);
                              });
  } else {
    using detail::kBlock;
    detail::map2<4, 4, 4>(a.data(), a.outerStride(), b.data(), b.outerStride(), out.data(),
                          out.outerStride(), a.cols(),
                          [&](const detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT x,
                              const detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT y,
                              detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
                            for (int j = 0; j < kBlock; ++j) {
                              detail::so2_product(x[0][j], x[1][j], y[0][j], y[1][j], o[0][j],
                                                  o[1][j]);
                              detail::so2_apply(x[0][j], x[1][j], y[2][j], y[3][j], x[2][j],
                                                x[3][j], o[2][j], o[3][j]);
                            }
                          });
  }
}

/// Transforms the points in the columns of a 2xN array by one pose: out_i = R p_i + t, as
/// SE2's operator* on points (a 2D scan into the world frame). out may be p (in place).
/// Throws only on a size mismatch. As compose: the plain column loop or staged.
template <class G, std::enable_if_t<detail::is_se2<G>, int> = 0>
void transform(const G& pose, In<scalar_t<G>, 2> p, Out<scalar_t<G>, 2> out) {
  using T = scalar_t<G>;
  detail::check_cols("transform", p.cols(), out.cols());
  const T* d = pose.data();
  const T c = d[0], s = d[1], tx = d[2], ty = d[3];
  if constexpr (detail::se2_plain_loop<T>) {
    detail::columns1<2, 2>(p.data(), p.outerStride(), out.data(), out.outerStride(), p.cols(),
                           [=](const T* x, T* o) RIGID_DETAIL_LANES_INLINE {
                             detail::so2_apply(c, s, x[0], x[1], tx, ty, o[0], o[1]);
                           });
  } else {
    using detail::kBlock;
    detail::map1<2, 2>(p.data(), p.outerStride(), out.data(), out.outerStride(), p.cols(),
                       [&](const detail::Lanes<T, 2>& RIGID_DETAIL_RESTRICT x,
                           detail::Lanes<T, 2>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
                         for (int j = 0; j < kBlock; ++j)
                           detail::so2_apply(c, s, x[0][j], x[1][j], tx, ty, o[0][j], o[1][j]);
                       });
  }
}

}  // namespace rigid::batch
