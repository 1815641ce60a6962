/// @file
/// rigid::batch — the Euler-angle kernels: angles <-> matrix and angles <-> quaternion, over
/// 3xN arrays of angles in sequence order (see rigid/batch.hpp).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "rigid/batch/common.hpp"
#include "rigid/common.hpp"
#include "rigid/detail/batch/driver.hpp"
#include "rigid/detail/batch/euler.hpp"
#include "rigid/detail/batch/from_matrix.hpp"
#include "rigid/detail/formulas/euler.hpp"
#include "rigid/detail/simd/lanes.hpp"
#include "rigid/detail/simd/trig.hpp"
#include "rigid/detail/traits.hpp"
#include "rigid/euler.hpp"
#include "rigid/quaternion.hpp"

namespace rigid::batch {

/// @addtogroup batch
/// @{

/// Each Euler-angle triple's rotation matrix (3xN in sequence order -> 9xN, column-major in
/// the 9 rows), as Euler::matrix; non-finite angles give NaN. Throws only on a size mismatch.
template <class G, std::enable_if_t<detail::is_euler<G>, int> = 0>
void to_matrix(In<scalar_t<G>, traits<G>::params> in, Out<scalar_t<G>, 9> out) {
  using T = scalar_t<G>;
  using detail::kBlock;
  detail::check_cols("to_matrix", in.cols(), out.cols());
  using Axes = detail::EulerAxesOf<G>;
  detail::map1<3, 9>(
      in.data(), in.outerStride(), out.data(), out.outerStride(), in.cols(),
      [&](const detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT e,
          detail::Lanes<T, 9>& RIGID_DETAIL_RESTRICT r, int m, Eigen::Index) {
        detail::for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {
          using V = decltype(lanes);
          V sa, ca, sb, cb, sc, cc, mm[3][3];
          detail::euler_sin_cos_lanes<G>(e, j, T(1), sa, ca, sb, cb, sc, cc);
          detail::euler_canonical_matrix<G::is_proper>(sa, ca, sb, cb, sc, cc, mm);
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
              detail::st(r[Axes::p[a] + 3 * Axes::p[b]], j,
                         Axes::s[a] * Axes::s[b] > 0 ? mm[a][b] : V(-mm[a][b]));
        });
        for (int j = 0; j < m; ++j) {
          const T lim = T(7);
          if (!(std::abs(e[0][j]) <= lim && std::abs(e[1][j]) <= lim && std::abs(e[2][j]) <= lim) &&
              std::isfinite(e[0][j]) && std::isfinite(e[1][j]) && std::isfinite(e[2][j])) {
            const Matrix3<T> mr = G(e[0][j], e[1][j], e[2][j]).matrix();
            for (int k = 0; k < 9; ++k) r[k][j] = mr.data()[k];
          }
        }
      });
}

/// Each Euler-angle triple's unit quaternion q_A0(al) q_A1(be) q_A2(ga) (3xN -> 4xN), as
/// Euler::to_quaternion (not canonicalised; non-finite angles give NaN). Throws only on a size
/// mismatch.
template <class E, std::enable_if_t<detail::is_euler<E>, int> = 0>
void to_quaternion(In<scalar_t<E>, 3> angles, Out<scalar_t<E>, 4> out) {
  using T = scalar_t<E>;
  using detail::kBlock;
  using Axes = detail::EulerAxesOf<E>;
  detail::check_cols("to_quaternion", angles.cols(), out.cols());
  detail::map1<3, 4>(
      angles.data(), angles.outerStride(), out.data(), out.outerStride(), angles.cols(),
      [&](const detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT e,
          detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT q, int m, Eigen::Index) {
        detail::for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {
          using V = decltype(lanes);
          V sa, ca, sb, cb, sc, cc, v[3], w;
          detail::euler_sin_cos_lanes<E>(e, j, T(0.5), sa, ca, sb, cb, sc, cc);
          detail::euler_canonical_quaternion<E::is_proper>(sa, ca, sb, cb, sc, cc, v, w);
          detail::st(q[Axes::i], j, v[0]);
          detail::st(q[Axes::j], j, v[1]);
          detail::st(q[Axes::k], j, detail::signed_by<Axes::parity>(v[2]));
          detail::st(q[3], j, w);
        });
        for (int j = 0; j < m; ++j) {
          // Half angles beyond the reduction's domain (|angle| > 14): the scalar path.
          const T lim = T(14);
          if (!(std::abs(e[0][j]) <= lim && std::abs(e[1][j]) <= lim && std::abs(e[2][j]) <= lim) &&
              std::isfinite(e[0][j]) && std::isfinite(e[1][j]) && std::isfinite(e[2][j]))
            detail::set_lane(q, j, E(e[0][j], e[1][j], e[2][j]).to_quaternion().xyzw());
        }
      });
}

/// The principal Euler angles (3xN, sequence order) of each quaternion (4xN, any non-zero
/// finite norm; q and -q give the same angles), as Euler::from_quaternion, including the
/// gimbal-lock convention. Throws std::invalid_argument, naming the column, for a zero or
/// non-finite quaternion (the columns before it may have been written).
template <class E, std::enable_if_t<detail::is_euler<E>, int> = 0>
void from_quaternion(In<scalar_t<E>, 4> q, Out<scalar_t<E>, 3> out) {
  using T = scalar_t<E>;
  using detail::kBlock;
  using Axes = detail::EulerAxesOf<E>;
  detail::check_cols("from_quaternion", q.cols(), out.cols());
  const T lo = std::numeric_limits<T>::min() / epsilon<T>();
  const T hi = std::numeric_limits<T>::max() * epsilon<T>();
  const T near = T(2) * E::lock_tolerance();
  detail::map1<4, 3>(
      q.data(), q.outerStride(), out.data(), out.outerStride(), q.cols(),
      [&](const detail::Lanes<T, 4>& RIGID_DETAIL_RESTRICT c,
          detail::Lanes<T, 3>& RIGID_DETAIL_RESTRICT o, int m, Eigen::Index i0) {
        alignas(64) T s2a[2][kBlock], sa[2][kBlock];
        for (int j = 0; j < kBlock; ++j) {
          T qw, qx, qy, qz;
          detail::euler_reference_quaternion<E::is_proper, Axes::parity>(
              c[3][j], c[Axes::i][j], c[Axes::j][j], c[Axes::k][j], qw, qx, qy, qz);
          s2a[0][j] = qw * qw + qx * qx;
          s2a[1][j] = qy * qy + qz * qz;
        }
        detail::sqrt_lanes(s2a[0], sa[0]);
        detail::sqrt_lanes(s2a[1], sa[1]);
        detail::for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {
          using V = decltype(lanes);
          const V w = detail::ld<V>(c[3], j), vi = detail::ld<V>(c[Axes::i], j);
          const V vj = detail::ld<V>(c[Axes::j], j), vk = detail::ld<V>(c[Axes::k], j);
          V qw, qx, qy, qz;
          detail::euler_reference_quaternion<E::is_proper, Axes::parity>(w, vi, vj, vk, qw, qx, qy,
                                                                         qz);
          const V n_wx = detail::ld<V>(sa[0], j), n_yz = detail::ld<V>(sa[1], j);
          V y[3], x[3], a[3];
          detail::euler_quaternion_angle_args<E::is_proper, Axes::parity>(w, vi, vj, vk, qw, qx, qy,
                                                                          qz, n_wx, n_yz, y, x);
          for (int r = 0; r < 3; ++r)
            a[r] = detail::narrow<V>(detail::poly_atan2(detail::widen(y[r]), detail::widen(x[r])));
          V al, be, ga;
          detail::euler_angles_from_atan2<E::is_proper, Axes::parity>(a, al, be, ga);
          detail::st(o[0], j, detail::wrap_angle_once(al));
          detail::st(o[1], j, be);
          detail::st(o[2], j, detail::wrap_angle_once(ga));
        });
        for (int j = 0; j < m; ++j) {
          const T n2 =
              c[0][j] * c[0][j] + c[1][j] * c[1][j] + c[2][j] * c[2][j] + c[3][j] * c[3][j];
          const T n_wx = sa[0][j], n_yz = sa[1][j];
          if (!(n2 > lo && n2 < hi) || n_yz <= near * n_wx || n_wx <= near * n_yz) {
            const auto qj = Quaternion<T>::from_xyzw(c[0][j], c[1][j], c[2][j], c[3][j]);
            if (const auto ej = E::try_from_quaternion(qj))
              detail::set_lane(o, j, ej->angles());
            else
              detail::throw_at_column(
                  "from_quaternion", i0 + j,
                  detail::invalid_quaternion_message(
                      std::string("rigid::Euler") + E::name() + "::from_quaternion", qj));
          }
        }
      });
}

/// From rotation matrices (9xN, column-major) to 3xN principal Euler angles, validated as
/// Euler::from_matrix: throws std::invalid_argument, naming the column and the failed test,
/// unless each is within tol of a rotation (the columns before a bad one may have been
/// written).
template <class G, std::enable_if_t<detail::is_euler<G>, int> = 0>
void from_matrix(In<scalar_t<G>, 9> m, Out<scalar_t<G>, traits<G>::params> out,
                 scalar_t<G> tol = default_tolerance<scalar_t<G>>()) {
  detail::from_matrix_impl<G, true>(m, out, tol, "from_matrix");
}

/// From matrices assumed to be rotations (not checked), as Euler::from_matrix_unchecked.
/// noexcept apart from the column-count check.
template <class G, std::enable_if_t<detail::is_euler<G>, int> = 0>
void from_matrix_unchecked(In<scalar_t<G>, 9> m, Out<scalar_t<G>, traits<G>::params> out) {
  detail::from_matrix_impl<G, false>(m, out, scalar_t<G>(0), "from_matrix_unchecked");
}

/// @}

}  // namespace rigid::batch
