// Shared machinery of the benchmark suite: every kernel maps a batch of N inputs to N
// outputs, the outputs are kept with DoNotOptimize, and each rigid kernel sits next to its
// baseline under the name GROUP/KERNEL/IMPL (`so3/exp/rigid`, `so3/exp/eigen`) so that
// bench/report.py can pair them. A rigid entry carries its required throughput ratio as the
// user counter `target`.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace rigid_bench {

/// Batch size of every kernel (fits in L1/L2 with the outputs).
inline constexpr std::size_t kBatch = 1024;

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

/// Registers a kernel under `name`; `target` > 0 marks a rigid entry's required ratio.
template <class F>
benchmark::internal::Benchmark* add(const std::string& name, F&& f, double target = 0.0) {
  return benchmark::RegisterBenchmark(
      name.c_str(), [f = std::forward<F>(f), target](benchmark::State& state) mutable {
        f(state);
        if (target > 0.0) state.counters["target"] = target;
      });
}

}  // namespace rigid_bench
