// Euler-angle kernels against Eigen's own code for the same job: angles -> matrix and
// angles -> quaternion (a product of three AngleAxis), matrix -> angles
// (R.eulerAngles(a0, a1, a2)) and quaternion -> angles (q.toRotationMatrix().eulerAngles).
// Names `euler/zxy_to_matrix/rigid` (double) and `eulerf/...` (float). All 12 sequences run
// in double; float runs Z-X-Y (the headline), Z-Y-X (aerospace) and Z-Y-Z (proper). The rate
// maps (body rate matrix E_b, rates from a body angular velocity) run for Z-X-Y and Z-Y-Z
// against stand-ins written with Eigen: E_b's columns from AngleAxis matrices, and
// E_b.inverse() * w_b.
#include <Eigen/Geometry>
#include <cctype>
#include <random>
#include <rigid/euler.hpp>
#include <string>
#include <vector>

#include "common.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::convert;
using rigid_bench::group;
using rigid_bench::make_batch;
using rigid_bench::run_map;
using rigid_bench::run_zip;
using rigid_bench::target_for;

template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using M3 = Eigen::Matrix<T, 3, 3>;

/// Angles in sequence order: al, ga uniform in (-pi, pi); be uniform in (-pi/2, pi/2)
/// (Tait-Bryan) or (0, pi) (proper). Drawn in double and cast.
template <class T, bool Proper>
const std::vector<V3<T>>& angles() {
  static const auto v = make_batch([](std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double p = rigid::pi<double>();
    const double be = Proper ? 0.5 * p * (1.0 + u(g)) : 0.5 * p * u(g);
    return V3<T>(static_cast<T>(p * u(g)), static_cast<T>(be), static_cast<T>(p * u(g)));
  });
  return v;
}
template <class T>
const std::vector<rigid::SO3<T>>& rotations() {
  static const auto v =
      convert(make_batch([](std::mt19937_64& g) { return rigid::SO3d::random(g); }),
              [](const rigid::SO3d& r) { return r.cast<T>(); });
  return v;
}
template <class T>
const std::vector<V3<T>>& rates() {
  static const auto v = make_batch([](std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    return V3<T>(static_cast<T>(u(g)), static_cast<T>(u(g)), static_cast<T>(u(g)));
  });
  return v;
}

/// Eigen's composition R_A0(al) R_A1(be) R_A2(ga) of three AngleAxis (a quaternion product).
template <class E, class T = typename E::Scalar>
Eigen::Quaternion<T> eigen_quaternion(const V3<T>& a) {
  return Eigen::AngleAxis<T>(a[0], V3<T>::Unit(E::axis0)) *
         Eigen::AngleAxis<T>(a[1], V3<T>::Unit(E::axis1)) *
         Eigen::AngleAxis<T>(a[2], V3<T>::Unit(E::axis2));
}
/// Stand-in for E_b: columns R_A2(ga)^T R_A1(be)^T e_A0, R_A2(ga)^T e_A1, e_A2.
template <class E, class T = typename E::Scalar>
M3<T> eigen_body_rate_matrix(const V3<T>& a) {
  const M3<T> r2t = Eigen::AngleAxis<T>(a[2], V3<T>::Unit(E::axis2)).toRotationMatrix().transpose();
  const M3<T> r1t = Eigen::AngleAxis<T>(a[1], V3<T>::Unit(E::axis1)).toRotationMatrix().transpose();
  M3<T> m;
  m.col(0) = r2t * (r1t * V3<T>::Unit(E::axis0));
  m.col(1) = r2t * V3<T>::Unit(E::axis1);
  m.col(2) = V3<T>::Unit(E::axis2);
  return m;
}

/// "zxy" for EulerZXY.
template <class E>
std::string lower_name() {
  std::string n = E::name();
  for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return n;
}

/// The four conversions of sequence E; `targets` (to_matrix, to_quaternion, from_matrix,
/// from_quaternion) are the double targets, or all 0.
template <class E>
void register_conversions(const double (&targets)[4] = {0, 0, 0, 0}) {
  using T = typename E::Scalar;
  constexpr bool proper = E::is_proper;
  constexpr int a0 = E::axis0, a1 = E::axis1, a2 = E::axis2;
  const std::string g = group<T>("euler") + "/", n = lower_name<E>();

  add(
      g + n + "_to_matrix/rigid",
      [](benchmark::State& s) {
        run_map(s, angles<T, proper>(),
                [](const V3<T>& a) { return E(a[0], a[1], a[2]).matrix(); });
      },
      target_for<T>(targets[0]));
  add(g + n + "_to_matrix/eigen", [](benchmark::State& s) {
    run_map(s, angles<T, proper>(),
            [](const V3<T>& a) { return eigen_quaternion<E>(a).toRotationMatrix(); });
  });

  add(
      g + n + "_to_quaternion/rigid",
      [](benchmark::State& s) {
        run_map(s, angles<T, proper>(),
                [](const V3<T>& a) { return E(a[0], a[1], a[2]).to_quaternion(); });
      },
      target_for<T>(targets[1]));
  add(g + n + "_to_quaternion/eigen", [](benchmark::State& s) {
    run_map(s, angles<T, proper>(), [](const V3<T>& a) { return eigen_quaternion<E>(a); });
  });

  // The validating factory (orthonormality and determinant checks included).
  add(
      g + "matrix_to_" + n + "/rigid",
      [](benchmark::State& s) {
        const auto in = convert(rotations<T>(), [](const rigid::SO3<T>& r) { return r.matrix(); });
        run_map(s, in, [](const M3<T>& r) { return E::from_matrix(r).angles(); });
      },
      target_for<T>(targets[2]));
  add(g + "matrix_to_" + n + "/eigen", [](benchmark::State& s) {
    const auto in = convert(rotations<T>(), [](const rigid::SO3<T>& r) { return r.matrix(); });
    run_map(s, in, [](const M3<T>& r) { return V3<T>(r.eulerAngles(a0, a1, a2)); });
  });

  add(
      g + "quaternion_to_" + n + "/rigid",
      [](benchmark::State& s) {
        const auto in = convert(rotations<T>(),
                                [](const rigid::SO3<T>& r) { return r.quaternion().to_eigen(); });
        run_map(s, in,
                [](const Eigen::Quaternion<T>& q) { return E::from_quaternion(q).angles(); });
      },
      target_for<T>(targets[3]));
  add(g + "quaternion_to_" + n + "/eigen", [](benchmark::State& s) {
    const auto in =
        convert(rotations<T>(), [](const rigid::SO3<T>& r) { return r.quaternion().to_eigen(); });
    run_map(s, in, [](const Eigen::Quaternion<T>& q) {
      return V3<T>(q.toRotationMatrix().eulerAngles(a0, a1, a2));
    });
  });
}

/// The body rate map of sequence E and its inverse.
template <class E>
void register_rates() {
  using T = typename E::Scalar;
  constexpr bool proper = E::is_proper;
  const std::string g = group<T>("euler") + "/", n = lower_name<E>();
  const auto eulers = [] {
    return convert(angles<T, proper>(), [](const V3<T>& a) { return E(a[0], a[1], a[2]); });
  };
  add(g + n + "_body_rate_matrix/rigid", [eulers](benchmark::State& s) {
    run_map(s, eulers(), [](const E& e) { return e.body_rate_matrix(); });
  });
  add(g + n + "_body_rate_matrix/eigen", [](benchmark::State& s) {
    run_map(s, angles<T, proper>(), [](const V3<T>& a) { return eigen_body_rate_matrix<E>(a); });
  });
  add(g + n + "_rates_from_body/rigid", [eulers](benchmark::State& s) {
    run_zip(s, eulers(), rates<T>(),
            [](const E& e, const V3<T>& w) { return e.angle_rates_from_body(w); });
  });
  add(g + n + "_rates_from_body/eigen", [](benchmark::State& s) {
    run_zip(s, angles<T, proper>(), rates<T>(), [](const V3<T>& a, const V3<T>& w) {
      return V3<T>(eigen_body_rate_matrix<E>(a).inverse() * w);
    });
  });
}

[[maybe_unused]] const bool registered = [] {
  using namespace rigid;
  register_conversions<EulerZXYd>({2.5, 1.2, 1.2, 1.5});
  register_conversions<EulerZYXd>();
  register_conversions<EulerXYZd>();
  register_conversions<EulerXZYd>();
  register_conversions<EulerYXZd>();
  register_conversions<EulerYZXd>();
  register_conversions<EulerZYZd>();
  register_conversions<EulerZXZd>();
  register_conversions<EulerXYXd>();
  register_conversions<EulerXZXd>();
  register_conversions<EulerYXYd>();
  register_conversions<EulerYZYd>();
  register_conversions<EulerZXYf>();
  register_conversions<EulerZYXf>();
  register_conversions<EulerZYZf>();
  register_rates<EulerZXYd>();
  register_rates<EulerZYZd>();
  register_rates<EulerZXYf>();
  register_rates<EulerZYZf>();
  return true;
}();

}  // namespace
