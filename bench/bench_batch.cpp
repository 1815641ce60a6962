// The batch kernels (rigid/batch.hpp) against Eigen's scalar code for the same job in a loop
// over the same 1024 elements (for matrix -> quaternion, the same kPool batches of 1024 in
// turn: see rigid_bench::kPool): GROUP/KERNEL_batch/rigid next to GROUP/KERNEL_batch/eigen.
// Each iteration maps the whole batch; items/s count elements. The targets (double) are the
// required throughput ratios; kernels without a requirement carry none. Where Eigen has no such
// kernel (SE3 exp and log) the baseline is the documented stand-in of bench_se3.cpp: Eigen's
// SO3 part of the job alone (`eigen_so3_exp`, `eigen_so3_log`), a lower bound on what a full
// SE3 exp or log would cost; for SE2 the Isometry2 stand-ins of planar.hpp.
// Every kernel with an element-wise scalar API also has the baseline GROUP/KERNEL_batch/loop:
// rigid's own scalar API in a loop over the columns of the same arrays (the loop a user
// writes without rigid::batch), with the target 1.0 (the rigid entry's counter target_loop,
// see report.py): a batch kernel is never slower than that loop.
// GCC 12 with AVX-512 (-march=native here) flags _mm512_undefined_ps() inside the intrinsics
// that Eigen's float AngleAxis baselines inline as -Wmaybe-uninitialized (GCC bug 105593, fixed
// in GCC 13); before any include so that it covers the intrinsic headers.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "common.hpp"
#include "planar.hpp"
#include "rigid/batch.hpp"

namespace {

using rigid_bench::add;
using rigid_bench::group;
using rigid_bench::kBatch;
using rigid_bench::mark_targeted;
using rigid_bench::target_for;

template <class T, int K>
using Mat = Eigen::Matrix<T, K, Eigen::Dynamic>;
constexpr auto kN = static_cast<Eigen::Index>(kBatch);
constexpr auto kPoolCols = static_cast<Eigen::Index>(rigid_bench::kPool) * kN;

/// Runs `f()` (which maps the whole batch into `out`) every iteration; records kN items.
template <class Out, class F>
void run_batch(benchmark::State& state, Out& out, F&& f, Eigen::Index n = kN) {
  for (auto _ : state) {
    f();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
}

/// As run_batch over kPool batches (see rigid_bench::kPool): iteration k calls `f(c)` with
/// c = k mod kPool times kN, the first column of its batch, which it maps into `out`.
template <class Out, class F>
void run_pool(benchmark::State& state, Out& out, F&& f) {
  Eigen::Index first = 0;
  for (auto _ : state) {
    f(first);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    first = first + kN == kPoolCols ? 0 : first + kN;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(kN));
}

/// Registers the rigid entry of a batch kernel that has a `loop` baseline: `target` against
/// Eigen's code (0: none) and, as the counter target_loop, 1.0 against rigid's scalar loop
/// (both on the double entries only, as target_for).
template <class T, class F>
void add_batch(const std::string& name, F&& f, double target = 0.0) {
  if (target_for<T>(1.0) > 0.0) mark_targeted(name);
  add(
      name,
      [f = std::forward<F>(f)](benchmark::State& s) mutable {
        f(s);
        if (target_for<T>(1.0) > 0.0) s.counters["target_loop"] = target_for<T>(1.0);
      },
      target);
}

template <class T>
const Mat<T, 4>& quats(int which) {
  static const Mat<T, 4> q[2] = {[] {
                                   Mat<T, 4> m(4, kN);
                                   std::mt19937_64 g(1);
                                   for (Eigen::Index i = 0; i < kN; ++i)
                                     m.col(i) = rigid::SO3<T>::random(g).coeffs();
                                   return m;
                                 }(),
                                 [] {
                                   Mat<T, 4> m(4, kN);
                                   std::mt19937_64 g(2);
                                   for (Eigen::Index i = 0; i < kN; ++i)
                                     m.col(i) = rigid::SO3<T>::random(g).coeffs();
                                   return m;
                                 }()};
  return q[which];
}
template <class T>
std::vector<Eigen::Quaternion<T>> eigen_quats(int which) {
  const Mat<T, 4>& m = quats<T>(which);
  std::vector<Eigen::Quaternion<T>> v;
  for (Eigen::Index i = 0; i < m.cols(); ++i) v.emplace_back(m(3, i), m(0, i), m(1, i), m(2, i));
  return v;
}
/// Rotation vectors: the logs of the random rotations (|w| uniform in angle up to pi).
template <class T>
const Mat<T, 3>& rotvecs() {
  static const Mat<T, 3> w = [] {
    Mat<T, 3> m(3, kN);
    rigid::batch::log<rigid::SO3<T>>(quats<T>(0), m);
    return m;
  }();
  return w;
}
template <class T>
Mat<T, 3> cloud(Eigen::Index n) {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-10, 10);
  Mat<T, 3> m(3, n);
  for (Eigen::Index i = 0; i < n; ++i) m.col(i) = rigid::Vector3<T>(T(u(g)), T(u(g)), T(u(g)));
  return m;
}
template <class T>
Mat<T, 7> poses(int which) {
  Mat<T, 7> m(7, kN);
  m.topRows(4) = quats<T>(which);
  m.bottomRows(3) = cloud<T>(kN) / T(2);
  return m;
}
template <class T>
std::vector<Eigen::Transform<T, 3, Eigen::Isometry>> isometries(int which) {
  const Mat<T, 7> p = poses<T>(which);
  std::vector<Eigen::Transform<T, 3, Eigen::Isometry>> v;
  for (Eigen::Index i = 0; i < kN; ++i)
    v.push_back(Eigen::Map<const rigid::SE3<T>>(p.col(i).data()).to_isometry());
  return v;
}
/// Z-X-Y angles (yaw, roll, pitch) uniform in (-pi, pi) x (-pi/2, pi/2) x (-pi, pi).
template <class T>
Mat<T, 3> zxy_angles() {
  std::mt19937_64 g(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double p = rigid::pi<double>();
  Mat<T, 3> m(3, kN);
  for (Eigen::Index i = 0; i < kN; ++i)
    m.col(i) = rigid::Vector3<T>(T(p * u(g)), T(0.5 * p * u(g)), T(p * u(g)));
  return m;
}
template <class T>
Mat<T, 9> matrices() {
  Mat<T, 9> m(9, kN);
  rigid::batch::to_matrix<rigid::SO3<T>>(quats<T>(0), m);
  return m;
}
/// kPool batches of uniform rotation matrices for the matrix -> quaternion pairs (see
/// rigid_bench::kPool), from their own generator.
template <class T>
const Mat<T, 9>& matrix_pool() {
  static const Mat<T, 9> m = [] {
    Mat<T, 4> q(4, kPoolCols);
    std::mt19937_64 g(7);
    for (Eigen::Index i = 0; i < kPoolCols; ++i) q.col(i) = rigid::SO3<T>::random(g).coeffs();
    Mat<T, 9> r(9, kPoolCols);
    rigid::batch::to_matrix<rigid::SO3<T>>(q, r);
    return r;
  }();
  return m;
}

/// The columns of m as a std::vector of G (a group, or an Eigen vector or matrix type): the
/// storage a user of the scalar API keeps, the same layout as the 4xN, 7xN, 3xN and 9xN
/// arrays of the batch kernels (rigid::batch::as_matrix maps one onto the other).
template <class G, class M>
std::vector<G> columns(const M& m) {
  std::vector<G> v;
  v.reserve(std::size_t(m.cols()));
  for (Eigen::Index i = 0; i < m.cols(); ++i) v.push_back(G(Eigen::Map<const G>(m.col(i).data())));
  return v;
}

template <class T>
void register_batch() {
  using S = rigid::SO3<T>;
  using P = rigid::SE3<T>;
  using E = rigid::EulerZXY<T>;
  using EQ = Eigen::Quaternion<T>;
  using V3 = Eigen::Matrix<T, 3, 1>;
  using M3 = Eigen::Matrix<T, 3, 3>;
  const std::string so3 = group<T>("so3"), se3 = group<T>("se3"), euler = group<T>("euler");

  // ---- SO3 exp / log ----
  add_batch<T>(
      so3 + "/exp_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 4> out(4, kN);
        run_batch(s, out, [&] { rigid::batch::exp<S>(rotvecs<T>(), out); });
      },
      target_for<T>(3.0));
  add(so3 + "/exp_batch/eigen", [](benchmark::State& s) {
    const Mat<T, 3>& w = rotvecs<T>();
    std::vector<EQ> out(kBatch);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i) {
        const V3 v = w.col(i);
        const T t = v.norm();
        out[std::size_t(i)] = EQ(Eigen::AngleAxis<T>(t, v / t));
      }
    });
  });
  add_batch<T>(
      so3 + "/log_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 3> out(3, kN);
        run_batch(s, out, [&] { rigid::batch::log<S>(quats<T>(0), out); });
      },
      target_for<T>(3.0));
  add(so3 + "/log_batch/eigen", [](benchmark::State& s) {
    const auto q = eigen_quats<T>(0);
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i) {
        const Eigen::AngleAxis<T> aa(q[std::size_t(i)]);
        out.col(i) = aa.angle() * aa.axis();
      }
    });
  });

  // ---- quaternion <-> matrix ----
  add_batch<T>(
      so3 + "/to_matrix_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 9> out(9, kN);
        run_batch(s, out, [&] { rigid::batch::to_matrix<S>(quats<T>(0), out); });
      },
      target_for<T>(1.5));
  add(so3 + "/to_matrix_batch/eigen", [](benchmark::State& s) {
    const auto q = eigen_quats<T>(0);
    std::vector<M3> out(kBatch);
    run_batch(s, out, [&] {
      for (std::size_t i = 0; i < kBatch; ++i) out[i] = q[i].toRotationMatrix();
    });
  });
  // Over kPool batches (see rigid_bench::kPool): Eigen's Quaternion(R) branches on the data.
  add_batch<T>(
      so3 + "/from_matrix_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 4> out(4, kN);
        run_pool(s, out, [&](Eigen::Index c) {
          rigid::batch::from_matrix<S>(matrix_pool<T>().middleCols(c, kN), out);
        });
      },
      target_for<T>(1.5));
  add_batch<T>(
      so3 + "/from_matrix_unchecked_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 4> out(4, kN);
        run_pool(s, out, [&](Eigen::Index c) {
          rigid::batch::from_matrix_unchecked<S>(matrix_pool<T>().middleCols(c, kN), out);
        });
      },
      target_for<T>(1.5));
  auto eigen_from_matrix = [](benchmark::State& s) {
    std::vector<EQ> out(kBatch);
    run_pool(s, out, [&](Eigen::Index c) {
      for (Eigen::Index i = 0; i < kN; ++i)
        out[std::size_t(i)] = EQ(Eigen::Map<const M3>(matrix_pool<T>().col(c + i).data()));
    });
  };
  add(so3 + "/from_matrix_batch/eigen", eigen_from_matrix);
  add(so3 + "/from_matrix_unchecked_batch/eigen", eigen_from_matrix);

  // ---- products, inverse, normalise, rotations ----
  add_batch<T>(
      so3 + "/compose_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 4> out(4, kN);
        run_batch(s, out, [&] { rigid::batch::compose<S>(quats<T>(0), quats<T>(1), out); });
      },
      target_for<T>(1.0));
  add(so3 + "/compose_batch/eigen", [](benchmark::State& s) {
    const auto a = eigen_quats<T>(0), b = eigen_quats<T>(1);
    std::vector<EQ> out(kBatch);
    run_batch(s, out, [&] {
      for (std::size_t i = 0; i < kBatch; ++i) out[i] = a[i] * b[i];
    });
  });
  add_batch<T>(
      so3 + "/compose_one_batch/rigid",
      [](benchmark::State& s) {
        const S one = S::exp(V3(T(0.1), T(0.2), T(0.3)));
        Mat<T, 4> out(4, kN);
        run_batch(s, out, [&] { rigid::batch::compose(one, quats<T>(1), out); });
      },
      target_for<T>(1.0));
  add(so3 + "/compose_one_batch/eigen", [](benchmark::State& s) {
    const EQ one = S::exp(V3(T(0.1), T(0.2), T(0.3))).quaternion().to_eigen();
    const auto b = eigen_quats<T>(1);
    std::vector<EQ> out(kBatch);
    run_batch(s, out, [&] {
      for (std::size_t i = 0; i < kBatch; ++i) out[i] = one * b[i];
    });
  });
  add_batch<T>(so3 + "/inverse_batch/rigid", [](benchmark::State& s) {
    Mat<T, 4> out(4, kN);
    run_batch(s, out, [&] { rigid::batch::inverse<S>(quats<T>(0), out); });
  });
  add(so3 + "/inverse_batch/eigen", [](benchmark::State& s) {
    const auto a = eigen_quats<T>(0);
    std::vector<EQ> out(kBatch);
    run_batch(s, out, [&] {
      for (std::size_t i = 0; i < kBatch; ++i) out[i] = a[i].conjugate();
    });
  });
  add_batch<T>(so3 + "/normalize_batch/rigid", [](benchmark::State& s) {
    Mat<T, 4> q = quats<T>(0);
    run_batch(s, q, [&] { rigid::batch::normalize<S>(q); });
  });
  add(so3 + "/normalize_batch/eigen", [](benchmark::State& s) {
    auto a = eigen_quats<T>(0);
    run_batch(s, a, [&] {
      for (auto& q : a) q.normalize();
    });
  });
  add_batch<T>(so3 + "/rotate_batch/rigid", [](benchmark::State& s) {
    const Mat<T, 3> p = cloud<T>(kN);
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] { rigid::batch::rotate<S>(quats<T>(0), p, out); });
  });
  add(so3 + "/rotate_batch/eigen", [](benchmark::State& s) {
    const auto q = eigen_quats<T>(0);
    const Mat<T, 3> p = cloud<T>(kN);
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i) out.col(i) = q[std::size_t(i)] * V3(p.col(i));
    });
  });
  add_batch<T>(so3 + "/rotate_one_batch/rigid", [](benchmark::State& s) {
    const S r = S::exp(V3(T(0.1), T(0.2), T(0.3)));
    const Mat<T, 3> p = cloud<T>(10000);
    Mat<T, 3> out(3, p.cols());
    run_batch(
        s, out, [&] { rigid::batch::rotate(r, p, out); }, p.cols());
  });
  add(so3 + "/rotate_one_batch/eigen", [](benchmark::State& s) {
    const M3 r = S::exp(V3(T(0.1), T(0.2), T(0.3))).matrix();
    const Mat<T, 3> p = cloud<T>(10000);
    Mat<T, 3> out(3, p.cols());
    run_batch(
        s, out, [&] { out.noalias() = r * p; }, p.cols());
  });

  // ---- SE3 ----
  add_batch<T>(
      se3 + "/compose_batch/rigid",
      [](benchmark::State& s) {
        // SE3's own storage (stride 8, batch::as_matrix of std::vectors): the memory of the
        // loop baseline, and of a user's std::vector<SE3>.
        const std::vector<P> a = columns<P>(poses<T>(0)), b = columns<P>(poses<T>(1));
        std::vector<P> out(kBatch);
        run_batch(s, out, [&] {
          rigid::batch::compose<P>(rigid::batch::as_matrix(a), rigid::batch::as_matrix(b),
                                   rigid::batch::as_matrix(out));
        });
      },
      target_for<T>(1.0));
  add(se3 + "/compose_batch/eigen", [](benchmark::State& s) {
    const auto a = isometries<T>(0), b = isometries<T>(1);
    std::vector<Eigen::Transform<T, 3, Eigen::Isometry>> out(kBatch);
    run_batch(s, out, [&] {
      for (std::size_t i = 0; i < kBatch; ++i) out[i] = a[i] * b[i];
    });
  });
  add_batch<T>(se3 + "/transform_batch/rigid", [](benchmark::State& s) {
    const std::vector<P> a = columns<P>(poses<T>(0));  // SE3's own storage, as compose
    const Mat<T, 3> p = cloud<T>(kN);
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] { rigid::batch::transform<P>(rigid::batch::as_matrix(a), p, out); });
  });
  add(se3 + "/transform_batch/eigen", [](benchmark::State& s) {
    const auto a = isometries<T>(0);
    const Mat<T, 3> p = cloud<T>(kN);
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i) out.col(i) = a[std::size_t(i)] * V3(p.col(i));
    });
  });
  // One pose applied to 10^4 points, against Eigen's Matrix3 * Matrix3X plus the translation.
  add_batch<T>(
      se3 + "/transform_one_batch/rigid",
      [](benchmark::State& s) {
        const P pose =
            P::exp((rigid::Vector6<T>() << T(1), T(2), T(3), T(0.1), T(0.2), T(0.3)).finished());
        const Mat<T, 3> p = cloud<T>(10000);
        Mat<T, 3> out(3, p.cols());
        run_batch(
            s, out, [&] { rigid::batch::transform(pose, p, out); }, p.cols());
      },
      target_for<T>(1.0));
  add(se3 + "/transform_one_batch/eigen", [](benchmark::State& s) {
    const P pose =
        P::exp((rigid::Vector6<T>() << T(1), T(2), T(3), T(0.1), T(0.2), T(0.3)).finished());
    const M3 r = pose.rotation().matrix();
    const V3 t = pose.translation();
    const Mat<T, 3> p = cloud<T>(10000);
    Mat<T, 3> out(3, p.cols());
    run_batch(
        s, out, [&] { out.noalias() = (r * p).colwise() + t; }, p.cols());
  });
  add_batch<T>(se3 + "/exp_batch/rigid", [](benchmark::State& s) {
    Mat<T, 6> xi(6, kN);
    xi.topRows(3) = cloud<T>(kN);
    xi.bottomRows(3) = rotvecs<T>();
    Mat<T, 7> out(7, kN);
    run_batch(s, out, [&] { rigid::batch::exp<P>(xi, out); });
  });
  add(se3 + "/exp_batch/eigen_so3_exp", [](benchmark::State& s) {
    const Mat<T, 3>& w = rotvecs<T>();
    std::vector<EQ> out(kBatch);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i) {
        const V3 v = w.col(i);
        const T t = v.norm();
        out[std::size_t(i)] = EQ(Eigen::AngleAxis<T>(t, v / t));
      }
    });
  });
  add_batch<T>(se3 + "/log_batch/rigid", [](benchmark::State& s) {
    const Mat<T, 7> a = poses<T>(0);
    Mat<T, 6> out(6, kN);
    run_batch(s, out, [&] { rigid::batch::log<P>(a, out); });
  });
  add(se3 + "/log_batch/eigen_so3_log", [](benchmark::State& s) {
    const auto q = eigen_quats<T>(0);
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i) {
        const Eigen::AngleAxis<T> aa(q[std::size_t(i)]);
        out.col(i) = aa.angle() * aa.axis();
      }
    });
  });

  // ---- Euler Z-X-Y (as bench_euler.cpp's baselines) ----
  add_batch<T>(
      euler + "/zxy_to_quaternion_batch/rigid",
      [](benchmark::State& s) {
        const Mat<T, 3> a = zxy_angles<T>();
        Mat<T, 4> out(4, kN);
        run_batch(s, out, [&] { rigid::batch::to_quaternion<E>(a, out); });
      },
      target_for<T>(3.0));
  add(euler + "/zxy_to_quaternion_batch/eigen", [](benchmark::State& s) {
    const Mat<T, 3> a = zxy_angles<T>();
    std::vector<EQ> out(kBatch);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i)
        out[std::size_t(i)] = Eigen::AngleAxis<T>(a(0, i), V3::UnitZ()) *
                              Eigen::AngleAxis<T>(a(1, i), V3::UnitX()) *
                              Eigen::AngleAxis<T>(a(2, i), V3::UnitY());
    });
  });
  add_batch<T>(
      euler + "/quaternion_to_zxy_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 3> out(3, kN);
        run_batch(s, out, [&] { rigid::batch::from_quaternion<E>(quats<T>(0), out); });
      },
      target_for<T>(3.0));
  add(euler + "/quaternion_to_zxy_batch/eigen", [](benchmark::State& s) {
    const auto q = eigen_quats<T>(0);
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i)
        out.col(i) = q[std::size_t(i)].toRotationMatrix().eulerAngles(2, 0, 1);
    });
  });
  add_batch<T>(euler + "/zxy_to_matrix_batch/rigid", [](benchmark::State& s) {
    const Mat<T, 3> a = zxy_angles<T>();
    Mat<T, 9> out(9, kN);
    run_batch(s, out, [&] { rigid::batch::to_matrix<E>(a, out); });
  });
  add(euler + "/zxy_to_matrix_batch/eigen", [](benchmark::State& s) {
    const Mat<T, 3> a = zxy_angles<T>();
    std::vector<M3> out(kBatch);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i)
        out[std::size_t(i)] =
            (Eigen::AngleAxis<T>(a(0, i), V3::UnitZ()) * Eigen::AngleAxis<T>(a(1, i), V3::UnitX()) *
             Eigen::AngleAxis<T>(a(2, i), V3::UnitY()))
                .toRotationMatrix();
    });
  });
  add_batch<T>(euler + "/matrix_to_zxy_batch/rigid", [](benchmark::State& s) {
    const Mat<T, 9> m = matrices<T>();
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] { rigid::batch::from_matrix<E>(m, out); });
  });
  add(euler + "/matrix_to_zxy_batch/eigen", [](benchmark::State& s) {
    const Mat<T, 9> m = matrices<T>();
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i)
        out.col(i) = Eigen::Map<const M3>(m.col(i).data()).eulerAngles(2, 0, 1);
    });
  });
}

/// Planar twists (vx, vy, w): w uniform in (-pi, pi), |v| up to 5; and their exps as 4xN poses.
template <class T>
const Mat<T, 3>& planar_twists() {
  static const Mat<T, 3> m = [] {
    Mat<T, 3> r(3, kN);
    std::mt19937_64 g(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Eigen::Index i = 0; i < kN; ++i) r.col(i) << T(5 * u(g)), T(5 * u(g)), T(3.14159 * u(g));
    return r;
  }();
  return m;
}
template <class T>
const Mat<T, 4>& planar_poses() {
  static const Mat<T, 4> m = [] {
    Mat<T, 4> r(4, kN);
    rigid::batch::exp<rigid::SE2<T>>(planar_twists<T>(), r);
    return r;
  }();
  return m;
}

// SO2 and SE2: the batch kernels against the scalar loops an Eigen user writes (Rotation2D's
// sine and cosine, its atan2; the Isometry2 stand-ins of planar.hpp for SE2 exp and log).
template <class T>
void register_planar_batch() {
  using R = rigid::SO2<T>;
  using P = rigid::SE2<T>;
  const std::string so2 = group<T>("so2"), se2 = group<T>("se2");
  add_batch<T>(
      so2 + "/exp_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 2> out(2, kN);
        run_batch(s, out, [&] { rigid::batch::exp<R>(planar_twists<T>().row(2), out); });
      },
      target_for<T>(3.0));
  add(so2 + "/exp_batch/eigen", [](benchmark::State& s) {
    const Mat<T, 3>& w = planar_twists<T>();
    Mat<T, 2> out(2, kN);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i)
        out.col(i) = Eigen::Rotation2D<T>(w(2, i)).toRotationMatrix().col(0);
    });
  });
  add_batch<T>(
      so2 + "/log_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 1> out(1, kN);
        run_batch(s, out, [&] { rigid::batch::log<R>(planar_poses<T>().topRows(2), out); });
      },
      target_for<T>(3.0));
  add(so2 + "/log_batch/eigen", [](benchmark::State& s) {
    const Mat<T, 4>& p = planar_poses<T>();
    Mat<T, 1> out(1, kN);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i) out(0, i) = std::atan2(p(1, i), p(0, i));
    });
  });
  add_batch<T>(
      se2 + "/exp_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 4> out(4, kN);
        run_batch(s, out, [&] { rigid::batch::exp<P>(planar_twists<T>(), out); });
      },
      target_for<T>(3.0));
  add(se2 + "/exp_batch/eigen", [](benchmark::State& s) {
    const Mat<T, 3>& xi = planar_twists<T>();
    std::vector<rigid_bench::Iso2<T>> out(kBatch);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i)
        out[std::size_t(i)] = rigid_bench::eigen_se2_exp<T>(xi.col(i));
    });
  });
  add_batch<T>(
      se2 + "/log_batch/rigid",
      [](benchmark::State& s) {
        Mat<T, 3> out(3, kN);
        run_batch(s, out, [&] { rigid::batch::log<P>(planar_poses<T>(), out); });
      },
      target_for<T>(3.0));
  add(se2 + "/log_batch/eigen", [](benchmark::State& s) {
    const Mat<T, 4>& p = planar_poses<T>();
    std::vector<rigid_bench::Iso2<T>> iso(kBatch);
    for (Eigen::Index i = 0; i < kN; ++i)
      iso[std::size_t(i)] = Eigen::Map<const P>(p.col(i).data()).to_isometry();
    Mat<T, 3> out(3, kN);
    run_batch(s, out, [&] {
      for (Eigen::Index i = 0; i < kN; ++i)
        out.col(i) = rigid_bench::eigen_se2_log<T>(iso[std::size_t(i)]);
    });
  });
}

/// The `loop` baselines (see the top of the file): rigid's scalar API in a loop over
/// std::vectors of its types (common.hpp's run_map and run_zip, as the scalar benchmarks)
/// holding the same values as each batch kernel's arrays above.
template <class T>
void register_loops() {
  using S = rigid::SO3<T>;
  using P = rigid::SE3<T>;
  using E = rigid::EulerZXY<T>;
  using R2 = rigid::SO2<T>;
  using P2 = rigid::SE2<T>;
  using V2 = Eigen::Matrix<T, 2, 1>;
  using V3 = Eigen::Matrix<T, 3, 1>;
  using V4 = Eigen::Matrix<T, 4, 1>;
  using V6 = Eigen::Matrix<T, 6, 1>;
  using M3 = Eigen::Matrix<T, 3, 3>;
  using rigid_bench::run_map;
  using rigid_bench::run_map_pool;
  using rigid_bench::run_zip;
  const std::string so3 = group<T>("so3"), se3 = group<T>("se3"), euler = group<T>("euler");
  const std::string se2 = group<T>("se2"), so2 = group<T>("so2");

  // ---- SO3 ----
  add(so3 + "/exp_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<V3>(rotvecs<T>()), [](const V3& w) { return S::exp(w); });
  });
  add(so3 + "/log_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<S>(quats<T>(0)), [](const S& q) { return q.log(); });
  });
  add(so3 + "/to_matrix_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<S>(quats<T>(0)), [](const S& q) { return q.matrix(); });
  });
  add(so3 + "/from_matrix_batch/loop", [](benchmark::State& s) {
    run_map_pool(s, columns<M3>(matrix_pool<T>()), [](const M3& r) { return S::from_matrix(r); });
  });
  add(so3 + "/from_matrix_unchecked_batch/loop", [](benchmark::State& s) {
    run_map_pool(s, columns<M3>(matrix_pool<T>()),
                 [](const M3& r) { return S::from_matrix_unchecked(r); });
  });
  add(so3 + "/compose_batch/loop", [](benchmark::State& s) {
    run_zip(s, columns<S>(quats<T>(0)), columns<S>(quats<T>(1)),
            [](const S& a, const S& b) { return a * b; });
  });
  add(so3 + "/compose_one_batch/loop", [](benchmark::State& s) {
    const S one = S::exp(V3(T(0.1), T(0.2), T(0.3)));
    run_map(s, columns<S>(quats<T>(1)), [&](const S& b) { return one * b; });
  });
  add(so3 + "/inverse_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<S>(quats<T>(0)), [](const S& q) { return q.inverse(); });
  });
  add(so3 + "/normalize_batch/loop", [](benchmark::State& s) {
    std::vector<S> q = columns<S>(quats<T>(0));
    run_batch(s, q, [&] {
      for (auto& x : q) x.normalize();
    });
  });
  add(so3 + "/rotate_batch/loop", [](benchmark::State& s) {
    run_zip(s, columns<S>(quats<T>(0)), columns<V3>(cloud<T>(kN)),
            [](const S& q, const V3& p) { return V3(q * p); });
  });
  add(so3 + "/rotate_one_batch/loop", [](benchmark::State& s) {
    const S r = S::exp(V3(T(0.1), T(0.2), T(0.3)));
    run_map(s, columns<V3>(cloud<T>(10000)), [&](const V3& p) { return V3(r * p); });
  });

  // ---- SE3 ----
  add(se3 + "/compose_batch/loop", [](benchmark::State& s) {
    run_zip(s, columns<P>(poses<T>(0)), columns<P>(poses<T>(1)),
            [](const P& a, const P& b) { return a * b; });
  });
  add(se3 + "/transform_batch/loop", [](benchmark::State& s) {
    run_zip(s, columns<P>(poses<T>(0)), columns<V3>(cloud<T>(kN)),
            [](const P& a, const V3& p) { return V3(a * p); });
  });
  add(se3 + "/transform_one_batch/loop", [](benchmark::State& s) {
    const P pose = P::exp((V6() << T(1), T(2), T(3), T(0.1), T(0.2), T(0.3)).finished());
    run_map(s, columns<V3>(cloud<T>(10000)), [&](const V3& p) { return V3(pose * p); });
  });
  add(se3 + "/exp_batch/loop", [](benchmark::State& s) {
    Mat<T, 6> xi(6, kN);
    xi.topRows(3) = cloud<T>(kN);
    xi.bottomRows(3) = rotvecs<T>();
    run_map(s, columns<V6>(xi), [](const V6& x) { return P::exp(x); });
  });
  add(se3 + "/log_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<P>(poses<T>(0)), [](const P& a) { return a.log(); });
  });

  // ---- Euler Z-X-Y ----
  add(euler + "/zxy_to_quaternion_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<V3>(zxy_angles<T>()),
            [](const V3& a) { return E(a[0], a[1], a[2]).to_quaternion(); });
  });
  add(euler + "/quaternion_to_zxy_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<V4>(quats<T>(0)), [](const V4& q) {
      return E::from_quaternion(rigid::Quaternion<T>::from_xyzw(q[0], q[1], q[2], q[3])).angles();
    });
  });
  add(euler + "/zxy_to_matrix_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<V3>(zxy_angles<T>()),
            [](const V3& a) { return E(a[0], a[1], a[2]).matrix(); });
  });
  add(euler + "/matrix_to_zxy_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<M3>(matrices<T>()), [](const M3& r) { return E::from_matrix(r).angles(); });
  });

  // ---- SO2, SE2 ----
  add(so2 + "/exp_batch/loop", [](benchmark::State& s) {
    const Mat<T, 1> w = planar_twists<T>().row(2);
    run_map(s, columns<Eigen::Matrix<T, 1, 1>>(w),
            [](const Eigen::Matrix<T, 1, 1>& a) { return R2::exp(a[0]); });
  });
  add(so2 + "/log_batch/loop", [](benchmark::State& s) {
    const Mat<T, 4>& p = planar_poses<T>();
    run_map(s, columns<R2>(Mat<T, 2>(p.topRows(2))), [](const R2& r) { return r.log(); });
  });
  add(se2 + "/exp_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<V3>(planar_twists<T>()), [](const V3& xi) { return P2::exp(xi); });
  });
  add(se2 + "/log_batch/loop", [](benchmark::State& s) {
    run_map(s, columns<P2>(planar_poses<T>()), [](const P2& a) { return a.log(); });
  });
  add_batch<T>(se2 + "/compose_batch/rigid", [](benchmark::State& s) {
    const Mat<T, 4>& a = planar_poses<T>();
    const Mat<T, 4> b = a.rowwise().reverse();
    Mat<T, 4> out(4, kN);
    run_batch(s, out, [&] { rigid::batch::compose<P2>(a, b, out); });
  });
  add(se2 + "/compose_batch/loop", [](benchmark::State& s) {
    const Mat<T, 4>& a = planar_poses<T>();
    const Mat<T, 4> b = a.rowwise().reverse();
    run_zip(s, columns<P2>(a), columns<P2>(b), [](const P2& x, const P2& y) { return x * y; });
  });
  add_batch<T>(se2 + "/transform_one_batch/rigid", [](benchmark::State& s) {
    const P2 pose = P2::exp(V3(T(1), T(2), T(0.3)));
    const Mat<T, 2> p = cloud<T>(10000).topRows(2);
    Mat<T, 2> out(2, p.cols());
    run_batch(
        s, out, [&] { rigid::batch::transform(pose, p, out); }, p.cols());
  });
  add(se2 + "/transform_one_batch/loop", [](benchmark::State& s) {
    const P2 pose = P2::exp(V3(T(1), T(2), T(0.3)));
    const Mat<T, 2> p = cloud<T>(10000).topRows(2);
    run_map(s, columns<V2>(p), [&](const V2& x) { return V2(pose * x); });
  });
}

const bool registered = [] {
  register_batch<double>();
  register_batch<float>();
  register_planar_batch<double>();
  register_planar_batch<float>();
  register_loops<double>();
  register_loops<float>();
  return true;
}();

}  // namespace
