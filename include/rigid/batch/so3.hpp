/// @file
/// rigid::batch — the SO3 kernels: exp, log, compose, inverse, normalize, rotate, and
/// quaternion <-> matrix, over 4xN arrays of unit quaternions (see rigid/batch.hpp).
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
#include "rigid/detail/batch/from_matrix.hpp"
#include "rigid/detail/batch/log.hpp"
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/formulas/rotation_matrix.hpp"
#include "rigid/detail/math.hpp"
#include "rigid/detail/traits.hpp"
#include "rigid/so3.hpp"

namespace rigid::batch {

/// @addtogroup batch
/// @{

/// A std::vector<SO3<T>> as the 4xN array of its quaternions (x, y, z, w), without a copy.
template <class T>
Eigen::Map<Eigen::Matrix<T, 4, Eigen::Dynamic>> as_matrix(std::vector<SO3<T>>& v) noexcept {
  static_assert(sizeof(SO3<T>) == 4 * sizeof(T) && std::is_standard_layout_v<SO3<T>>,
                "SO3<T> must be exactly its 4 scalars");
  return {v.empty() ? nullptr : v.front().data(), 4, static_cast<Eigen::Index>(v.size())};
}
/// A const std::vector<SO3<T>> as a read-only 4xN array.
template <class T>
Eigen::Map<const Eigen::Matrix<T, 4, Eigen::Dynamic>> as_matrix(
    const std::vector<SO3<T>>& v) noexcept {
  static_assert(sizeof(SO3<T>) == 4 * sizeof(T), "SO3<T> must be exactly its 4 scalars");
  return {v.empty() ? nullptr : v.front().data(), 4, static_cast<Eigen::Index>(v.size())};
}
/// Exponential of each rotation vector (3xN -> 4xN unit quaternions (cos(t/2), sin(t/2) w/t),
/// t = |w|), as SO3::exp. Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void exp(In<scalar_t<G>, traits<G>::dof> tangents, Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  using detail::kBlock;
  detail::check_cols("exp", tangents.cols(), out.cols());
  // (pi/2)^2 rounded down: the domain of the half-angle series (|w| <= pi), as SO3::exp.
  const T lim = T(2.4674);
  detail::map1<3, 4>(tangents.data(), tangents.outerStride(), out.data(), out.outerStride(),
                     tangents.cols(),
                     [&](const detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT w,
                         detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT q, int m, Eigen::Index) {
                       // h2 kept per lane, so that the domain check below is one compare a
                       // lane rather than the norm again (scalar code at -O2).
                       alignas(64) T h2a[kBlock];
                       for (int j = 0; j < kBlock; ++j) {
                         const T w0 = w[0][j], w1 = w[1][j], w2 = w[2][j];
                         const T h2 = (w0 * w0 + w1 * w1 + w2 * w2) / T(4);
                         h2a[j] = h2;
                         T cw, s;
                         detail::unit_exp_series(h2, cw, s);
                         const T k = s / T(2);
                         q[0][j] = k * w0;
                         q[1][j] = k * w1;
                         q[2][j] = k * w2;
                         q[3][j] = cw;
                       }
                       for (int j = 0; j < m; ++j)
                         if (!(h2a[j] <= lim))
                           detail::set_lane(q, j, SO3<T>::exp(detail::lane(w, j)).coeffs());
                     });
}

/// Logarithm of each rotation (4xN unit quaternions -> 3xN rotation vectors with |w| in
/// [0, pi], the axis sign at exactly pi as SO3::log). The angle is 2 atan2(|v|, |w|) by the
/// polynomial of detail/simd/trig.hpp. Precondition: unit quaternions (as the scalar log).
/// Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void log(In<scalar_t<G>, traits<G>::params> elements, Out<scalar_t<G>, traits<G>::dof> out) {
  detail::log_kernel<G>(elements, out);
}

/// Element-wise composition out_i = a_i * b_i (apply b_i first) of 4xN quaternions, as SO3's
/// operator* (the Hamilton product and one Newton step towards unit norm). out may be a or b
/// (in place). Throws only on a size mismatch.
///
/// Not staged: gathering the 4-scalar columns into structure-of-arrays blocks and back costs
/// more than the product itself. Where RIGID_DETAIL_COLUMN_REGS (AVX without AVX-512)
/// contiguous columns go 2 registers at a time through detail::quat_product_regs; otherwise,
/// and for strided arrays and the last columns, the plain column loop of detail::columns2.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void compose(In<scalar_t<G>, traits<G>::params> a, In<scalar_t<G>, traits<G>::params> b,
             Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  detail::check_cols("compose", a.cols(), b.cols());
  detail::check_cols("compose", a.cols(), out.cols());
  const T* pa = a.data();
  const T* pb = b.data();
  T* po = out.data();
  const Eigen::Index sa = a.outerStride(), sb = b.outerStride(), so = out.outerStride();
  Eigen::Index i = 0;
#if RIGID_DETAIL_COLUMN_REGS
  if (sa == 4 && sb == 4 && so == 4 && detail::avx_regs_enabled())
    i = detail::quat_product_loop<false>(pa, pb, po, a.cols());
#endif
  detail::columns2<4, 4, 4>(pa + i * sa, sa, pb + i * sb, sb, po + i * so, so, a.cols() - i,
                            [](const T* x, const T* y, T* r) RIGID_DETAIL_LANES_INLINE {
                              detail::quat_product(x[0], x[1], x[2], x[3], y[0], y[1], y[2], y[3],
                                                   r[0], r[1], r[2], r[3]);
                            });
}

/// One-by-many composition out_i = a * b_i (a applied last) of 4xN quaternions, as SO3's
/// operator*; out may be b (in place). Contiguous columns under AVX go through the registers
/// of detail::quat_product_regs (a broadcast once), with or without AVX-512: for one factor
/// the loop vectoriser's code of the plain column loop is the slower one on both
/// (docs/benchmarks.md); strided arrays and the last columns take the plain column loop.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void compose(const G& a, In<scalar_t<G>, traits<G>::params> b,
             Out<scalar_t<G>, traits<G>::params> out) {
  using T = scalar_t<G>;
  detail::check_cols("compose", b.cols(), out.cols());
  const T c[4] = {a.coeffs()[0], a.coeffs()[1], a.coeffs()[2], a.coeffs()[3]};
  const Eigen::Index sb = b.outerStride(), so = out.outerStride();
  Eigen::Index i = 0;
#if RIGID_DETAIL_AVX_REGS
  if (sb == 4 && so == 4 && detail::avx_regs_enabled())
    i = detail::quat_product_loop<true>(c, b.data(), out.data(), b.cols());
#endif
  detail::columns1<4, 4>(b.data() + i * sb, sb, out.data() + i * so, so, b.cols() - i,
                         [&c](const T* y, T* r) RIGID_DETAIL_LANES_INLINE {
                           detail::quat_product(c[0], c[1], c[2], c[3], y[0], y[1], y[2], y[3],
                                                r[0], r[1], r[2], r[3]);
                         });
}

/// Inverse of each rotation (4xN): the conjugate quaternion (-x, -y, -z, w), as
/// SO3::inverse. In place when out is q. Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void inverse(In<scalar_t<G>, 4> q, Out<scalar_t<G>, 4> out) {
  using T = scalar_t<G>;
  detail::check_cols("inverse", q.cols(), out.cols());
  // A sign flip needs no staging. Contiguous columns are one flat array: under AVX whole
  // registers (1 double or 2 float columns) times the sign pattern, since the loop
  // vectoriser's own interleaving of the scalar loop below is slower than Eigen's
  // conjugate() loop. Otherwise column by column through Eigen (a 4-vector is one or two SIMD
  // packets). Every path reads each column before writing it (in place).
  if (q.outerStride() == 4 && out.outerStride() == 4) {
    const T* a = q.data();
    T* o = out.data();
    Eigen::Index k = 0;
#if RIGID_DETAIL_AVX_REGS
    if (detail::avx_regs_enabled()) k = 4 * detail::conjugate_loop(a, o, q.cols());
#endif
    for (; k < 4 * q.cols(); k += 4) {
      const T x = a[k], y = a[k + 1], z = a[k + 2], w = a[k + 3];
      o[k] = -x;
      o[k + 1] = -y;
      o[k + 2] = -z;
      o[k + 3] = w;
    }
    return;
  }
  const Eigen::Matrix<T, 4, 1> sign(T(-1), T(-1), T(-1), T(1));
  for (Eigen::Index i = 0; i < q.cols(); ++i) out.col(i) = q.col(i).cwiseProduct(sign);
}

/// Rescales each quaternion (4xN, in place) to unit norm, q / |q|, as SO3::normalize (undoes
/// the drift of long product chains or of data stored in lower precision). Never throws.
/// Computed as q (1 / |q|): one division a column instead of four (the divider is the
/// bottleneck), within an ulp of the scalar's q / |q|. Contiguous columns under AVX go
/// through registers, as compose.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void normalize(Out<scalar_t<G>, 4> q) {
  using T = scalar_t<G>;
  using detail::kBlock;
  Eigen::Index base = 0;  // the first column left to the SoA blocks below
#if RIGID_DETAIL_AVX_REGS
  if (q.outerStride() == 4 && detail::avx_regs_enabled())
    base = detail::normalize_loop(q.data(), q.cols());
#endif
  T* const p = q.data() + base * q.outerStride();
  detail::map1<4, 4>(p, q.outerStride(), p, q.outerStride(), q.cols() - base,
                     [&](const detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT x,
                         detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
                       alignas(64) T n2[kBlock], n[kBlock];
                       for (int j = 0; j < kBlock; ++j)
                         n2[j] = (x[0][j] * x[0][j] + x[2][j] * x[2][j]) +
                                 (x[1][j] * x[1][j] + x[3][j] * x[3][j]);
                       detail::sqrt_lanes(n2, n);
                       for (int j = 0; j < kBlock; ++j) {
                         const T k = T(1) / n[j];
                         for (int r = 0; r < 4; ++r) o[r][j] = x[r][j] * k;
                       }
                     });
}

/// Rotates each point by its rotation: out_i = R(q_i) p_i (4xN quaternions, 3xN points), as
/// SO3's operator*. out may be p (in place). Throws only on a size mismatch. Contiguous
/// columns in registers where RIGID_DETAIL_COLUMN_REGS; the rest by the plain column loop
/// where RIGID_DETAIL_COLUMN_LOOP, else staged.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void rotate(In<scalar_t<G>, 4> q, In<scalar_t<G>, 3> p, Out<scalar_t<G>, 3> out) {
  using T = scalar_t<G>;
  detail::check_cols("rotate", q.cols(), p.cols());
  detail::check_cols("rotate", q.cols(), out.cols());
  const Eigen::Index sq = q.outerStride(), sp = p.outerStride(), so = out.outerStride();
  Eigen::Index i = 0;
#if RIGID_DETAIL_COLUMN_REGS
  if (sq == 4 && sp == 3 && so == 3 && detail::avx_regs_enabled())
    i = detail::rotate_points_loop<false>(q.data(), p.data(), out.data(), q.cols());
#endif
#if RIGID_DETAIL_COLUMN_LOOP
  detail::columns2<4, 3, 3>(
      q.data() + i * sq, sq, p.data() + i * sp, sp, out.data() + i * so, so, q.cols() - i,
      [](const T* x, const T* y, T* r) RIGID_DETAIL_LANES_INLINE {
        detail::quat_rotate(x[0], x[1], x[2], x[3], y[0], y[1], y[2], r[0], r[1], r[2]);
      });
#else
  using detail::kBlock;
  detail::map2<4, 3, 3>(q.data() + i * sq, sq, p.data() + i * sp, sp, out.data() + i * so, so,
                        q.cols() - i,
                        [&](const detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT x,
                            const detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT y,
                            detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
                          for (int j = 0; j < kBlock; ++j)
                            detail::quat_rotate(x[0][j], x[1][j], x[2][j], x[3][j], y[0][j],
                                                y[1][j], y[2][j], o[0][j], o[1][j], o[2][j]);
                        });
#endif
}

/// Rotates many points by one rotation: out_i = R p_i (3xN), as SO3's operator* (the
/// quaternion form, 15 multiplications a point). out may be p (in place). Throws only on a size
/// mismatch. As the element-wise rotate: in registers, by the plain column loop, or staged.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void rotate(const G& r, In<scalar_t<G>, 3> p, Out<scalar_t<G>, 3> out) {
  using T = scalar_t<G>;
  detail::check_cols("rotate", p.cols(), out.cols());
  const T c[4] = {r.coeffs()[0], r.coeffs()[1], r.coeffs()[2], r.coeffs()[3]};
  const Eigen::Index sp = p.outerStride(), so = out.outerStride();
  Eigen::Index i = 0;
#if RIGID_DETAIL_COLUMN_REGS
  if (sp == 3 && so == 3 && detail::avx_regs_enabled())
    i = detail::rotate_points_loop<true>(c, p.data(), out.data(), p.cols());
#endif
#if RIGID_DETAIL_COLUMN_LOOP
  detail::columns1<3, 3>(p.data() + i * sp, sp, out.data() + i * so, so, p.cols() - i,
                         [&c](const T* y, T* o) RIGID_DETAIL_LANES_INLINE {
                           detail::quat_rotate(c[0], c[1], c[2], c[3], y[0], y[1], y[2], o[0], o[1],
                                               o[2]);
                         });
#else
  using detail::kBlock;
  const T x = c[0], y = c[1], z = c[2], w = c[3];
  detail::map1<3, 3>(p.data() + i * sp, sp, out.data() + i * so, so, p.cols() - i,
                     [&](const detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT a,
                         detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
                       for (int j = 0; j < kBlock; ++j)
                         detail::quat_rotate(x, y, z, w, a[0][j], a[1][j], a[2][j], o[0][j],
                                             o[1][j], o[2][j]);
                     });
#endif
}

/// Each rotation's matrix (4xN unit quaternions -> 9xN, column-major in the 9 rows), as
/// SO3::matrix. Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void to_matrix(In<scalar_t<G>, traits<G>::params> in, Out<scalar_t<G>, 9> out) {
  using T = scalar_t<G>;
  using detail::kBlock;
  detail::check_cols("to_matrix", in.cols(), out.cols());
  Eigen::Index i0 = 0;
#if RIGID_DETAIL_AVX_REGS
  // Contiguous columns (the common case): 4 doubles or 8 floats at a time in registers.
  if (in.outerStride() == 4 && out.outerStride() == 9 && detail::avx_regs_enabled())
    i0 = detail::quat_to_matrix_loop(in.data(), out.data(), in.cols());
#endif
  detail::map1<4, 9>(in.data() + i0 * in.outerStride(), in.outerStride(),
                     out.data() + i0 * out.outerStride(), out.outerStride(), in.cols() - i0,
                     [&](const detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT q,
                         detail::Lanes<T, 9>& RIGID_DETAIL_RESTRICT r, int, Eigen::Index) {
                       for (int j = 0; j < kBlock; ++j) {
                         T e[9];
                         detail::quat_to_matrix_entries(q[0][j], q[1][j], q[2][j], q[3][j], e);
#pragma GCC unroll 16  // as gather: at -O2 GCC otherwise keeps the copy a loop
                         for (int k = 0; k < 9; ++k) r[k][j] = e[k];
                       }
                     });
}

/// From rotation matrices (9xN, column-major) to 4xN unit quaternions by Shepperd's method,
/// validated as SO3::from_matrix: throws std::invalid_argument, naming the column and the
/// failed test (non-finite, not orthonormal within tol, reflection), unless each is within
/// tol of a rotation (the columns before a bad one may have been written).
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void from_matrix(In<scalar_t<G>, 9> m, Out<scalar_t<G>, traits<G>::params> out,
                 scalar_t<G> tol = default_tolerance<scalar_t<G>>()) {
  detail::from_matrix_impl<G, true>(m, out, tol, "from_matrix");
}

/// From matrices assumed to be rotations (not checked), as SO3::from_matrix_unchecked.
/// noexcept apart from the column-count check.
template <class G, std::enable_if_t<detail::is_so3<G>, int> = 0>
void from_matrix_unchecked(In<scalar_t<G>, 9> m, Out<scalar_t<G>, traits<G>::params> out) {
  detail::from_matrix_impl<G, false>(m, out, scalar_t<G>(0), "from_matrix_unchecked");
}

/// @}

}  // namespace rigid::batch
