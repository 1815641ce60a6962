// Shared helpers of the unit tests: the typed-test scalar list, per-type tolerances, fixed
// seeds, random inputs, and long double references (64-bit mantissa on x86-64, 2^11 times
// finer than double) for accuracy checks.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rigid_test {

/// The scalar types every typed suite runs over.
using Scalars = ::testing::Types<float, double>;

/// Reference scalar: long double (its epsilon is 1.1e-19 on x86-64).
using Ref = long double;

template <class T>
T eps() {
  return std::numeric_limits<T>::epsilon();
}

/// A fixed-seed generator per test, so failures reproduce.
inline std::mt19937_64 make_rng(unsigned seed = 12345) { return std::mt19937_64(seed); }

/// Uniform random unit vector (normalised Gaussian).
template <class T, class G>
Eigen::Matrix<T, 3, 1> random_unit(G& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(g), n(g), n(g));
  return (v / v.norm()).cast<T>();
}

/// Uniform random vector with entries in [-s, s].
template <class T, int N, class G>
Eigen::Matrix<T, N, 1> random_vec(G& g, double s = 1.0) {
  std::uniform_real_distribution<double> u(-s, s);
  Eigen::Matrix<T, N, 1> v;
  for (int i = 0; i < N; ++i) v(i) = T(u(g));
  return v;
}

/// Relative error |a - b| / |b| (absolute when |b| = 0), measured in long double.
template <class DA, class DB>
Ref rel_err(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  const auto ar = a.template cast<Ref>().eval();
  const auto br = b.template cast<Ref>().eval();
  const Ref nb = br.norm();
  const Ref d = (ar - br).norm();
  return nb > 0 ? d / nb : d;
}

/// Max absolute entry difference, in long double.
template <class DA, class DB>
Ref max_abs_diff(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  return (a.template cast<Ref>() - b.template cast<Ref>()).cwiseAbs().maxCoeff();
}

/// Central-difference Jacobian of f: R^N -> R^M at x, with step h, evaluated in the
/// scalar of x (use long double for a reference well below double's rounding).
template <int M, int N, class S, class F>
Eigen::Matrix<S, M, N> numeric_jacobian(F&& f, const Eigen::Matrix<S, N, 1>& x, S h) {
  Eigen::Matrix<S, M, N> j;
  for (int i = 0; i < N; ++i) {
    Eigen::Matrix<S, N, 1> xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    j.col(i) = (f(xp) - f(xm)) / (S(2) * h);
  }
  return j;
}

/// The 24 rotations of the cube: the signed permutation matrices with det +1. Their
/// entries are exact, and every tie of Shepperd's pivot (1 + tr R against 1 + 2 R_ii - tr R)
/// occurs among them: the identity, half turns about an axis (one pivot) or a face diagonal
/// (two equal pivots), and third turns about a body diagonal (all four equal).
template <class T>
std::vector<Eigen::Matrix<T, 3, 3>> cube_rotations() {
  std::vector<Eigen::Matrix<T, 3, 3>> out;
  int perm[3] = {0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix<T, 3, 3> m = Eigen::Matrix<T, 3, 3>::Zero();
      for (int i = 0; i < 3; ++i) m(i, perm[i]) = (signs >> i) & 1 ? T(-1) : T(1);
      const T det = m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
                    m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
                    m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
      if (det > T(0)) out.push_back(m);
    }
  } while (std::next_permutation(perm, perm + 3));
  return out;
}

/// Step of a long double central difference: cbrt(eps) balances the O(h^2) truncation and
/// the O(eps/h) rounding, leaving an error near eps_ld^(2/3) = 2e-13 (about 1000 double
/// eps): tolerances of tests that use it allow 1e-11 on top of the scalar's own rounding.
inline Ref ref_step() { return std::cbrt(std::numeric_limits<Ref>::epsilon()); }

}  // namespace rigid_test

namespace rigid_test {

/// Asserts that f() throws E and that the message contains `needle` (the error names its
/// problem), returning the message for further checks.
template <class E, class F>
std::string expect_throws_with(F&& f, const std::string& needle) {
  try {
    f();
  } catch (const E& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(needle), std::string::npos) << "message: " << what;
    return what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw the wrong exception type: " << e.what();
    return {};
  }
  ADD_FAILURE() << "did not throw; expected a message containing '" << needle << "'";
  return {};
}

/// Runs f and checks that it throws std::invalid_argument whose message contains each of
/// `parts`.
template <class F>
void expect_invalid_argument(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const auto& p : parts)
      EXPECT_NE(what.find(p), std::string::npos) << "message '" << what << "' lacks '" << p << "'";
  } catch (...) {
    ADD_FAILURE() << "threw something other than std::invalid_argument";
  }
}

/// hat of a 3-vector in long double, written out from the conventions (not the library's).
inline Eigen::Matrix<Ref, 3, 3> skew(const Eigen::Matrix<Ref, 3, 1>& a) {
  Eigen::Matrix<Ref, 3, 3> m;
  m << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
  return m;
}

/// The homogeneous matrix of the pose stored in `g` (any scalar: 7 scalars qx, qy, qz, qw,
/// tx, ty, tz), in long double, from the quaternion normalised in long double:
/// R = I + 2 w hat(u) + 2 hat(u)^2 for (w, u) unit.
template <class G>
Eigen::Matrix<Ref, 4, 4> pose_matrix_ref(const G& g) {
  const auto* d = g.data();
  Eigen::Matrix<Ref, 4, 1> q;
  q << Ref(d[0]), Ref(d[1]), Ref(d[2]), Ref(d[3]);
  q /= std::sqrt(q.squaredNorm());
  const Eigen::Matrix<Ref, 3, 3> u = skew(q.head<3>());
  Eigen::Matrix<Ref, 4, 4> m = Eigen::Matrix<Ref, 4, 4>::Identity();
  m.topLeftCorner<3, 3>() += 2 * q(3) * u + 2 * u * u;
  m.topRightCorner<3, 1>() = Eigen::Matrix<Ref, 3, 1>(Ref(d[4]), Ref(d[5]), Ref(d[6]));
  return m;
}

/// One row of a reference-data CSV: its first field as text, the others as numbers.
struct CsvRow {
  std::string key;
  std::vector<double> values;
};

/// The rows of a reference-data CSV after its header line (empty lines skipped); no rows when
/// the file cannot be read.
inline std::vector<CsvRow> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<CsvRow> rows;
  std::string line;
  if (!std::getline(in, line)) return rows;  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    CsvRow row;
    std::string tok;
    std::getline(ss, row.key, ',');
    while (std::getline(ss, tok, ',')) row.values.push_back(std::stod(tok));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace rigid_test
