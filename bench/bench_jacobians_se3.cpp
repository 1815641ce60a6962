// bench_jacobians_se3: placeholder, filled in by the work on issue 6.
#include <benchmark/benchmark.h>
