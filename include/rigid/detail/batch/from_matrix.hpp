// rigid — internal: the matrix -> SO3 and matrix -> Euler kernels of rigid::batch (staged
// lanes, and AVX registers for SO3), validated or not.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>

#include "rigid/common.hpp"
#include "rigid/detail/arch/avx.hpp"
#include "rigid/detail/batch/driver.hpp"
#include "rigid/detail/batch/euler.hpp"
#include "rigid/detail/errors.hpp"
#include "rigid/detail/formulas/rotation_matrix.hpp"
#include "rigid/detail/simd/lanes.hpp"
#include "rigid/detail/simd/trig.hpp"
#include "rigid/detail/traits.hpp"
#include "rigid/euler.hpp"
#include "rigid/so3.hpp"

namespace rigid::detail {

/// G::try_from_matrix(m, tol) or, for a matrix that fails its test, the error of column i of
/// the batch function `who`, with the scalar factory's reason.
template <class G>
G checked_from_matrix(const Matrix3<typename G::Scalar>& m, typename G::Scalar tol, const char* who,
                      Eigen::Index i) {
  if (auto g = G::try_from_matrix(m, tol)) return *g;
  const char* factory;
  if constexpr (is_so3<G>)
    factory = "rigid::SO3::from_matrix";
  else
    factory = EulerAxesOf<G>::from_matrix_name;
  throw_at_column(who, i, invalid_rotation_matrix_message(m, tol, factory));
}

/// matrix -> SO3 or Euler for the lanes of one block; `checked` adds the rotation test.
template <class G, bool Checked>
void from_matrix_impl(
    Eigen::Ref<const Eigen::Matrix<typename G::Scalar, 9, Eigen::Dynamic>> m,
    Eigen::Ref<Eigen::Matrix<typename G::Scalar, G::num_parameters, Eigen::Dynamic>> out,
    typename G::Scalar tol, const char* who) {
  using T = typename G::Scalar;
  constexpr int KO = G::num_parameters;
  check_cols(who, m.cols(), out.cols());
  [[maybe_unused]] const T tol2 = tol * tol;
  Eigen::Index base = 0;  // the first column left to the SoA blocks below
#if RIGID_DETAIL_AVX
  if constexpr (is_so3<G>) {
    // Contiguous columns: 4 doubles or 8 floats at a time in registers.
    using R = AvxRegs<T>;
    using V = typename R::V;
    constexpr Eigen::Index step = R::cols;
    if (m.outerStride() == 9 && out.outerStride() == 4) {
      for (; base + step <= m.cols(); base += step) {
        const T* p = m.data() + 9 * base;
        T* o = out.data() + 4 * base;
        V e[9];
        R::load_matrices(p, e);
        if constexpr (Checked) {
          if (!R::all_le(rotation_error2(e, R::splat(T(1)), R::splat(T(2))), tol2)) {
            // A failed test (rare: it throws): the group column by column through the scalar
            // factory, which names the first bad column as the SoA path does.
            for (Eigen::Index c = 0; c < step; ++c) {
              const Matrix3<T> mj = Eigen::Map<const Matrix3<T>>(p + 9 * c);
              Eigen::Map<Eigen::Matrix<T, 4, 1>>(o + 4 * c) =
                  checked_from_matrix<G>(mj, tol, who, base + c).coeffs();
            }
            continue;
          }
        }
        matrix_to_quat_regs<T>(e, o);
      }
    }
  }
#endif
  map1<9, KO>(
      m.data() + base * m.outerStride(), m.outerStride(), out.data() + base * out.outerStride(),
      out.outerStride(), m.cols() - base,
      [&](const Lanes<T, 9>& RIGID_DETAIL_RESTRICT r, Lanes<T, KO>& RIGID_DETAIL_RESTRICT o, int mm,
          Eigen::Index i0) {
        alignas(64) T s2[kBlock], s[kBlock];
        // The lanes that need the scalar path: a failed test (validated) or a lock (Euler).
        [[maybe_unused]] alignas(64) T e2[kBlock];
        if constexpr (Checked) {
          for (int j = 0; j < kBlock; ++j) {
            T mj[9];
#pragma GCC unroll 16  // as gather
            for (int k = 0; k < 9; ++k) mj[k] = r[k][j];
            e2[j] = rotation_error2(mj);
          }
        }
        if constexpr (is_so3<G>) {
          // Shepperd's largest pivot, as SO3::from_matrix (shepperd_row).
          for (int j = 0; j < kBlock; ++j) {
            T mj[9], x, y, z, w;
#pragma GCC unroll 16  // as gather
            for (int k = 0; k < 9; ++k) mj[k] = r[k][j];
            shepperd_row<ScalarMasks<T>>(mj, T(1), x, y, z, w);
            o[0][j] = x;
            o[1][j] = y;
            o[2][j] = z;
            o[3][j] = w;
            s2[j] = x * x + y * y + z * z + w * w;
          }
          sqrt_lanes(s2, s);
          for (int j = 0; j < kBlock; ++j) {
            const T k = T(1) / s[j];
            for (int c = 0; c < 4; ++c) o[c][j] = o[c][j] * k;
          }
          if constexpr (Checked) {
            for (int j = 0; j < mm; ++j) {
              if (!(e2[j] <= tol2)) {
                const Eigen::Matrix<T, 9, 1> v = lane(r, j);
                const Matrix3<T> mj = Eigen::Map<const Matrix3<T>>(v.data());
                set_lane(o, j, checked_from_matrix<G>(mj, tol, who, base + i0 + j).coeffs());
              }
            }
          }
        } else {
          using Axes = EulerAxesOf<G>;
          const T lt = G::lock_tolerance();
          for (int j = 0; j < kBlock; ++j) {
            const T m01 = ref_entry<G, 0, 1>(r, j), m02 = ref_entry<G, 0, 2>(r, j);
            const T m00 = ref_entry<G, 0, 0>(r, j);
            s2[j] = G::is_proper ? T(m01 * m01 + m02 * m02) : T(m00 * m00 + m01 * m01);
          }
          sqrt_lanes(s2, s);
          for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {
            using V = decltype(lanes);
            // The lanes at the lock are redone by the scalar path below.
            V sg, y[3], x[3], a[3], al, be, ga;
            euler_matrix_angle_args<G::is_proper>(
                ref_lanes<G, 0, 0, V>(r, j), ref_lanes<G, 0, 1, V>(r, j),
                ref_lanes<G, 0, 2, V>(r, j), ref_lanes<G, 1, 0, V>(r, j),
                ref_lanes<G, 1, 1, V>(r, j), ref_lanes<G, 1, 2, V>(r, j),
                ref_lanes<G, 2, 0, V>(r, j), ref_lanes<G, 2, 1, V>(r, j),
                ref_lanes<G, 2, 2, V>(r, j), ld<V>(s, j), sg, y, x);
            for (int k = 0; k < 3; ++k) a[k] = narrow<V>(poly_atan2(widen(y[k]), widen(x[k])));
            euler_angles_from_matrix_atan2<G::is_proper, Axes::parity>(a, sg, false, al, be, ga);
            st(o[0], j, al);
            st(o[1], j, be);
            st(o[2], j, ga);
          });
          for (int j = 0; j < mm; ++j) {
            const bool bad = Checked && !(e2[j] <= tol2);
            if (bad || s[j] <= T(4) * lt) {
              const Eigen::Matrix<T, 9, 1> v = lane(r, j);
              const Matrix3<T> mj = Eigen::Map<const Matrix3<T>>(v.data());
              if (bad) {
                set_lane(o, j, checked_from_matrix<G>(mj, tol, who, base + i0 + j).angles());
              } else {
                set_lane(o, j, G::from_matrix_unchecked(mj).angles());
              }
            }
          }
        }
      });
}

}  // namespace rigid::detail
