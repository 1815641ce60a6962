/// @file
/// rigid::batch — the SE3 kernels: exp, log, compose and transform, over 7xN arrays of poses
/// (see rigid/batch.hpp).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "rigid/batch/common.hpp"
#include "rigid/common.hpp"
#include "rigid/detail/arch/avx.hpp"
#include "rigid/detail/batch/driver.hpp"
#include "rigid/detail/batch/log.hpp"
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/math.hpp"
#include "rigid/detail/simd/lanes.hpp"
#include "rigid/detail/simd/trig.hpp"
#include "rigid/detail/traits.hpp"
#include "rigid/se3.hpp"

namespace rigid::batch {

/// @addtogroup batch
/// @{

/// A std::vector<SE3<T>> as the 7xN array of its poses (qx, qy, qz, qw, tx, ty, tz), outer
/// stride 8 (an SE3 stores one padding scalar), without a copy.
template <class T>
Eigen::Map<Eigen::Matrix<T, 7, Eigen::Dynamic>, Eigen::Unaligned, Eigen::OuterStride<8>> as_matrix(
    std::vector<SE3<T>>& v) noexcept {
  static_assert(sizeof(SE3<T>) == 8 * sizeof(T), "SE3<T> must be exactly its 8 scalars");
  return {v.empty() ? nullptr : v.front().data(), 7, static_cast<Eigen::Index>(v.size())};
}
/// A const std::vector<SE3<T>> as a read-only 7xN array (outer stride 8).
template <class T>
Eigen::Map<const Eigen::Matrix<T, 7, Eigen::Dynamic>, Eigen::Unaligned, Eigen::OuterStride<8>>
as_matrix(const std::vector<SE3<T>>& v) noexcept {
  static_assert(sizeof(SE3<T>) == 8 * sizeof(T), "SE3<T> must be exactly its 8 scalars");
  return {v.empty() ? nullptr : v.front().data(), 7, static_cast<Eigen::Index>(v.size())};
}

/// Exponential of each twist (6xN (v, w) -> 7xN poses (exp(w), J_l(w) v)), as SE3::exp.
/// Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_se3<G>, int> = 0>
void exp(In<scalar_t<G>, traits<G>::dof> tangents, Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  using detail::kBlock;
  detail::check_cols("exp", tangents.cols(), out.cols());
  detail::map1<6, 7>(
      tangents.data(), tangents.outerStride(), out.data(), out.outerStride(), tangents.cols(),
      [&](const detail::Lanes<T, 6>& RIGID_DETAIL_RESTRICT xi,
          detail::Lanes<T, 7>& RIGID_DETAIL_RESTRICT p, int m, Eigen::Index) {
        alignas(64) T t2a[kBlock], ta[kBlock];
        for (int j = 0; j < kBlock; ++j) {
          const T w0 = xi[3][j], w1 = xi[4][j], w2 = xi[5][j];
          t2a[j] = (w0 * w0 + w1 * w1) + w2 * w2;
        }
        detail::sqrt_lanes(t2a, ta);
        detail::for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {
          using V = decltype(lanes);
          const V v0 = detail::ld<V>(xi[0], j), v1 = detail::ld<V>(xi[1], j),
                  v2 = detail::ld<V>(xi[2], j);
          const V w0 = detail::ld<V>(xi[3], j), w1 = detail::ld<V>(xi[4], j),
                  w2 = detail::ld<V>(xi[5], j);
          const V t2 = detail::ld<V>(t2a, j), t = detail::ld<V>(ta, j);
          // detail::se3_exp_coefficients, with the polynomial's sine and cosine of h.
          const V h = t / T(2);
          decltype(detail::widen(lanes)) sd, cd;
          detail::poly_sincos(detail::widen(h), sd, cd);
          V cos_half, sinc_half, a, b;
          detail::se3_exp_coefficients_from_sincos(
              t2, t, detail::narrow<V>(sd), detail::narrow<V>(cd), cos_half, sinc_half, a, b);
          const V k = sinc_half / T(2);
          V t0, t1, t2o;
          detail::so3_jacobian_form_apply(w0, w1, w2, v0, v1, v2, a, b, t0, t1, t2o);
          detail::st(p[0], j, V(k * w0));
          detail::st(p[1], j, V(k * w1));
          detail::st(p[2], j, V(k * w2));
          detail::st(p[3], j, cos_half);
          detail::st(p[4], j, t0);
          detail::st(p[5], j, t1);
          detail::st(p[6], j, t2o);
        });
        for (int j = 0; j < m; ++j)
          // Half angles beyond the tested range (h > 7, |w| > 14): the scalar path.
          if (!(t2a[j] <= T(196)))
            detail::set_lane(p, j, SE3<T>::exp(detail::lane(xi, j)).coeffs());
      });
}

/// Logarithm of each pose (7xN -> 6xN twists (v, w)), as SE3::log; the angle as for SO3.
/// Precondition: unit quaternions (as the scalar log). Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_se3<G>, int> = 0>
void log(In<scalar_t<G>, traits<G>::params> elements, Out<scalar_t<G>, traits<G>::dof> out) {
  detail::log_kernel<G>(elements, out);
}

/// Element-wise composition out_i = a_i * b_i (apply b_i first) of 7xN poses, as SE3's
/// operator* (the rotations as SO3's, the translation R_a t_b + t_a). out may be a or b (in
/// place). Throws only on a size mismatch. Staged, but for arrays in SE3's own storage
/// (stride 8, batch::as_matrix of a std::vector<SE3>) under AVX-512, which take the plain
/// column loop: there the vectoriser transposes whole 512-bit registers of 8 scalars a
/// column, while the dense 7-scalar columns do not interleave.
template <class G, std::enable_if_t<detail::is_se3<G>, int> = 0>
void compose(In<scalar_t<G>, traits<G>::params> a, In<scalar_t<G>, traits<G>::params> b,
             Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  using detail::kBlock;
  constexpr int K = traits<G>::params;
  detail::check_cols("compose", a.cols(), b.cols());
  detail::check_cols("compose", a.cols(), out.cols());
#if RIGID_DETAIL_COLUMN_LOOP && !RIGID_DETAIL_COLUMN_REGS
  constexpr Eigen::Index S = detail::storage_stride<K>;
  if (a.outerStride() == S && b.outerStride() == S && out.outerStride() == S) {
    detail::columns2<K, K, K>(a.data(), S, b.data(), S, out.data(), S, a.cols(),
                              [](const T* x, const T* y, T* r) RIGID_DETAIL_LANES_INLINE {
                                // The translation first: it reads the rotation of x, which
                                // the product overwrites when r is x.
                                detail::pose_apply(x[0], x[1], x[2], x[3], y[4], y[5], y[6], x[4],
                                                   x[5], x[6], r[4], r[5], r[6]);
                                detail::quat_product(x[0], x[1], x[2], x[3], y[0], y[1], y[2], y[3],
                                                     r[0], r[1], r[2], r[3]);
                              });
    return;
  }
#endif
  detail::map2<K, K, K>(
      a.data(), a.outerStride(), b.data(), b.outerStride(), out.data(), out.outerStride(), a.cols(),
      [&](const detail::Lanes<T, K>& RIGID_DETAIL_RESTRICT x,
          const detail::Lanes<T, K>& RIGID_DETAIL_RESTRICT y,
          detail::Lanes<T, K>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
        for (int j = 0; j < kBlock; ++j) {
          detail::quat_product(x[0][j], x[1][j], x[2][j], x[3][j], y[0][j], y[1][j], y[2][j],
                               y[3][j], o[0][j], o[1][j], o[2][j], o[3][j]);
          detail::pose_apply(x[0][j], x[1][j], x[2][j], x[3][j], y[4][j], y[5][j], y[6][j], x[4][j],
                             x[5][j], x[6][j], o[4][j], o[5][j], o[6][j]);
        }
      });
}

/// One-by-many composition out_i = a * b_i (a applied last) of 7xN poses, as SE3's operator*;
/// out may be b (in place). As the element-wise compose: staged, or the plain column loop for
/// SE3's own storage under AVX-512.
template <class G, std::enable_if_t<detail::is_se3<G>, int> = 0>
void compose(const G& a, In<scalar_t<G>, traits<G>::params> b,
             Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  using detail::kBlock;
  constexpr int K = traits<G>::params;
  detail::check_cols("compose", b.cols(), out.cols());
  T c[K];
  for (int r = 0; r < K; ++r) c[r] = a.coeffs()[r];
#if RIGID_DETAIL_COLUMN_LOOP && !RIGID_DETAIL_COLUMN_REGS
  constexpr Eigen::Index S = detail::storage_stride<K>;
  if (b.outerStride() == S && out.outerStride() == S) {
    detail::columns1<K, K>(b.data(), S, out.data(), S, b.cols(),
                           [&c](const T* y, T* r) RIGID_DETAIL_LANES_INLINE {
                             detail::pose_apply(c[0], c[1], c[2], c[3], y[4], y[5], y[6], c[4],
                                                c[5], c[6], r[4], r[5], r[6]);
                             detail::quat_product(c[0], c[1], c[2], c[3], y[0], y[1], y[2], y[3],
                                                  r[0], r[1], r[2], r[3]);
                           });
    return;
  }
#endif
  detail::map1<K, K>(b.data(), b.outerStride(), out.data(), out.outerStride(), b.cols(),
                     [&](const detail::Lanes<T, K>& RIGID_DETAIL_RESTRICT y,
                         detail::Lanes<T, K>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
                       for (int j = 0; j < kBlock; ++j) {
                         detail::quat_product(c[0], c[1], c[2], c[3], y[0][j], y[1][j], y[2][j],
                                              y[3][j], o[0][j], o[1][j], o[2][j], o[3][j]);
                         detail::pose_apply(c[0], c[1], c[2], c[3], y[4][j], y[5][j], y[6][j], c[4],
                                            c[5], c[6], o[4][j], o[5][j], o[6][j]);
                       }
                     });
}

/// Transforms each point by its pose: out_i = R_i p_i + t_i (7xN poses, 3xN points), as SE3's
/// operator* (the quaternion form). out may be p (in place). Throws only on a size mismatch.
/// Contiguous points under AVX in registers (detail::transform_poses_regs), but for poses in
/// SE3's own storage (stride 8) under AVX-512, which take the plain column loop, as compose.
template <class G, std::enable_if_t<detail::is_se3<G>, int> = 0>
void transform(In<scalar_t<G>, 7> poses, In<scalar_t<G>, 3> p, Out<scalar_t<G>, 3> out) {
  using T = scalar_t<G>;
  using detail::kBlock;
  detail::check_cols("transform", poses.cols(), p.cols());
  detail::check_cols("transform", poses.cols(), out.cols());
#if RIGID_DETAIL_COLUMN_LOOP && !RIGID_DETAIL_COLUMN_REGS
  constexpr Eigen::Index S = detail::storage_stride<7>;
  if (poses.outerStride() == S && p.outerStride() == 3 && out.outerStride() == 3) {
    detail::columns2<7, 3, 3>(poses.data(), S, p.data(), 3, out.data(), 3, poses.cols(),
                              [](const T* x, const T* y, T* r) RIGID_DETAIL_LANES_INLINE {
                                detail::pose_apply(x[0], x[1], x[2], x[3], y[0], y[1], y[2], x[4],
                                                   x[5], x[6], r[0], r[1], r[2]);
                              });
    return;
  }
#endif
  Eigen::Index i0 = 0;  // the first column left to the staged blocks
#if RIGID_DETAIL_AVX_REGS
  if (poses.outerStride() >= 7 && p.outerStride() == 3 && out.outerStride() == 3 &&
      detail::avx_regs_enabled())
    i0 = detail::transform_poses_loop(poses.data(), poses.outerStride(), p.data(), out.data(),
                                      poses.cols());
#endif
  detail::map2<7, 3, 3>(
      poses.data() + i0 * poses.outerStride(), poses.outerStride(), p.data() + i0 * p.outerStride(),
      p.outerStride(), out.data() + i0 * out.outerStride(), out.outerStride(), poses.cols() - i0,
      [&](const detail::Lanes<T, 7>& RIGID_DETAIL_RESTRICT x,
          const detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT y,
          detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
        for (int j = 0; j < kBlock; ++j)
          detail::pose_apply(x[0][j], x[1][j], x[2][j], x[3][j], y[0][j], y[1][j], y[2][j], x[4][j],
                             x[5][j], x[6][j], o[0][j], o[1][j], o[2][j]);
      });
}

/// Transforms many points by one pose: out_i = R p_i + t (3xN), as SE3::transform_points
/// (the pose converted once to [R, t], then 9 multiply-adds a point). out may be p (in
/// place). Throws only on a size mismatch. Contiguous points in registers where
/// RIGID_DETAIL_COLUMN_REGS; the rest by the plain column loop where
/// RIGID_DETAIL_COLUMN_LOOP, else staged.
template <class G, std::enable_if_t<detail::is_se3<G>, int> = 0>
void transform(const G& pose, In<scalar_t<G>, 3> p, Out<scalar_t<G>, 3> out) {
  using T = scalar_t<G>;
  detail::check_cols("transform", p.cols(), out.cols());
  const Eigen::Matrix<T, 3, 4> mt = pose.matrix3x4();
  T m[12];  // [R t] row by row
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m[4 * r + c] = mt(r, c);
  const Eigen::Index sp = p.outerStride(), so = out.outerStride();
  Eigen::Index i = 0;
#if RIGID_DETAIL_COLUMN_REGS
  if (sp == 3 && so == 3 && detail::avx_regs_enabled())
    i = detail::transform_points_loop(m, p.data(), out.data(), p.cols());
#endif
#if RIGID_DETAIL_COLUMN_LOOP
  detail::columns1<3, 3>(p.data() + i * sp, sp, out.data() + i * so, so, p.cols() - i,
                         [&m](const T* y, T* o) RIGID_DETAIL_LANES_INLINE {
                           detail::affine_apply(m, y[0], y[1], y[2], o[0], o[1], o[2]);
                         });
#else
  using detail::kBlock;
  detail::map1<3, 3>(p.data() + i * sp, sp, out.data() + i * so, so, p.cols() - i,
                     [&](const detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT a,
                         detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
                       for (int j = 0; j < kBlock; ++j)
                         detail::affine_apply(m, a[0][j], a[1][j], a[2][j], o[0][j], o[1][j],
                                              o[2][j]);
                     });
#endif
}

/// @}

}  // namespace rigid::batch
