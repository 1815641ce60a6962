// rigid — internal: the scalars that both implementations of SE3's Jacobian blocks use.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>

#include "rigid/common.hpp"

namespace rigid::detail {

/// The scalars of se3_jacobian_blocks (below) that both of its implementations use: s = |w|^2,
/// wv = w.v, the diagonal gd = 1 - beta s of G, and of DG k = 2 beta' (w.v),
/// m = 2 beta (w.v) + k s and du = 2 alpha' (w.v) (u = alpha v + du w).
template <class T>
struct Se3JacobianScalars {
  T s, wv, gd, k, m, du;
  EIGEN_ALWAYS_INLINE Se3JacobianScalars(const Vector3<T>& v, const Vector3<T>& w, T beta, T dalpha,
                                         T dbeta) noexcept {
    s = w(0) * w(0) + w(1) * w(1) + w(2) * w(2);
    wv = w(0) * v(0) + w(1) * v(1) + w(2) * v(2);
    gd = T(1) - beta * s;
    k = T(2) * dbeta * wv;
    m = T(2) * beta * wv + k * s;
    du = T(2) * dalpha * wv;
  }
};

}  // namespace rigid::detail
