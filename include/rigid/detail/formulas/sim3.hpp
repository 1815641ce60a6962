// rigid — internal: the coefficients of Sim3's exp and log, and the matrix function
// (e^A - I)/A behind its Jacobians.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "rigid/common.hpp"
#include "rigid/detail/math.hpp"

namespace rigid::detail {

/// The number of Taylor terms that sum phi(z) = (e^z - 1)/z = sum_k z^k/(k+1)! to T's
/// precision for |z| < 2: the remainder after K terms is below 2^K/(K+1)!, i.e. 2e-10 (16,
/// float), 6e-21 (26, double), 1e-25 (30, long double), 3e-38 (44, 113 bits).
template <class T>
constexpr int sim3_series_terms() {
  constexpr int d = std::numeric_limits<T>::digits;
  return d <= 24 ? 16 : d <= 53 ? 26 : d <= 64 ? 30 : 44;
}

/// 1/(k+1)! for k = 0 .. 45, in long double (rounded once to T where used): the Taylor
/// coefficients of phi(z) = (e^z - 1)/z, a table so that the series multiply instead of divide.
struct InverseFactorials {
  long double c[46];
  constexpr InverseFactorials() : c() {
    long double f = 1.0L;
    for (int k = 0; k < 46; ++k) {
      f /= static_cast<long double>(k + 1);
      c[k] = f;
    }
  }
};
inline constexpr InverseFactorials kPhiCoefficients{};

/// Eade's coefficients of Sim3's exp: with W = hat(w), t = |w| and z = sigma + i t,
/// exp([[W + sigma I, v], [0, 0]]) has translation (A W + B W^2 + C I) v, where
/// C = phi(sigma), A = Im phi(z)/t, B = (phi(sigma) - Re phi(z))/t^2, phi(z) = (e^z - 1)/z
/// (the integral of e^(u (W + sigma I)) over u in [0, 1], read on the eigenvalues 0, +-it of
/// W). At sigma = 0 they are SE3's (1 - cos t)/t^2, (t - sin t)/t^3 and 1.
/// For |z|^2 = sigma^2 + t^2 < 4 they are the Taylor series of phi in z, written with
/// z^k = a_k + i t b_k and c_k = (sigma^k - a_k)/t^2 (a_{k+1} = sigma a_k - t^2 b_k,
/// b_{k+1} = a_k + sigma b_k, c_{k+1} = sigma c_k + b_k): A = sum b_k/(k+1)!,
/// B = sum c_k/(k+1)!, C = sum sigma^k/(k+1)!, polynomials in sigma and t^2 whose leading
/// terms 1/2, 1/6 and 1 dominate, so that sigma -> 0, t -> 0 and both together (down to
/// 1e-300 and 0) cost no digit. Above, the closed forms
/// A = (sigma e^s sinc t - sigma C cos t + 2 sin^2(t/2))/|z|^2 and
/// B = (sigma e^s (1 - cos t)/t^2 + C - e^s sinc t)/|z|^2 (e^s cos t - 1 written as
/// sigma C cos t - 2 sin^2(t/2), C by its series while |sigma| < 2), which cancel by a small
/// factor for |z| >= 2. t2 = t^2; T is a scalar or an autodiff scalar.
template <class T>
void sim3_exp_coefficients(T sigma, T t2, T& a, T& b, T& c) {
  using std::abs;
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  constexpr int K = sim3_series_terms<T>();
  const T r2 = sigma * sigma + t2;
  if (r2 < T(4)) {
    T ak = T(1), bk = T(0), ck = T(0), pk = T(1);
    a = T(0);
    b = T(0);
    c = T(1);
    for (int k = 0; k < K; ++k) {
      const T an = sigma * ak - t2 * bk;
      const T bn = ak + sigma * bk;
      ck = sigma * ck + bk;
      ak = an;
      bk = bn;
      pk = sigma * pk;
      const T f = constant<T>(kPhiCoefficients.c[k + 1]);
      a += f * bk;
      b += f * ck;
      c += f * pk;
    }
    return;
  }
  const T es = exp(sigma);
  if (abs(sigma) < T(2)) {
    T pk = T(1);
    c = T(1);
    for (int k = 0; k < K; ++k) {
      pk = sigma * pk;
      c += constant<T>(kPhiCoefficients.c[k + 1]) * pk;
    }
  } else {
    c = (es - T(1)) / sigma;
  }
  const T th = sqrt(t2);
  const T sinc = t2 > T(0) ? T(sin(th) / th) : T(1);
  const T omc = one_minus_cos_over_t2(t2);  // (1 - cos t)/t^2
  a = (sigma * es * sinc - sigma * c * cos(th) + t2 * omc) / r2;
  b = (sigma * es * omc + c - es * sinc) / r2;
}

/// The coefficients of the inverse of A W + B W^2 + C I (from sim3_exp_coefficients):
/// (A W + B W^2 + C I)^-1 = x I + y W + z W^2 with x = 1/C, y = -A/L and
/// z = (A^2 - C B + t^2 B^2)/(C L), L = |phi(z)|^2 = (C - t^2 B)^2 + t^2 A^2 (on the eigenvalue
/// it of W the matrix is phi(sigma + it); its reciprocal read back into the basis I, W, W^2).
/// No division by t: finite and accurate at t = 0; L > 0 for t < 2 pi. Sim3's log uses it,
/// v = (x I + y W + z W^2) t.
template <class T>
void sim3_log_coefficients(T a, T b, T c, T t2, T& x, T& y, T& z) {
  const T re = c - t2 * b;
  const T l = re * re + t2 * a * a;
  x = T(1) / c;
  y = -a / l;
  z = (a * a - c * b + t2 * b * b) / (c * l);
}

/// (alpha I + beta W + gamma W^2) u = alpha u + beta (w x u) + gamma w x (w x u), W = hat(w).
template <class T>
Vector3<T> scaled_rotation_form_apply(const Vector3<T>& w, const Vector3<T>& u, T alpha, T beta,
                                      T gamma) noexcept {
  const Vector3<T> wu = w.cross(u);
  return alpha * u + beta * wu + gamma * w.cross(wu);
}

/// phi(M) = (e^M - I)/M = sum_k M^k/(k+1)! for a square matrix M, by scaling and squaring:
/// M/2^s with its infinity norm at most 1/2, Taylor series of e^X and phi(X) to the
/// precision of T (remainder below 2^-K/(K+1)!), then s doublings phi(2X) = phi(X) (e^X + I)/2,
/// e^(2X) = (e^X)^2. The Jacobians of a group are J_l(xi) = phi(ad(xi)) and
/// J_r(xi) = phi(-ad(xi)); this evaluates them for groups whose closed forms are long.
template <class T, int N>
Eigen::Matrix<T, N, N> matrix_phi(const Eigen::Matrix<T, N, N>& m) noexcept {
  using Mat = Eigen::Matrix<T, N, N>;
  constexpr int K = sim3_series_terms<T>();
  T norm = m.cwiseAbs().rowwise().sum().maxCoeff();
  T scale = T(1);
  int s = 0;
  while (norm > T(0.5)) {
    norm = norm / T(2);
    scale = scale / T(2);
    ++s;
  }
  const Mat x = m * scale;
  // Horner: phi(X) = I + X/2! + X^2/3! + ..., e^X = I + X phi(X).
  Mat p = Mat::Identity();
  for (int k = K; k >= 1; --k) p = (Mat::Identity() + x * p / T(k + 1)).eval();
  Mat e = (Mat::Identity() + x * p).eval();
  for (int i = 0; i < s; ++i) {
    p = (p * (e + Mat::Identity()) / T(2)).eval();
    e = (e * e).eval();
  }
  return p;
}

}  // namespace rigid::detail
