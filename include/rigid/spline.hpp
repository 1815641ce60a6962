// rigid — uniform cumulative B-splines on SO3, SE3 and R^n: the value, the body velocity and
// acceleration in closed form, and their Jacobians with respect to the control points.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rigid/common.hpp"
#include "rigid/se3.hpp"
#include "rigid/so3.hpp"

namespace rigid {

namespace detail {

/// What a spline needs of the space of its control points: exp of a tangent with its right
/// Jacobian, the right minus log(a^-1 b) with its Jacobians, the product, Ad_{A^-1} and the
/// small adjoint ad. The Lie groups (SO3, SE3) share everything except ad.
template <class G>
struct spline_lie_space {
  using Scalar = typename G::Scalar;
  static constexpr int DoF = G::DoF;
  using Tangent = Eigen::Matrix<Scalar, DoF, 1>;
  using Jac = Eigen::Matrix<Scalar, DoF, DoF>;
  static G exp(const Tangent& d, Jac* J) noexcept { return G::exp(d, J); }
  /// log(a^-1 b) with J_b = J_r^-1 and J_a = -J_l^-1.
  static Tangent minus(const G& b, const G& a, Jac* J_b, Jac* J_a) noexcept {
    return b.minus(a, J_b, J_a);
  }
  static G compose(const G& a, const G& b) noexcept { return a * b; }
  /// Ad_{A^-1} w.
  static Tangent inverse_adjoint_apply(const G& a, const Tangent& w) noexcept {
    return a.inverse().apply_adjoint(w);
  }
  static Jac inverse_adjoint(const G& a) noexcept { return a.inverse().adjoint(); }
  static Jac right_jacobian(const Tangent& d) noexcept { return G::right_jacobian(d); }
  /// The Lie bracket [a, b] (SO3: a x b; SE3: se3.hpp's lie_bracket).
  static Tangent bracket(const Tangent& a, const Tangent& b) noexcept { return lie_bracket(a, b); }
};

template <class G>
struct spline_space;

template <class T>
struct spline_space<SO3<T>> : spline_lie_space<SO3<T>> {
  /// ad(w) = hat(w): ad(a) b = a x b.
  static Matrix3<T> ad(const Vector3<T>& w) noexcept { return hat(w); }
};

template <class T>
struct spline_space<SE3<T>> : spline_lie_space<SE3<T>> {
  /// ad(xi) of the twist (v, w), se3.hpp's rigid::ad.
  static Matrix6<T> ad(const Vector6<T>& xi) noexcept { return rigid::ad(xi); }
};

/// R^N as the additive group: exp(d) = d, a^-1 b = b - a, Ad = I, ad = 0.
template <class T, int N>
struct spline_space<Eigen::Matrix<T, N, 1>> {
  using Scalar = T;
  static constexpr int DoF = N;
  using Tangent = Eigen::Matrix<T, N, 1>;
  using Jac = Eigen::Matrix<T, N, N>;
  static Tangent exp(const Tangent& d, Jac* J) noexcept {
    if (J) J->setIdentity();
    return d;
  }
  static Tangent minus(const Tangent& b, const Tangent& a, Jac* J_b, Jac* J_a) noexcept {
    if (J_b) J_b->setIdentity();
    if (J_a) *J_a = -Jac::Identity();
    return b - a;
  }
  static Tangent compose(const Tangent& a, const Tangent& b) noexcept { return a + b; }
  static Tangent inverse_adjoint_apply(const Tangent&, const Tangent& w) noexcept { return w; }
  static Jac inverse_adjoint(const Tangent&) noexcept { return Jac::Identity(); }
  static Jac right_jacobian(const Tangent&) noexcept { return Jac::Identity(); }
  static Jac ad(const Tangent&) noexcept { return Jac::Zero(); }
  static Tangent bracket(const Tangent&, const Tangent&) noexcept { return Tangent::Zero(); }
};

}  // namespace detail

/// The k x k blending matrix M of the uniform B-spline of order k (degree k - 1): the basis
/// functions of one segment are B_m(u) = sum_n M(m, n) u^n, u in [0, 1], m = 0..k-1, with
/// M(m, n) = C(k-1, n) / (k-1)! sum_(s=m)^(k-1) (-1)^(s-m) C(k, s-m) (k-1-s)^(k-1-n)
/// (Qin, "General matrix representations for B-splines", 2000). Computed in long double.
template <class T, int K>
Eigen::Matrix<T, K, K> bspline_blending_matrix() {
  static_assert(K >= 2, "a B-spline has order at least 2");
  const auto binom = [](int n, int r) {
    long double c = 1;
    for (int i = 1; i <= r; ++i) c = c * static_cast<long double>(n - r + i) / i;
    return c;
  };
  long double fact = 1;
  for (int i = 2; i < K; ++i) fact *= i;
  Eigen::Matrix<T, K, K> m;
  for (int row = 0; row < K; ++row) {
    for (int n = 0; n < K; ++n) {
      long double sum = 0;
      for (int s = row; s < K; ++s) {
        long double p = 1;
        for (int e = 0; e < K - 1 - n; ++e) p *= static_cast<long double>(K - 1 - s);
        sum += ((s - row) % 2 ? -1.0L : 1.0L) * binom(K, s - row) * p;
      }
      m(row, n) = static_cast<T>(binom(K - 1, n) / fact * sum);
    }
  }
  return m;
}

/// The cumulative blending matrix of order k: row j holds the coefficients (in powers of u)
/// of lambda_j(u) = sum_(m >= j) B_m(u), so lambda_0 = 1 and a cumulative spline segment is
/// X_i prod_(j=1)^(k-1) exp(lambda_j(u) d_j) (Kim, Kim, Shin, "A general construction scheme
/// for unit quaternion curves", SIGGRAPH 1995).
template <class T, int K>
Eigen::Matrix<T, K, K> bspline_cumulative_blending_matrix() {
  Eigen::Matrix<T, K, K> m = bspline_blending_matrix<T, K>();
  for (int row = K - 2; row >= 0; --row) m.row(row) += m.row(row + 1);
  return m;
}

/// A point of a spline: its value, its velocity and its acceleration. On a Lie group the
/// velocity is the body (right-trivialised) velocity X^-1 dX/dt = hat(velocity) (SO3: the body
/// angular velocity in rad/s; SE3: the body twist (v, w), v = R^T dp/dt in body axes, linear
/// part first) and `acceleration` its time derivative d(velocity)/dt (for SE3 the linear part
/// is d(R^T dp/dt)/dt = R^T d2p/dt2 - w x v). On R^n they are dp/dt and d2p/dt2.
template <class G>
struct SplineSample {
  /// The tangent type: Vector3 (SO3), Vector6 (SE3), the vector itself (R^n).
  using Tangent = typename detail::spline_space<G>::Tangent;
  /// X(t).
  G value;
  /// Body velocity (per second).
  Tangent velocity;
  /// Time derivative of the body velocity (per second squared).
  Tangent acceleration;
};

/// The Jacobians of a SplineSample with respect to the K control points it depends on,
/// X_first .. X_(first+K-1), each perturbed on the right, X_m -> X_m exp(delta_m) (R^n: P_m +
/// delta_m). Column block m (DoF wide) belongs to X_(first+m). `value` is the right
/// Jacobian of the value, d log(X(t)^-1 X'(t)) / d delta; `velocity` and `acceleration` are
/// the plain derivatives of those vectors.
template <class G, int K>
struct SplineJacobians {
  /// Degrees of freedom of one control point.
  static constexpr int DoF = detail::spline_space<G>::DoF;
  /// A DoF x (K DoF) Jacobian.
  using Matrix = Eigen::Matrix<typename detail::spline_space<G>::Scalar, DoF, K * DoF>;
  /// Index of the first control point the sample depends on.
  std::size_t first = 0;
  /// d value / d delta.
  Matrix value;
  /// d velocity / d delta.
  Matrix velocity;
  /// d acceleration / d delta.
  Matrix acceleration;
};

/// A uniform cumulative B-spline of order K (K = 4: cubic) over control points X_0..X_(n-1)
/// in G (SO3<T>, SE3<T> or an Eigen column vector Matrix<T, N, 1>), with knot spacing dt
/// seconds and start time t0. For t in [t0, t0 + (n - K + 1) dt], with s = (t - t0) / dt,
/// segment i = floor(s) (the last segment also takes its end) and u = s - i:
///
///   X(t) = X_i prod_(j=1)^(K-1) exp(lambda_j(u) d_j),   d_j = log(X_(i+j-1)^-1 X_(i+j)),
///
/// lambda_j the cumulative basis (bspline_cumulative_blending_matrix). The curve is C^(K-2);
/// on R^n it is the classic uniform B-spline sum_m B_m(u) P_(i+m). Control points on one
/// geodesic, X_m = X_0 exp(m d), give X(t) = X_0 exp((s + (K - 2) / 2) d): X_m belongs to the
/// time t0 + (m - (K - 2) / 2) dt (linear precision of the B-spline basis).
///
/// The body velocity and acceleration come in closed form by the recursion of Sommer,
/// Usenko, Schubert, Demmel, Cremers, "Efficient Derivative Computation for Cumulative
/// B-Splines on Lie Groups" (CVPR 2020), with A_j = exp(lambda_j d_j), w^(0) = a^(0) = 0:
///
///   w^(j) = Ad_(A_j^-1) w^(j-1) + lambda_j' d_j,
///   a^(j) = Ad_(A_j^-1) a^(j-1) + lambda_j'' d_j + lambda_j' [w^(j), d_j],
///
/// (' = d/dt), velocity = w^(K-1), acceleration = a^(K-1). The Jacobians with respect to the
/// control points follow the same recursion forward (see SplineJacobians). d_j uses rigid's
/// log, accurate up to a half turn between neighbouring control points; beyond it the log
/// takes the shorter way round.
template <class G, int K = 4>
class UniformBSpline {
  static_assert(K >= 2, "a B-spline has order at least 2 (K = 4: cubic)");
  using Space = detail::spline_space<G>;

 public:
  /// The scalar type.
  using Scalar = typename Space::Scalar;
  /// The tangent vector type of G.
  using Tangent = typename Space::Tangent;
  /// The order (degree + 1).
  static constexpr int order = K;
  /// Degrees of freedom of one control point.
  static constexpr int DoF = Space::DoF;
  /// What evaluate returns.
  using Sample = SplineSample<G>;
  /// The Jacobians evaluate can fill.
  using Jacobians = SplineJacobians<G, K>;

  /// The spline over `control_points` (at least K), knot spacing `dt` > 0 seconds, start
  /// time `t0`. Throws std::invalid_argument for too few control points, a dt that is not
  /// positive and finite, a t0 that is not finite.
  UniformBSpline(std::vector<G> control_points, Scalar dt, Scalar t0 = Scalar(0))
      : points_(std::move(control_points)), dt_(dt), t0_(t0) {
    const std::string bad = check(points_.size(), dt, t0);
    if (!bad.empty()) RIGID_THROW(std::invalid_argument, "rigid::UniformBSpline: " + bad);
  }

  /// The spline, or empty where the constructor throws.
  static std::optional<UniformBSpline> try_create(std::vector<G> control_points, Scalar dt,
                                                  Scalar t0 = Scalar(0)) {
    if (!check(control_points.size(), dt, t0).empty()) return std::nullopt;
    return UniformBSpline(std::move(control_points), dt, t0, Unchecked{});
  }

  /// The control points.
  const std::vector<G>& control_points() const noexcept { return points_; }
  /// Knot spacing in seconds.
  Scalar dt() const noexcept { return dt_; }
  /// Start of the valid time range, t0.
  Scalar t_min() const noexcept { return t0_; }
  /// End of the valid time range, t0 + (n - K + 1) dt.
  Scalar t_max() const noexcept { return t0_ + static_cast<Scalar>(points_.size() - K + 1) * dt_; }

  /// X(t) alone (no derivatives). Throws std::invalid_argument for t outside
  /// [t_min(), t_max()] (or NaN).
  G value(Scalar t) const {
    if (!in_range(t)) raise_range(t);
    return value_unchecked(t);
  }

  /// value for t known to lie in [t_min(), t_max()] (precondition, as evaluate_unchecked).
  G value_unchecked(Scalar t) const noexcept {
    std::size_t i;
    Scalar u;
    locate(t, i, u);
    Weights lam;
    weights(u, lam, nullptr, nullptr);
    G x = points_[i];
    for (int j = 1; j < K; ++j) {
      const Tangent d =
          Space::minus(points_[i + static_cast<std::size_t>(j)],
                       points_[i + static_cast<std::size_t>(j) - 1], nullptr, nullptr);
      x = Space::compose(x, Space::exp(lam(j) * d, nullptr));
    }
    return x;
  }

  /// The value, body velocity and acceleration at t; with `J`, also their Jacobians with
  /// respect to the K control points involved. Throws std::invalid_argument for t outside
  /// [t_min(), t_max()] (or NaN).
  Sample evaluate(Scalar t, Jacobians* J = nullptr) const {
    if (!in_range(t)) raise_range(t);
    return evaluate_unchecked(t, J);
  }

  /// evaluate without exceptions: empty for t outside [t_min(), t_max()].
  std::optional<Sample> try_evaluate(Scalar t, Jacobians* J = nullptr) const noexcept {
    if (!in_range(t)) return std::nullopt;
    return evaluate_unchecked(t, J);
  }

  /// evaluate for t known to lie in [t_min(), t_max()] (precondition; t outside is clamped to
  /// the nearest segment and extrapolates it).
  Sample evaluate_unchecked(Scalar t, Jacobians* J = nullptr) const noexcept {
    std::size_t i;
    Scalar u;
    locate(t, i, u);
    return evaluate_segment(i, u, J);
  }

 private:
  /// Segment i = floor((t - t0) / dt), clamped to the valid segments, and u in it.
  void locate(Scalar t, std::size_t& i, Scalar& u) const noexcept {
    using std::floor;
    const Scalar s = (t - t0_) / dt_;
    const std::size_t last = points_.size() - K;
    const Scalar fs = floor(s);
    i = fs > Scalar(0) ? static_cast<std::size_t>(fs) : 0;
    if (i > last) i = last;
    u = s - static_cast<Scalar>(i);
  }

  using Weights = Eigen::Matrix<Scalar, K, 1>;

  /// lambda_j(u) and, when asked, its first and second time derivatives (per second).
  void weights(Scalar u, Weights& lam, Weights* dlam, Weights* ddlam) const noexcept {
    static const Eigen::Matrix<Scalar, K, K> mc = bspline_cumulative_blending_matrix<Scalar, K>();
    // Powers of u and their first and second derivatives.
    Weights p, dp, ddp;
    p.setZero();
    dp.setZero();
    ddp.setZero();
    const Scalar inv = Scalar(1) / dt_;
    Scalar un = Scalar(1);
    for (int n = 0; n < K; ++n) {
      p(n) = un;
      if (n + 1 < K) dp(n + 1) = static_cast<Scalar>(n + 1) * un * inv;
      if (n + 2 < K) ddp(n + 2) = static_cast<Scalar>((n + 2) * (n + 1)) * un * inv * inv;
      un *= u;
    }
    lam = mc * p;
    if (dlam) *dlam = mc * dp;
    if (ddlam) *ddlam = mc * ddp;
  }

  [[noreturn]] void raise_range(Scalar t) const {
    std::ostringstream m;
    m.precision(12);
    m << "rigid::UniformBSpline: expected t in [" << t_min() << ", " << t_max() << "], got " << t;
    RIGID_THROW(std::invalid_argument, m.str());
  }

  struct Unchecked {};
  UniformBSpline(std::vector<G> control_points, Scalar dt, Scalar t0, Unchecked) noexcept
      : points_(std::move(control_points)), dt_(dt), t0_(t0) {}

  static std::string check(std::size_t n, Scalar dt, Scalar t0) {
    using std::isfinite;
    if (n < static_cast<std::size_t>(K))
      return "expected at least " + std::to_string(K) + " control points for order " +
             std::to_string(K) + ", got " + std::to_string(n);
    if (!(dt > Scalar(0)) || !isfinite(dt)) {
      std::ostringstream m;
      m << "expected a positive finite knot spacing dt, got " << dt;
      return m.str();
    }
    if (!isfinite(t0)) return "expected a finite start time t0";
    return {};
  }

  bool in_range(Scalar t) const noexcept { return t >= t_min() && t <= t_max(); }

  using Jac = typename Space::Jac;
  using Full = typename Jacobians::Matrix;

  Sample evaluate_segment(std::size_t i, Scalar u, Jacobians* J) const noexcept {
    Weights lam, dlam, ddlam;
    weights(u, lam, &dlam, &ddlam);

    Sample out{points_[i], Tangent::Zero(), Tangent::Zero()};
    // J w.r.t. (X_i, d_1, ..., d_(K-1)), mapped to the control points at the end.
    Full jx, jw, ja;
    Jac jd_b[K], jd_a[K];
    if (J) {
      jx.setZero();
      jw.setZero();
      ja.setZero();
      jx.template block<DoF, DoF>(0, 0).setIdentity();
    }
    for (int j = 1; j < K; ++j) {
      const G& xa = points_[i + static_cast<std::size_t>(j) - 1];
      const G& xb = points_[i + static_cast<std::size_t>(j)];
      const Tangent d =
          J ? Space::minus(xb, xa, &jd_b[j], &jd_a[j]) : Space::minus(xb, xa, nullptr, nullptr);
      Jac jexp;
      const G a = Space::exp(lam(j) * d, J ? &jexp : nullptr);
      out.value = Space::compose(out.value, a);
      const Tangent w_prev = out.velocity, a_prev = out.acceleration;
      out.velocity = Space::inverse_adjoint_apply(a, w_prev) + dlam(j) * d;
      out.acceleration = Space::inverse_adjoint_apply(a, a_prev) + ddlam(j) * d +
                         dlam(j) * Space::bracket(out.velocity, d);
      if (J) {
        const Jac adj = Space::inverse_adjoint(a);
        // d(Ad_(exp(-l d)^-1... ) w)/dd = l Ad_(A^-1) ad(w) J_r(-l d).
        const Jac jr_neg = Space::right_jacobian(Tangent(-lam(j) * d));
        jx = adj * jx;
        jx.template block<DoF, DoF>(0, j * DoF) += lam(j) * jexp;
        jw = adj * jw;
        jw.template block<DoF, DoF>(0, j * DoF) +=
            lam(j) * adj * Space::ad(w_prev) * jr_neg + dlam(j) * Jac::Identity();
        ja = adj * ja - dlam(j) * Space::ad(d) * jw;
        ja.template block<DoF, DoF>(0, j * DoF) += lam(j) * adj * Space::ad(a_prev) * jr_neg +
                                                   ddlam(j) * Jac::Identity() +
                                                   dlam(j) * Space::ad(out.velocity);
      }
    }
    if (J) {
      J->first = i;
      // d_m depends on X_(i+m-1) (J_a) and X_(i+m) (J_b); X_i also enters directly.
      for (int m = 0; m < K; ++m) {
        Jac cx = m == 0 ? Jac(jx.template block<DoF, DoF>(0, 0)) : Jac::Zero();
        Jac cw = Jac::Zero(), ca = Jac::Zero();
        if (m >= 1) {
          cx += jx.template block<DoF, DoF>(0, m * DoF) * jd_b[m];
          cw += jw.template block<DoF, DoF>(0, m * DoF) * jd_b[m];
          ca += ja.template block<DoF, DoF>(0, m * DoF) * jd_b[m];
        }
        if (m + 1 < K) {
          cx += jx.template block<DoF, DoF>(0, (m + 1) * DoF) * jd_a[m + 1];
          cw += jw.template block<DoF, DoF>(0, (m + 1) * DoF) * jd_a[m + 1];
          ca += ja.template block<DoF, DoF>(0, (m + 1) * DoF) * jd_a[m + 1];
        }
        J->value.template block<DoF, DoF>(0, m * DoF) = cx;
        J->velocity.template block<DoF, DoF>(0, m * DoF) = cw;
        J->acceleration.template block<DoF, DoF>(0, m * DoF) = ca;
      }
    }
    return out;
  }

  std::vector<G> points_;
  Scalar dt_;
  Scalar t0_;
};

/// A uniform B-spline of order K on SO3<T> (body angular velocity and acceleration).
template <class T, int K = 4>
using SO3Spline = UniformBSpline<SO3<T>, K>;
/// A uniform B-spline of order K on SE3<T> (body twist (v, w) and its derivative).
template <class T, int K = 4>
using SE3Spline = UniformBSpline<SE3<T>, K>;
/// A uniform B-spline of order K on R^N (the classic B-spline; derivatives dp/dt, d2p/dt2).
template <class T, int N, int K = 4>
using RnSpline = UniformBSpline<Eigen::Matrix<T, N, 1>, K>;

}  // namespace rigid
