// bench_jacobians_so3: placeholder, filled in by the work on issue 6.
#include <benchmark/benchmark.h>
