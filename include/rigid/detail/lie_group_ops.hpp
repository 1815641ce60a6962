// rigid — internal: the operations a matrix Lie group derives from its exp, log, product,
// inverse and adjoints, with their Jacobians, written once for the groups that share them.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>

#include "rigid/common.hpp"

namespace rigid::detail {

/// The composite operations of a group G = Plain with D degrees of freedom and scalar T, and
/// their Jacobians in the right convention of Sola, Deray & Atchuthan (2018): J =
/// d(f(X exp(d)) (-) f(X))/d d at d = 0, Y (-) X = log(X^-1 Y). Derived (the group's storage
/// base) provides operator* with any element of the group, inverse(), adjoint() (Ad_X) and
/// log(J) (J = J_r^-1); Plain provides exp(tau, J) (J = J_r) and the small adjoint ad(tau).
/// Plain is incomplete where this class is instantiated, so T and D are passed in.
template <class Derived, class Plain, class T, int D>
class LieGroupOps {
 public:
  /// A tangent vector and a Jacobian of the group.
  using TangentVector = Eigen::Matrix<T, D, 1>;
  using Jacobian = Eigen::Matrix<T, D, D>;

  /// Composition X Y, the same value as `*this * Y`. J_this = Ad_{Y^-1}, J_other = I.
  template <class Other>
  Plain compose(const LieGroupOps<Other, Plain, T, D>& o, OptionalJacobian<T, D, D> J_this = {},
                OptionalJacobian<T, D, D> J_other = {}) const noexcept {
    const Plain r = self() * o.self();
    if (J_this) *J_this = o.self().inverse().adjoint();
    if (J_other) (*J_other).setIdentity();
    return r;
  }

  /// Right plus X (+) tau = X exp(tau). J_this = Ad_{exp(tau)}^-1, J_tau = J_r(tau).
  template <class OtherDerived>
  Plain plus(const Eigen::MatrixBase<OtherDerived>& tau, OptionalJacobian<T, D, D> J_this = {},
             OptionalJacobian<T, D, D> J_tau = {}) const noexcept {
    return compose(Plain::exp(tau, J_tau), J_this);
  }

  /// Right minus this (-) X = log(X^-1 this) = d. J_this = J_r^-1(d), J_other = -J_l^-1(d)
  /// = ad(d) - J_r^-1(d) (J_l^-1 = J_r^-1 - ad: x/(e^x - 1) - (-x)/(e^-x - 1) = -x).
  template <class Other>
  TangentVector minus(const LieGroupOps<Other, Plain, T, D>& o,
                      OptionalJacobian<T, D, D> J_this = {},
                      OptionalJacobian<T, D, D> J_other = {}) const noexcept {
    const Plain e = o.self().inverse() * self();
    if (!J_other) return e.log(J_this);
    Jacobian jr;
    const TangentVector d = e.log(jr);
    if (J_this) *J_this = jr;
    *J_other = Plain::ad(d) - jr;
    return d;
  }

  /// this^-1 Y (the same value as `inverse() * Y`). J_this = -Ad_{(this^-1 Y)^-1}, J_other = I.
  template <class Other>
  Plain between(const LieGroupOps<Other, Plain, T, D>& o, OptionalJacobian<T, D, D> J_this = {},
                OptionalJacobian<T, D, D> J_other = {}) const noexcept {
    const Plain r = self().inverse() * o.self();
    if (J_this) *J_this = -r.inverse().adjoint();
    if (J_other) (*J_other).setIdentity();
    return r;
  }

  /// Left plus exp(tau) X. Jacobians in the right convention: J_this = I (exp(tau) X exp(d)),
  /// J_tau = Ad_X^-1 J_r(tau), since exp(tau) X = X exp(Ad_X^-1 tau).
  template <class OtherDerived>
  Plain lplus(const Eigen::MatrixBase<OtherDerived>& tau, OptionalJacobian<T, D, D> J_this = {},
              OptionalJacobian<T, D, D> J_tau = {}) const noexcept {
    if (J_this) (*J_this).setIdentity();
    if (!J_tau) return Plain::exp(tau) * self();
    Jacobian jr;
    const Plain r = Plain::exp(tau, jr) * self();
    *J_tau = self().inverse().adjoint() * jr;
    return r;
  }

  /// Left minus log(this X^-1) = d. Jacobians in the right convention (perturbations
  /// this exp(e), X exp(e)): J_this = J_r^-1(d) Ad_X, J_other = -J_r^-1(d) Ad_X, since
  /// log(this X^-1) = Ad_X (this (-) X).
  template <class Other>
  TangentVector lminus(const LieGroupOps<Other, Plain, T, D>& o,
                       OptionalJacobian<T, D, D> J_this = {},
                       OptionalJacobian<T, D, D> J_other = {}) const noexcept {
    const Plain e = self() * o.self().inverse();
    if (!J_this && !J_other) return e.log();
    Jacobian jr;
    const TangentVector d = e.log(jr);
    const Jacobian m = jr * o.self().adjoint();
    if (J_this) *J_this = m;
    if (J_other) *J_other = -m;
    return d;
  }

  /// Ad_X tau. J_this = -Ad_X ad(tau) (Ad_{X exp(e)} tau = Ad_X (tau - ad(tau) e) to first
  /// order), J_tau = Ad_X.
  template <class OtherDerived>
  TangentVector apply_adjoint(const Eigen::MatrixBase<OtherDerived>& tau,
                              OptionalJacobian<T, D, D> J_this = {},
                              OptionalJacobian<T, D, D> J_tau = {}) const noexcept {
    const Jacobian a = self().adjoint();
    const TangentVector t = tau;
    if (J_this) *J_this = -a * Plain::ad(t);
    if (J_tau) *J_tau = a;
    return a * t;
  }

  /// The element as its storage base (for the operations above).
  const Derived& self() const noexcept { return static_cast<const Derived&>(*this); }
};

/// Geodesic interpolation a exp(t log(a^-1 b)) with its Jacobians: with D = a^-1 b,
/// d = log(D), E = exp(t d): J_b = t J_r(t d) J_r^-1(d) and
/// J_a = Ad_E^-1 - t J_r(t d) J_l^-1(d) (J_l^-1(d) = J_r^-1(d) - ad(d)).
template <class Plain, class A, class B, class T, int D>
Plain interpolate_geodesic(const A& a, const B& b, T t, OptionalJacobian<T, D, D> J_a,
                           OptionalJacobian<T, D, D> J_b) noexcept {
  if (!J_a && !J_b) return a * Plain::exp(t * (a.inverse() * b).log());
  Eigen::Matrix<T, D, D> jlog, jexp;
  const Eigen::Matrix<T, D, 1> d = (a.inverse() * b).log(jlog);
  const Plain e = Plain::exp(t * d, jexp);
  const Eigen::Matrix<T, D, D> tj = t * jexp;
  if (J_b) *J_b = tj * jlog;
  if (J_a) *J_a = e.inverse().adjoint() - tj * (jlog - Plain::ad(d));
  return a * e;
}

}  // namespace rigid::detail
