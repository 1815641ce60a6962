// Quaternion and SO3 kernels against Eigen's own Quaternion/AngleAxis code for the same job,
// for double (`quat/...`, `so3/...`) and float (`quatf/...`, `so3f/...`). Where Eigen has
// no such operation (quaternion exp/log, the SO3 Jacobians) the baseline is the textbook
// closed form written with Eigen's types and std::sin/cos: the code a user would otherwise
// write; its IMPL is still `eigen` and the stand-in is named in the comment above it.
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "common.hpp"
#include "rigid/so3.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::convert;
using rigid_bench::group;
using rigid_bench::make_batch;
using rigid_bench::run_map;
using rigid_bench::run_map_pool;
using rigid_bench::run_zip;
using rigid_bench::run_zip3;
using rigid_bench::target_for;

template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using M3 = Eigen::Matrix<T, 3, 3>;
template <class T>
using EQ = Eigen::Quaternion<T>;

/// Two independent batches of uniform rotations (drawn in double, then cast: float and
/// double see the same rotations).
template <class T>
const std::vector<rigid::SO3<T>>& rotations(int which) {
  static const auto a = make_batch([](auto& g) { return rigid::SO3d::random(g); });
  static const auto b = make_batch([](auto& g) { return rigid::SO3d::random(g); });
  static const auto ta = convert(a, [](const rigid::SO3d& r) { return r.cast<T>(); });
  static const auto tb = convert(b, [](const rigid::SO3d& r) { return r.cast<T>(); });
  return which == 0 ? ta : tb;
}
template <class T>
std::vector<EQ<T>> eigen_quaternions(int which) {
  return convert(rotations<T>(which),
                 [](const rigid::SO3<T>& r) { return r.quaternion().to_eigen(); });
}
template <class T>
std::vector<rigid::Quaternion<T>> quaternions(int which) {
  return convert(rotations<T>(which), [](const rigid::SO3<T>& r) { return r.quaternion(); });
}
/// Quaternions of norm in [0.5, 2] (inputs of the normalising kernels).
template <class T>
std::vector<EQ<T>> scaled_eigen_quaternions() {
  std::uniform_real_distribution<double> u(0.5, 2.0);
  return convert(eigen_quaternions<T>(0), [&u](const EQ<T>& q) {
    return EQ<T>(q.coeffs() * static_cast<T>(u(rigid_bench::rng())));
  });
}
/// Rotation vectors of uniform rotations: angle in [0, pi], uniform axis.
template <class T>
const std::vector<V3<T>>& tangents() {
  static const auto v = convert(rotations<T>(0), [](const rigid::SO3<T>& r) { return r.log(); });
  return v;
}
template <class T>
const std::vector<V3<T>>& points() {
  static const auto v = make_batch([](auto& g) {
    std::uniform_real_distribution<double> u(-10, 10);
    return V3<T>(static_cast<T>(u(g)), static_cast<T>(u(g)), static_cast<T>(u(g)));
  });
  return v;
}
/// Interpolation parameters uniform in [0, 1].
template <class T>
const std::vector<T>& fractions() {
  static const auto v = make_batch(
      [](auto& g) { return static_cast<T>(std::uniform_real_distribution<double>(0.0, 1.0)(g)); });
  return v;
}
template <class T>
std::vector<M3<T>> matrices() {
  return convert(rotations<T>(0), [](const rigid::SO3<T>& r) { return r.matrix(); });
}
/// kPool batches of uniform rotation matrices for the from_matrix pairs (see kPool); their
/// own generator, so the other inputs stay as they were.
template <class T>
const std::vector<M3<T>>& matrix_pool() {
  static const auto v = [] {
    std::mt19937_64 g(7);
    std::vector<M3<T>> m;
    for (std::size_t i = 0; i < rigid_bench::kPool * rigid_bench::kBatch; ++i)
      m.push_back(rigid::SO3d::random(g).cast<T>().matrix());
    return m;
  }();
  return v;
}

template <class T>
M3<T> eigen_hat(const V3<T>& w) {
  M3<T> k;
  k << T(0), -w.z(), w.y(), w.z(), T(0), -w.x(), -w.y(), w.x(), T(0);
  return k;
}
/// Stand-in for J_l(w): I + ((1 - cos t)/t^2) hat(w) + ((t - sin t)/t^3) hat(w)^2, t = |w| > 0.
template <class T>
M3<T> eigen_left_jacobian(const V3<T>& w) {
  const T t = w.norm();
  const M3<T> k = eigen_hat(w);
  return M3<T>::Identity() + ((T(1) - std::cos(t)) / (t * t)) * k +
         ((t - std::sin(t)) / (t * t * t)) * (k * k);
}
/// Stand-in for J_l(w)^-1: I - hat(w)/2 + (1/t^2 - (1 + cos t)/(2 t sin t)) hat(w)^2.
template <class T>
M3<T> eigen_left_jacobian_inverse(const V3<T>& w) {
  const T t = w.norm();
  const M3<T> k = eigen_hat(w);
  return M3<T>::Identity() - k / T(2) +
         (T(1) / (t * t) - (T(1) + std::cos(t)) / (T(2) * t * std::sin(t))) * (k * k);
}

template <class T>
void register_quaternion() {
  using Q = rigid::Quaternion<T>;
  const std::string g = group<T>("quat");
  add(g + "/multiply/rigid", [](benchmark::State& s) {
    run_zip(s, quaternions<T>(0), quaternions<T>(1), [](const Q& a, const Q& b) { return a * b; });
  });
  add(g + "/multiply/eigen", [](benchmark::State& s) {
    run_zip(s, eigen_quaternions<T>(0), eigen_quaternions<T>(1),
            [](const EQ<T>& a, const EQ<T>& b) { return EQ<T>(a * b); });
  });
  add(g + "/rotate/rigid", [](benchmark::State& s) {
    run_zip(s, quaternions<T>(0), points<T>(),
            [](const Q& q, const V3<T>& p) { return q.rotate(p); });
  });
  add(g + "/rotate/eigen", [](benchmark::State& s) {
    run_zip(s, eigen_quaternions<T>(0), points<T>(),
            [](const EQ<T>& q, const V3<T>& p) { return V3<T>(q * p); });
  });
  add(g + "/normalized/rigid", [](benchmark::State& s) {
    const auto in =
        convert(scaled_eigen_quaternions<T>(), [](const EQ<T>& q) { return Q::from_eigen(q); });
    run_map(s, in, [](const Q& q) { return q.normalized(); });
  });
  add(g + "/normalized/eigen", [](benchmark::State& s) {
    run_map(s, scaled_eigen_quaternions<T>(), [](const EQ<T>& q) { return q.normalized(); });
  });
  add(g + "/inverse/rigid", [](benchmark::State& s) {
    const auto in =
        convert(scaled_eigen_quaternions<T>(), [](const EQ<T>& q) { return Q::from_eigen(q); });
    run_map(s, in, [](const Q& q) { return q.inverse(); });
  });
  add(g + "/inverse/eigen", [](benchmark::State& s) {
    run_map(s, scaled_eigen_quaternions<T>(), [](const EQ<T>& q) { return q.inverse(); });
  });
  // Stand-in (Eigen has no quaternion exp): e^w (cos |v|, sin |v| v/|v|).
  add(g + "/exp/rigid", [](benchmark::State& s) {
    const auto in = convert(
        tangents<T>(), [](const V3<T>& v) { return Q::from_wxyz(T(0.1), v.x(), v.y(), v.z()); });
    run_map(s, in, [](const Q& q) { return q.exp(); });
  });
  add(g + "/exp/eigen", [](benchmark::State& s) {
    const auto in =
        convert(tangents<T>(), [](const V3<T>& v) { return EQ<T>(T(0.1), v.x(), v.y(), v.z()); });
    run_map(s, in, [](const EQ<T>& q) {
      const T n = q.vec().norm(), e = std::exp(q.w());
      EQ<T> out;
      out.w() = e * std::cos(n);
      out.vec() = (e * std::sin(n) / n) * q.vec();
      return out;
    });
  });
  // Stand-in (Eigen has no quaternion log): (log |q|, atan2(|v|, w) v/|v|).
  add(g + "/log/rigid", [](benchmark::State& s) {
    const auto in =
        convert(scaled_eigen_quaternions<T>(), [](const EQ<T>& q) { return Q::from_eigen(q); });
    run_map(s, in, [](const Q& q) { return q.log(); });
  });
  add(g + "/log/eigen", [](benchmark::State& s) {
    run_map(s, scaled_eigen_quaternions<T>(), [](const EQ<T>& q) {
      const T vn = q.vec().norm();
      EQ<T> out;
      out.w() = std::log(q.norm());
      out.vec() = (std::atan2(vn, q.w()) / vn) * q.vec();
      return out;
    });
  });
  add(g + "/slerp/rigid", [](benchmark::State& s) {
    run_zip3(s, quaternions<T>(0), quaternions<T>(1), fractions<T>(),
             [](const Q& a, const Q& b, T t) { return slerp(a, b, t); });
  });
  add(g + "/slerp/eigen", [](benchmark::State& s) {
    run_zip3(s, eigen_quaternions<T>(0), eigen_quaternions<T>(1), fractions<T>(),
             [](const EQ<T>& a, const EQ<T>& b, T t) { return a.slerp(t, b); });
  });
}

template <class T>
void register_so3() {
  using R = rigid::SO3<T>;
  const std::string g = group<T>("so3");
  add(
      g + "/compose/rigid",
      [](benchmark::State& s) {
        run_zip(s, rotations<T>(0), rotations<T>(1), [](const R& a, const R& b) { return a * b; });
      },
      target_for<T>(1.0));
  add(g + "/compose/eigen", [](benchmark::State& s) {
    run_zip(s, eigen_quaternions<T>(0), eigen_quaternions<T>(1),
            [](const EQ<T>& x, const EQ<T>& y) { return EQ<T>(x * y); });
  });

  // For a unit quaternion Eigen's inverse() divides by |q|^2; conjugate() is what an Eigen
  // user writes for a rotation.
  add(g + "/inverse/rigid", [](benchmark::State& s) {
    run_map(s, rotations<T>(0), [](const R& r) { return r.inverse(); });
  });
  add(g + "/inverse/eigen", [](benchmark::State& s) {
    run_map(s, eigen_quaternions<T>(0), [](const EQ<T>& q) { return q.conjugate(); });
  });

  add(
      g + "/rotate/rigid",
      [](benchmark::State& s) {
        run_zip(s, rotations<T>(0), points<T>(),
                [](const R& r, const V3<T>& p) { return V3<T>(r * p); });
      },
      target_for<T>(1.0));
  add(g + "/rotate/eigen", [](benchmark::State& s) {
    run_zip(s, eigen_quaternions<T>(0), points<T>(),
            [](const EQ<T>& r, const V3<T>& p) { return V3<T>(r * p); });
  });

  add(
      g + "/exp/rigid",
      [](benchmark::State& s) {
        run_map(s, tangents<T>(), [](const V3<T>& w) { return R::exp(w); });
      },
      target_for<T>(1.0));
  add(g + "/exp/eigen", [](benchmark::State& s) {
    run_map(s, tangents<T>(), [](const V3<T>& w) {
      const T t = w.norm();
      return EQ<T>(Eigen::AngleAxis<T>(t, w / t));
    });
  });

  add(
      g + "/log/rigid",
      [](benchmark::State& s) { run_map(s, rotations<T>(0), [](const R& r) { return r.log(); }); },
      target_for<T>(1.3));
  add(g + "/log/eigen", [](benchmark::State& s) {
    run_map(s, eigen_quaternions<T>(0), [](const EQ<T>& x) {
      const Eigen::AngleAxis<T> aa(x);
      return V3<T>(aa.angle() * aa.axis());
    });
  });

  add(g + "/axis_angle/rigid", [](benchmark::State& s) {
    run_map(s, rotations<T>(0), [](const R& r) {
      const auto aa = r.axis_angle();
      return Eigen::Matrix<T, 4, 1>(aa.axis.x(), aa.axis.y(), aa.axis.z(), aa.angle);
    });
  });
  add(g + "/axis_angle/eigen", [](benchmark::State& s) {
    run_map(s, eigen_quaternions<T>(0), [](const EQ<T>& x) {
      const Eigen::AngleAxis<T> aa(x);
      return Eigen::Matrix<T, 4, 1>(aa.axis().x(), aa.axis().y(), aa.axis().z(), aa.angle());
    });
  });

  add(
      g + "/matrix/rigid",
      [](benchmark::State& s) {
        run_map(s, rotations<T>(0), [](const R& r) { return r.matrix(); });
      },
      target_for<T>(1.0));
  add(g + "/matrix/eigen", [](benchmark::State& s) {
    run_map(s, eigen_quaternions<T>(0), [](const EQ<T>& x) { return x.toRotationMatrix(); });
  });

  // The validating factory (orthonormality and determinant checks) against Eigen's
  // unvalidated conversion; from_matrix_unchecked below is the like-for-like pair.
  add(
      g + "/from_matrix/rigid",
      [](benchmark::State& s) {
        run_map_pool(s, matrix_pool<T>(), [](const M3<T>& r) { return R::from_matrix(r); });
      },
      target_for<T>(0.7));
  add(g + "/from_matrix/eigen", [](benchmark::State& s) {
    run_map_pool(s, matrix_pool<T>(), [](const M3<T>& r) { return EQ<T>(r); });
  });
  add(g + "/from_matrix_unchecked/rigid", [](benchmark::State& s) {
    run_map_pool(s, matrix_pool<T>(), [](const M3<T>& r) { return R::from_matrix_unchecked(r); });
  });
  add(g + "/from_matrix_unchecked/eigen", [](benchmark::State& s) {
    run_map_pool(s, matrix_pool<T>(), [](const M3<T>& r) { return EQ<T>(r); });
  });

  // A quaternion of any norm to a rotation (validated, normalised) against normalized().
  add(g + "/from_quaternion/rigid", [](benchmark::State& s) {
    const auto in = convert(scaled_eigen_quaternions<T>(),
                            [](const EQ<T>& q) { return rigid::Quaternion<T>::from_eigen(q); });
    run_map(s, in, [](const rigid::Quaternion<T>& q) { return R::from_quaternion(q); });
  });
  add(g + "/from_quaternion/eigen", [](benchmark::State& s) {
    run_map(s, scaled_eigen_quaternions<T>(), [](const EQ<T>& q) { return q.normalized(); });
  });

  // From an axis (unit here; rigid normalises and validates) and an angle.
  add(g + "/from_axis_angle/rigid", [](benchmark::State& s) {
    run_zip(s, points<T>(), fractions<T>(),
            [](const V3<T>& axis, T t) { return R::from_axis_angle(axis, T(3) * t); });
  });
  add(g + "/from_axis_angle/eigen", [](benchmark::State& s) {
    run_zip(s, points<T>(), fractions<T>(), [](const V3<T>& axis, T t) {
      return EQ<T>(Eigen::AngleAxis<T>(T(3) * t, axis.normalized()));
    });
  });
  // The minimal rotation between two directions, against Quaternion::FromTwoVectors.
  add(g + "/from_two_vectors/rigid", [](benchmark::State& s) {
    run_zip(s, points<T>(), tangents<T>(),
            [](const V3<T>& a, const V3<T>& b) { return R::from_two_vectors(a, b); });
  });
  add(g + "/from_two_vectors/eigen", [](benchmark::State& s) {
    run_zip(s, points<T>(), tangents<T>(),
            [](const V3<T>& a, const V3<T>& b) { return EQ<T>::FromTwoVectors(a, b); });
  });
  // Geodesic distance, against Quaternion::angularDistance.
  add(g + "/distance/rigid", [](benchmark::State& s) {
    run_zip(s, rotations<T>(0), rotations<T>(1),
            [](const R& a, const R& b) { return rigid::distance(a, b); });
  });
  add(g + "/distance/eigen", [](benchmark::State& s) {
    run_zip(s, eigen_quaternions<T>(0), eigen_quaternions<T>(1),
            [](const EQ<T>& a, const EQ<T>& b) { return a.angularDistance(b); });
  });

  // Rescaling drifted quaternions (|q| = 1 + 1e-4) to unit norm, in place for rigid.
  add(g + "/normalize/rigid", [](benchmark::State& s) {
    auto in = rotations<T>(0);
    for (auto& r : in) r.coeffs() *= T(1.0001);
    run_map(s, in, [](R r) {
      r.normalize();
      return r;
    });
  });
  add(g + "/normalize/eigen", [](benchmark::State& s) {
    const auto in = convert(eigen_quaternions<T>(0),
                            [](const EQ<T>& q) { return EQ<T>(q.coeffs() * T(1.0001)); });
    run_map(s, in, [](EQ<T> q) {
      q.normalize();
      return q;
    });
  });

  // Geodesic interpolation a exp(t log(a^-1 b)) against Eigen's slerp (the same curve).
  add(g + "/interpolate/rigid", [](benchmark::State& s) {
    run_zip3(s, rotations<T>(0), rotations<T>(1), fractions<T>(),
             [](const R& a, const R& b, T t) { return rigid::interpolate(a, b, t); });
  });
  add(g + "/interpolate/eigen", [](benchmark::State& s) {
    run_zip3(s, eigen_quaternions<T>(0), eigen_quaternions<T>(1), fractions<T>(),
             [](const EQ<T>& a, const EQ<T>& b, T t) { return a.slerp(t, b); });
  });

  // Stand-ins (Eigen has no SO3 Jacobians): the closed forms in eigen_left_jacobian*.
  add(g + "/left_jacobian/rigid", [](benchmark::State& s) {
    run_map(s, tangents<T>(), [](const V3<T>& w) { return R::left_jacobian(w); });
  });
  add(g + "/left_jacobian/eigen", [](benchmark::State& s) {
    run_map(s, tangents<T>(), [](const V3<T>& w) { return eigen_left_jacobian<T>(w); });
  });
  add(g + "/right_jacobian/rigid", [](benchmark::State& s) {
    run_map(s, tangents<T>(), [](const V3<T>& w) { return R::right_jacobian(w); });
  });
  add(g + "/right_jacobian/eigen", [](benchmark::State& s) {
    run_map(s, tangents<T>(), [](const V3<T>& w) { return eigen_left_jacobian<T>(V3<T>(-w)); });
  });
  add(g + "/left_jacobian_inverse/rigid", [](benchmark::State& s) {
    run_map(s, tangents<T>(), [](const V3<T>& w) { return R::left_jacobian_inverse(w); });
  });
  add(g + "/left_jacobian_inverse/eigen", [](benchmark::State& s) {
    run_map(s, tangents<T>(), [](const V3<T>& w) { return eigen_left_jacobian_inverse<T>(w); });
  });
}

[[maybe_unused]] const bool registered = [] {
  rigid_bench::for_float_and_double([](auto tag) {
    using T = typename decltype(tag)::type;
    register_quaternion<T>();
    register_so3<T>();
  });
  return true;
}();

}  // namespace
