// rigid — internal: the 6x6 block form of every SE3 Jacobian of exp and log, and the inverse
// adjoint.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>
#include <type_traits>

#include "rigid/common.hpp"
#include "rigid/detail/arch/se3_jacobian_avx2.hpp"
#include "rigid/detail/formulas/se3_jacobian_scalars.hpp"
#include "rigid/so3.hpp"

namespace rigid::detail {

/// Writes the 6x6 matrix [[G(w), DG(w)[v]], [0, G(w)]] for a twist (v, w), where
/// G(w) = I + alpha W + beta W^2 (W = hat(w), alpha and beta functions of s = |w|^2) and
/// DG(w)[v] = alpha V + 2 alpha' (w.v) W + beta (W V + V W) + 2 beta' (w.v) W^2 (V = hat(v),
/// ' = d/ds) is its derivative along v. Every SE3 Jacobian of exp and log has this form: for an
/// analytic f, f([[W, V], [0, W]]) = [[f(W), Df(W)[V]], [0, f(W)]] (the Frechet derivative in
/// the corner), and ad(xi) = [[W, V], [0, W]]. J_r(xi): alpha = -a, beta = b (a, b of exp);
/// J_r^-1(xi): alpha = 1/2, beta = c (the inverse SO3 coefficient); J_l^-1(xi): alpha = -1/2.
/// Uses W^2 = w w^T - s I and W V + V W = w v^T + v w^T - 2 (w.v) I, entry by entry in
/// scalars: no 3x3 products, and no Eigen 3x3 temporaries (whose odd size GCC handles badly).
template <class T, class OtherDerived>
// Forced inline: GCC 12 otherwise emits a call from log and exp, passing the coefficients
// through memory.
EIGEN_ALWAYS_INLINE void se3_jacobian_blocks(
    const Vector3<T>& v, const Vector3<T>& w, T alpha, T beta, T dalpha, T dbeta,
    const Eigen::MatrixBase<OtherDerived>& out_const) noexcept {
  auto& out = const_cast<Eigen::MatrixBase<OtherDerived>&>(out_const);  // Eigen's idiom for a view
#if RIGID_DETAIL_AVX2_FMA
  if constexpr (std::is_same_v<T, double> && (OtherDerived::Flags & Eigen::DirectAccessBit) &&
                !(OtherDerived::Flags & Eigen::RowMajorBit) &&
                OtherDerived::InnerStrideAtCompileTime == 1) {
    se3_jacobian_blocks_avx2(v, w, alpha, beta, dalpha, dbeta, out.derived().data(),
                             out.derived().outerStride());
    return;
  }
#endif
  const T w0 = w(0), w1 = w(1), w2 = w(2), v0 = v(0), v1 = v(1), v2 = v(2);
  const Se3JacobianScalars<T> c(v, w, beta, dalpha, dbeta);
  // G = (1 - beta s) I + beta w w^T + alpha hat(w).
  const T gd = c.gd;
  const T a0 = alpha * w0, a1 = alpha * w1, a2 = alpha * w2;
  const T b00 = beta * w0 * w0, b11 = beta * w1 * w1, b22 = beta * w2 * w2;
  const T b01 = beta * w0 * w1, b02 = beta * w0 * w2, b12 = beta * w1 * w2;
  // DG = -m I + beta (w v^T + v w^T) + k w w^T + hat(u), u = alpha v + 2 alpha' (w.v) w,
  // k = 2 beta' (w.v), m = 2 beta (w.v) + k s.
  const T k = c.k, m = c.m, du = c.du;
  const T u0 = alpha * v0 + du * w0, u1 = alpha * v1 + du * w1, u2 = alpha * v2 + du * w2;
  const T bw0 = beta * w0, bw1 = beta * w1, bw2 = beta * w2;
  const T kw0 = k * w0, kw1 = k * w1, kw2 = k * w2;
  const T s01 = bw0 * v1 + bw1 * v0 + kw0 * w1;
  const T s02 = bw0 * v2 + bw2 * v0 + kw0 * w2;
  const T s12 = bw1 * v2 + bw2 * v1 + kw1 * w2;
  for (int o = 0; o < 6; o += 3) {  // the two diagonal blocks
    out(o + 0, o + 0) = gd + b00;
    out(o + 0, o + 1) = b01 - a2;
    out(o + 0, o + 2) = b02 + a1;
    out(o + 1, o + 0) = b01 + a2;
    out(o + 1, o + 1) = gd + b11;
    out(o + 1, o + 2) = b12 - a0;
    out(o + 2, o + 0) = b02 - a1;
    out(o + 2, o + 1) = b12 + a0;
    out(o + 2, o + 2) = gd + b22;
  }
  out(0, 3) = T(2) * bw0 * v0 + kw0 * w0 - m;
  out(0, 4) = s01 - u2;
  out(0, 5) = s02 + u1;
  out(1, 3) = s01 + u2;
  out(1, 4) = T(2) * bw1 * v1 + kw1 * w1 - m;
  out(1, 5) = s12 - u0;
  out(2, 3) = s02 - u1;
  out(2, 4) = s12 + u0;
  out(2, 5) = T(2) * bw2 * v2 + kw2 * w2 - m;
  for (int j = 0; j < 3; ++j)
    for (int i = 3; i < 6; ++i) out(i, j) = T(0);
}

/// Ad_{X^-1} = [[R^T, -R^T hat(t)], [0, R^T]] for X = (R, t), without inverting X first.
template <class T>
Matrix6<T> se3_inverse_adjoint(const Matrix3<T>& r, const Vector3<T>& t) noexcept {
  const Matrix3<T> rt = r.transpose();
  Matrix6<T> m;
  m << rt, rt * hat(Vector3<T>(-t)), Matrix3<T>::Zero(), rt;
  return m;
}
}  // namespace rigid::detail
