// Shared machinery of the benchmark suite: every kernel maps a batch of N inputs to N
// outputs, the outputs are kept with DoNotOptimize, and each rigid kernel sits next to its
// baseline under the name GROUP/KERNEL/IMPL (`so3/exp/rigid`, `so3/exp/eigen`) so that
// bench/report.py can pair them. Double is the plain group name, float appends `f` to the
// group (`so3f/exp/rigid`, `so3f/exp/eigen`): one scheme everywhere, see group<T>(). A
// rigid entry carries its required throughput ratio as the user counter `target`; targets
// are set on the double entries (the required figures), float rows are informative.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace rigid_bench {

/// Batch size of every kernel (fits in L1/L2 with the outputs).
inline constexpr std::size_t kBatch = 1024;

/// Inputs of the kernels whose time depends on branches taken by the data (Eigen's
/// Quaternion(Matrix3), a Shepperd with a branch per pivot test, and our scalar one):
/// kPool batches, one of them per iteration in turn. Over one fixed batch, converted again
/// and again, a branch predictor can learn the outcome sequence of all 1024 matrices in some
/// processes and not in others, so the figure would depend on the process; 64 batches cost
/// what a stream that never repeats costs (docs/benchmarks.md, design measurements). The
/// pool (4.7 MB of double matrices) sits in L3, which the batch kernel does not mind. Both
/// sides of a pair read the same pool.
inline constexpr std::size_t kPool = 64;

/// A fixed-seed generator so that every run sees the same inputs.
inline std::mt19937_64& rng() {
  static std::mt19937_64 gen(20261212);
  return gen;
}

/// Fills a batch with `make(gen)`.
template <class F>
auto make_batch(F&& make, std::size_t n = kBatch) {
  std::vector<decltype(make(rng()))> v;
  v.reserve(n);
  for (std::size_t i = 0; i < n; ++i) v.push_back(make(rng()));
  return v;
}

/// Converts every element of a batch with `f` (e.g. to the baseline's types, or to float).
template <class In, class F>
auto convert(const std::vector<In>& in, F&& f) {
  std::vector<std::decay_t<decltype(f(in.front()))>> v;
  v.reserve(in.size());
  for (const auto& x : in) v.push_back(f(x));
  return v;
}

/// Runs `out[i] = f(in[i])` over the batch for every iteration and records items/s.
template <class In, class Out, class F>
void run_map(benchmark::State& state, const std::vector<In>& in, std::vector<Out>& out, F&& f) {
  for (auto _ : state) {
    for (std::size_t i = 0; i < in.size(); ++i) out[i] = f(in[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(in.size()));
}

/// run_map into a fresh output batch of the result type of `f`.
template <class In, class F>
void run_map(benchmark::State& state, const std::vector<In>& in, F&& f) {
  std::vector<std::decay_t<decltype(f(in.front()))>> out(in.size());
  run_map(state, in, out, std::forward<F>(f));
}

/// As run_map over `pool` (kPool batches back to back): iteration k maps batch k mod kPool
/// into the one output batch; items/s count kBatch a iteration.
template <class In, class F>
void run_map_pool(benchmark::State& state, const std::vector<In>& pool, F&& f) {
  std::vector<std::decay_t<decltype(f(pool.front()))>> out(kBatch);
  std::size_t first = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kBatch; ++i) out[i] = f(pool[first + i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    first = first + kBatch == pool.size() ? 0 : first + kBatch;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(kBatch));
}

/// Runs `out[i] = f(a[i], b[i])` over the batch for every iteration and records items/s.
template <class A, class B, class Out, class F>
void run_zip(benchmark::State& state, const std::vector<A>& a, const std::vector<B>& b,
             std::vector<Out>& out, F&& f) {
  for (auto _ : state) {
    for (std::size_t i = 0; i < a.size(); ++i) out[i] = f(a[i], b[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(a.size()));
}

/// run_zip into a fresh output batch of the result type of `f`.
template <class A, class B, class F>
void run_zip(benchmark::State& state, const std::vector<A>& a, const std::vector<B>& b, F&& f) {
  std::vector<std::decay_t<decltype(f(a.front(), b.front()))>> out(a.size());
  run_zip(state, a, b, out, std::forward<F>(f));
}

/// Runs `out[i] = f(a[i], b[i], c[i])` over the batch for every iteration and records items/s.
template <class A, class B, class C, class F>
void run_zip3(benchmark::State& state, const std::vector<A>& a, const std::vector<B>& b,
              const std::vector<C>& c, F&& f) {
  std::vector<std::decay_t<decltype(f(a.front(), b.front(), c.front()))>> out(a.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < a.size(); ++i) out[i] = f(a[i], b[i], c[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(a.size()));
}

/// The kernels (GROUP/KERNEL) that carry a target, each once, in registration order: what
/// `rigid_bench --rigid_targets_only` runs, each with all its baselines (main.cpp).
inline std::vector<std::string>& targeted_kernels() {
  static std::vector<std::string> kernels;
  return kernels;
}

/// Records that the kernel of `name` (GROUP/KERNEL/IMPL) carries a target (once per kernel).
inline void mark_targeted(const std::string& name) {
  std::vector<std::string>& kernels = targeted_kernels();
  const std::string kernel = name.substr(0, name.rfind('/'));
  if (std::find(kernels.begin(), kernels.end(), kernel) == kernels.end()) kernels.push_back(kernel);
}

/// Registers a kernel under `name`; `target` > 0 marks a rigid entry's required ratio.
template <class F>
benchmark::internal::Benchmark* add(const std::string& name, F&& f, double target = 0.0) {
  if (target > 0.0) mark_targeted(name);
  return benchmark::RegisterBenchmark(
      name.c_str(), [f = std::forward<F>(f), target](benchmark::State& state) mutable {
        f(state);
        if (target > 0.0) state.counters["target"] = target;
      });
}

/// The scalar type of a registration pass (see for_float_and_double).
template <class T>
struct Scalar {
  using type = T;
};

/// The group name for scalar T: `so3` for double, `so3f` for float.
template <class T>
std::string group(const char* name) {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, float>, "float or double");
  return std::is_same_v<T, float> ? std::string(name) + "f" : std::string(name);
}

/// A target for the double entries only (0, i.e. none, for float).
template <class T>
constexpr double target_for(double t) {
  return std::is_same_v<T, double> ? t : 0.0;
}

/// Calls `reg(Scalar<double>{})`, then `reg(Scalar<float>{})`: one generic registration body
/// serves both scalar types (`using T = typename decltype(tag)::type;` inside).
template <class F>
void for_float_and_double(F&& reg) {
  reg(Scalar<double>{});
  reg(Scalar<float>{});
}

}  // namespace rigid_bench
