// rigid_bench's entry point: Google Benchmark's own, plus one flag of the suite,
// --rigid_targets_only, which runs only the kernels that carry a target, each next to all its
// baselines (the pairs the report judges), in place of --benchmark_filter. The registrations
// of every benchmark file run before main (their static initialisers), so the list of
// targeted kernels is complete here.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "common.hpp"

namespace {

/// Removes `flag` from argv wherever it occurs; true if it did.
bool take_flag(int& argc, char** argv, const char* flag) {
  bool found = false;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], flag) == 0)
      found = true;
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  argv[argc] = nullptr;
  return found;
}

/// `^(k1|k2|...)/`: every IMPL of the targeted kernels. The trailing slash keeps `so3/exp`
/// from matching `so3/exp_batch`; names hold only letters, digits, `_` and `/`.
std::string targeted_filter() {
  const std::vector<std::string>& kernels = rigid_bench::targeted_kernels();
  std::string filter = "^(";
  for (std::size_t i = 0; i < kernels.size(); ++i) filter += (i > 0 ? "|" : "") + kernels[i];
  return filter + ")/";
}

}  // namespace

int main(int argc, char** argv) {
  const bool targets_only = take_flag(argc, argv, "--rigid_targets_only");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (targets_only) benchmark::SetBenchmarkFilter(targeted_filter());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
