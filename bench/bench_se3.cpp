// SE3 benchmarks, double (`se3/...`) and float (`se3f/...`): rigid::SE3 against Eigen's
// Isometry3 (compose, inverse, transform points, matrix) and, where Eigen has no such
// operation, against a documented stand-in: the SO3 exp/log baselines
// (Quaternion(AngleAxis(...)), AngleAxis(q)) for the full SE3 exp and log (IMPL
// eigen_so3_exp / eigen_so3_log: a cheaper job, so ratios below 1 are expected), the adjoint
// written with Eigen blocks, and slerp + lerp (a different, cheaper path than the screw
// motion) for interpolate. Every kernel maps a batch of kBatch inputs to kBatch outputs;
// rigid and its baseline see the same inputs.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <rigid/rigid.hpp>
#include <utility>
#include <vector>

#include "common.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::convert;
using rigid_bench::group;
using rigid_bench::kBatch;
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
using Iso = Eigen::Transform<T, 3, Eigen::Isometry>;
/// The pose as an Eigen user keeps it when not as an Isometry: quaternion and translation.
template <class T>
using QT = std::pair<Eigen::Quaternion<T>, V3<T>>;

/// Two independent batches of poses (uniform rotation, translation in [-2, 2]^3), drawn in
/// double and cast, so that float and double see the same poses.
template <class T>
const std::vector<rigid::SE3<T>>& poses(int which) {
  auto pose = [](std::mt19937_64& g) { return rigid::SE3d::random(g, 2.0); };
  static const auto a = make_batch(pose);
  static const auto b = make_batch(pose);
  static const auto ta = convert(a, [](const rigid::SE3d& p) { return p.cast<T>(); });
  static const auto tb = convert(b, [](const rigid::SE3d& p) { return p.cast<T>(); });
  return which == 0 ? ta : tb;
}
/// kPool batches of pose matrices (as poses(), from their own generator) for the from_matrix
/// pairs (see kPool).
template <class T>
const std::vector<rigid::Matrix4<T>>& matrix_pool() {
  static const auto v = [] {
    std::mt19937_64 g(8);
    std::vector<rigid::Matrix4<T>> m;
    for (std::size_t i = 0; i < rigid_bench::kPool * kBatch; ++i)
      m.push_back(rigid::SE3d::random(g, 2.0).cast<T>().matrix());
    return m;
  }();
  return v;
}
template <class T>
std::vector<Iso<T>> isometries(int which) {
  return convert(poses<T>(which), [](const rigid::SE3<T>& p) { return p.to_isometry(); });
}
template <class T>
std::vector<QT<T>> quaternion_translations(int which) {
  return convert(poses<T>(which), [](const rigid::SE3<T>& p) {
    return QT<T>(p.quaternion().to_eigen(), V3<T>(p.translation()));
  });
}

template <class T>
const std::vector<V3<T>>& points() {
  static const auto v = make_batch([](std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    return V3<T>(static_cast<T>(u(g)), static_cast<T>(u(g)), static_cast<T>(u(g)));
  });
  return v;
}

/// Twists (v, w) with v in [-1, 1]^3 and w of uniformly random direction and angle in
/// (1e-3, 3.14).
template <class T>
const std::vector<rigid::Vector6<T>>& twists() {
  static const auto v = make_batch([](std::mt19937_64& g) {
    std::normal_distribution<double> n(0.0, 1.0);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_real_distribution<double> angle(1e-3, 3.14);
    Eigen::Vector3d axis(n(g), n(g), n(g));
    axis.normalize();
    rigid::Vector6<double> xi;
    xi << u(g), u(g), u(g), angle(g) * axis;
    return rigid::Vector6<T>(xi.cast<T>());
  });
  return v;
}

template <class T>
const std::vector<T>& fractions() {
  static const auto v = make_batch([](std::mt19937_64& g) {
    return static_cast<T>(std::uniform_real_distribution<double>(0.0, 1.0)(g));
  });
  return v;
}

/// The same 1024 points (columns of a 3xN matrix) for both kernels.
template <class T>
Eigen::Matrix<T, 3, Eigen::Dynamic> point_cloud() {
  const auto& p = points<T>();
  Eigen::Matrix<T, 3, Eigen::Dynamic> m(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = p[i];
  return m;
}
/// Runs `f(points, out)` on the 3xN cloud for every iteration and records points/s.
template <class T, class F>
void run_cloud(benchmark::State& state, F&& f) {
  const Eigen::Matrix<T, 3, Eigen::Dynamic> in = point_cloud<T>();
  Eigen::Matrix<T, 3, Eigen::Dynamic> out(3, in.cols());
  for (auto _ : state) {
    f(in, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * in.cols());
}

template <class T>
M3<T> eigen_hat(const V3<T>& w) {
  M3<T> k;
  k << T(0), -w.z(), w.y(), w.z(), T(0), -w.x(), -w.y(), w.x(), T(0);
  return k;
}

template <class T>
void register_se3() {
  using P = rigid::SE3<T>;
  using Cloud = Eigen::Matrix<T, 3, Eigen::Dynamic>;
  using Xi = rigid::Vector6<T>;
  using EQ = Eigen::Quaternion<T>;
  const std::string g = group<T>("se3");

  add(
      g + "/compose/rigid",
      [](benchmark::State& s) {
        run_zip(s, poses<T>(0), poses<T>(1), [](const P& x, const P& y) { return x * y; });
      },
      target_for<T>(2.0));
  add(g + "/compose/eigen", [](benchmark::State& s) {
    run_zip(s, isometries<T>(0), isometries<T>(1),
            [](const Iso<T>& x, const Iso<T>& y) { return Iso<T>(x * y); });
  });

  add(g + "/inverse/rigid",
      [](benchmark::State& s) { run_map(s, poses<T>(0), [](const P& x) { return x.inverse(); }); });
  add(g + "/inverse/eigen", [](benchmark::State& s) {
    run_map(s, isometries<T>(0),
            [](const Iso<T>& x) { return Iso<T>(x.inverse(Eigen::Isometry)); });
  });

  add(
      g + "/transform_point/rigid",
      [](benchmark::State& s) {
        run_zip(s, poses<T>(0), points<T>(),
                [](const P& x, const V3<T>& p) { return V3<T>(x * p); });
      },
      target_for<T>(0.6));
  add(g + "/transform_point/eigen", [](benchmark::State& s) {
    run_zip(s, isometries<T>(0), points<T>(),
            [](const Iso<T>& x, const V3<T>& p) { return V3<T>(x * p); });
  });

  add(
      g + "/transform_points_one_pose/rigid",
      [](benchmark::State& s) {
        const P pose = poses<T>(0).front();
        run_cloud<T>(s, [&pose](const Cloud& in, Cloud& out) { pose.transform_points(in, out); });
      },
      target_for<T>(1.0));
  add(g + "/transform_points_one_pose/eigen", [](benchmark::State& s) {
    const Iso<T> pose = poses<T>(0).front().to_isometry();
    run_cloud<T>(s, [&pose](const Cloud& in, Cloud& out) {
      for (Eigen::Index i = 0; i < in.cols(); ++i) out.col(i) = pose * in.col(i);
    });
  });
  // Eigen's own batch product Isometry3 * Matrix3X, for reference.
  add(g + "/transform_points_one_pose/eigen_batch", [](benchmark::State& s) {
    const Iso<T> pose = poses<T>(0).front().to_isometry();
    run_cloud<T>(s, [&pose](const Cloud& in, Cloud& out) { out.noalias() = pose * in; });
  });

  add(
      g + "/exp/rigid",
      [](benchmark::State& s) { run_map(s, twists<T>(), [](const Xi& x) { return P::exp(x); }); },
      target_for<T>(1.0 / 2.5));
  add(g + "/exp/eigen_so3_exp", [](benchmark::State& s) {
    const auto w = convert(twists<T>(), [](const Xi& x) { return V3<T>(x.template tail<3>()); });
    run_map(s, w, [](const V3<T>& v) {
      const T n = v.norm();
      return EQ(Eigen::AngleAxis<T>(n, v / n));
    });
  });

  add(
      g + "/log/rigid",
      [](benchmark::State& s) { run_map(s, poses<T>(0), [](const P& x) { return x.log(); }); },
      target_for<T>(1.0 / 2.5));
  add(g + "/log/eigen_so3_log", [](benchmark::State& s) {
    const auto q = convert(poses<T>(0), [](const P& x) { return x.quaternion().to_eigen(); });
    run_map(s, q, [](const EQ& x) {
      const Eigen::AngleAxis<T> aa(x);
      return V3<T>(aa.angle() * aa.axis());
    });
  });

  // The 4x4 homogeneous matrix, against Eigen's (Translation * Quaternion).matrix().
  add(g + "/matrix/rigid",
      [](benchmark::State& s) { run_map(s, poses<T>(0), [](const P& x) { return x.matrix(); }); });
  add(g + "/matrix/eigen", [](benchmark::State& s) {
    run_map(s, quaternion_translations<T>(0), [](const QT<T>& x) {
      return Iso<T>(Eigen::Translation<T, 3>(x.second) * x.first).matrix();
    });
  });

  // The validating factory against Eigen's unvalidated Quaternion(R) and translation copy;
  // from_matrix_unchecked is the like-for-like pair. Over kPool batches (see kPool): Eigen's
  // Quaternion(R) branches on the data.
  auto eigen_pose = [](const rigid::Matrix4<T>& x) {
    return QT<T>(EQ(M3<T>(x.template topLeftCorner<3, 3>())),
                 V3<T>(x.template topRightCorner<3, 1>()));
  };
  add(g + "/from_matrix/rigid", [](benchmark::State& s) {
    run_map_pool(s, matrix_pool<T>(), [](const rigid::Matrix4<T>& x) { return P::from_matrix(x); });
  });
  add(g + "/from_matrix/eigen",
      [eigen_pose](benchmark::State& s) { run_map_pool(s, matrix_pool<T>(), eigen_pose); });
  add(g + "/from_matrix_unchecked/rigid", [](benchmark::State& s) {
    run_map_pool(s, matrix_pool<T>(),
                 [](const rigid::Matrix4<T>& x) { return P::from_matrix_unchecked(x); });
  });
  add(g + "/from_matrix_unchecked/eigen",
      [eigen_pose](benchmark::State& s) { run_map_pool(s, matrix_pool<T>(), eigen_pose); });

  // Stand-in (Eigen has no SE3 adjoint): [[R, hat(t) R], [0, R]] with Eigen blocks.
  add(g + "/adjoint/rigid",
      [](benchmark::State& s) { run_map(s, poses<T>(0), [](const P& x) { return x.adjoint(); }); });
  add(g + "/adjoint/eigen", [](benchmark::State& s) {
    run_map(s, quaternion_translations<T>(0), [](const QT<T>& x) {
      const M3<T> r = x.first.toRotationMatrix();
      rigid::Matrix6<T> m;
      m << r, eigen_hat<T>(x.second) * r, M3<T>::Zero(), r;
      return m;
    });
  });
  // Stand-in: Ad_T xi = (R v + t x R w, R w) with Eigen's quaternion rotation.
  add(g + "/apply_adjoint/rigid", [](benchmark::State& s) {
    run_zip(s, poses<T>(0), twists<T>(),
            [](const P& x, const Xi& xi) { return x.apply_adjoint(xi); });
  });
  add(g + "/apply_adjoint/eigen", [](benchmark::State& s) {
    run_zip(s, quaternion_translations<T>(0), twists<T>(), [](const QT<T>& x, const Xi& xi) {
      const V3<T> rw = x.first * V3<T>(xi.template tail<3>());
      Xi out;  // halves by fixed-size blocks (the comma initializer: GCC 12 -Warray-bounds)
      out.template head<3>() = x.first * V3<T>(xi.template head<3>()) + x.second.cross(rw);
      out.template tail<3>() = rw;
      return out;
    });
  });

  // Screw interpolation a exp(t log(a^-1 b)) against the stand-in Eigen users write: slerp
  // of the rotations and lerp of the translations (another, cheaper path between the poses).
  add(g + "/interpolate/rigid", [](benchmark::State& s) {
    run_zip3(s, poses<T>(0), poses<T>(1), fractions<T>(),
             [](const P& a, const P& b, T t) { return rigid::interpolate(a, b, t); });
  });
  add(g + "/interpolate/eigen", [](benchmark::State& s) {
    run_zip3(s, quaternion_translations<T>(0), quaternion_translations<T>(1), fractions<T>(),
             [](const QT<T>& a, const QT<T>& b, T t) {
               return QT<T>(a.first.slerp(t, b.first), a.second + t * (b.second - a.second));
             });
  });
}

[[maybe_unused]] const bool registered = [] {
  rigid_bench::for_float_and_double([](auto tag) { register_se3<typename decltype(tag)::type>(); });
  return true;
}();

}  // namespace
