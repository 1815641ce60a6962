// rigid — internal: the log kernel of rigid::batch for SO3 and SE3 on staged lanes.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>

#include "rigid/common.hpp"
#include "rigid/detail/batch/driver.hpp"
#include "rigid/detail/formulas/quaternion.hpp"
#include "rigid/detail/math.hpp"
#include "rigid/detail/simd/lanes.hpp"
#include "rigid/detail/simd/trig.hpp"

namespace rigid::detail {

/// The rotation part of log on lanes (T a scalar or VecD; S the scalar of the result):
/// w = k (x, y, z) with k = 2 sign c, c = atan(|v|/|w|)/|v| as detail::unit_log_coefficient
/// (the angle by the polynomial atan2, in double), given n2 = |v|^2 and n = sqrt(n2). Also
/// returns c and aw = |qw|, which SE3's log needs.
template <class S, class T>
EIGEN_ALWAYS_INLINE void so3_log_lanes(T x, T y, T z, T qw, T n2, T n, T& w0, T& w1, T& w2, T& c,
                                       T& aw) noexcept {
  aw = lane_abs(qw);
  const T h = narrow<T>(poly_atan2<true>(widen(n), widen(aw)));
  // c = unit_log_series_times_w(n2, aw)/aw for n2 < eps, else h/n: the operands selected,
  // one division.
  const auto small = n2 < epsilon<S>();
  c = (small ? unit_log_series_times_w(n2, aw) : h) / (small ? aw : n);
  const T k = S(2) * canonical_sign(x, y, z, qw) * c;
  w0 = k * x;
  w1 = k * y;
  w2 = k * z;
}

/// The body of batch::log for SO3 (KI = 4, KO = 3) and SE3 (KI = 7, KO = 6): the rotation part
/// by so3_log_lanes, for SE3 also v = J_l(w)^-1 t.
template <class G>
void log_kernel(
    Eigen::Ref<const Eigen::Matrix<typename G::Scalar, G::num_parameters, Eigen::Dynamic>> elements,
    Eigen::Ref<Eigen::Matrix<typename G::Scalar, G::DoF, Eigen::Dynamic>> out) {
  using T = typename G::Scalar;
  check_cols("log", elements.cols(), out.cols());
  constexpr int KI = G::num_parameters, KO = G::DoF;
  // w = log(R): k = 2 sign c with c = atan(|v|/|w|)/|v| (unit_log_coefficient).
  auto body = [&](const Lanes<T, KI>& RIGID_DETAIL_RESTRICT q,
                  Lanes<T, KO>& RIGID_DETAIL_RESTRICT o, int, Eigen::Index) {
    alignas(64) T n2a[kBlock], na[kBlock];
    for (int j = 0; j < kBlock; ++j) {
      const T x = q[0][j], y = q[1][j], z = q[2][j];
      n2a[j] = x * x + y * y + z * z;
    }
    sqrt_lanes(n2a, na);
    for_lanes<T>([&](int j, auto lanes) RIGID_DETAIL_LANES_INLINE {  // see for_lanes
      using V = decltype(lanes);
      V w0, w1, w2, c, aw;
      so3_log_lanes<T>(ld<V>(q[0], j), ld<V>(q[1], j), ld<V>(q[2], j), ld<V>(q[3], j),
                       ld<V>(n2a, j), ld<V>(na, j), w0, w1, w2, c, aw);
      st(o[KO - 3], j, w0);
      st(o[KO - 2], j, w1);
      st(o[KO - 1], j, w2);
      if constexpr (KO == 6) {
        // v = J_l(w)^-1 t = t - w x t / 2 + cinv w x (w x t), as SE3::log.
        const V t2 = (w0 * w0 + w1 * w1) + w2 * w2;
        const V cinv = inverse_jacobian_coefficient_from_cot(t2, V(c * aw));
        V v0, v1, v2;
        so3_jacobian_form_apply(w0, w1, w2, ld<V>(q[4], j), ld<V>(q[5], j), ld<V>(q[6], j),
                                splat_as(w0, -0.5), cinv, v0, v1, v2);
        st(o[0], j, v0);
        st(o[1], j, v1);
        st(o[2], j, v2);
      }
    });
  };
  map1<KI, KO>(elements.data(), elements.outerStride(), out.data(), out.outerStride(),
               elements.cols(), body);
}

}  // namespace rigid::detail
