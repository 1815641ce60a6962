// bench_batch: placeholder, filled in by the work on issue 7.
#include <benchmark/benchmark.h>
