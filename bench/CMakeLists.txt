find_package(benchmark REQUIRED)

# All benchmark sources, compiled into one executable. To add a benchmark file, append it here.
set(RIGID_BENCH_SOURCES
    bench_so3.cpp
    bench_euler.cpp
    bench_se3.cpp
    bench_sim3_se23.cpp
    bench_kinematics.cpp
    bench_jacobians_so3.cpp
    bench_jacobians_se3.cpp
    bench_batch.cpp
    bench_algorithms.cpp
    bench_spline.cpp
    bench_planar.cpp
    main.cpp)

set(RIGID_BENCH_MIN_TIME
    "0.2"
    CACHE STRING "Minimum time per benchmark in seconds for the bench-report target")
set(RIGID_BENCH_REPETITIONS
    "5"
    CACHE STRING "Repetitions of every benchmark for the bench-report target (medians are reported)")
set(RIGID_BENCH_FILTER
    "."
    CACHE STRING "Google Benchmark regex of the benchmarks the bench-report target runs")
option(RIGID_BENCH_TARGETS_ONLY
       "bench-report runs only the kernels with a target and their baselines (not RIGID_BENCH_FILTER)"
       OFF)

# rigid/ceres.hpp against Ceres's autodiff and quaternion manifold, when Ceres is found.
if(TARGET rigid::ceres)
  list(APPEND RIGID_BENCH_SOURCES bench_ceres.cpp)
endif()

add_executable(rigid_bench ${RIGID_BENCH_SOURCES})
target_link_libraries(rigid_bench PRIVATE rigid::rigid rigid_warnings benchmark::benchmark)
if(TARGET rigid::ceres)
  target_link_libraries(rigid_bench PRIVATE rigid::ceres)
endif()
if(RIGID_BENCH_NATIVE)
  target_compile_options(rigid_bench PRIVATE -march=native)
  # GCC 12's AVX-512 intrinsics self-initialise their undefined vectors (__m512 __Y = __Y),
  # which -Wmaybe-uninitialized reports through Eigen's float packets on AVX-512 machines
  # (GCC bug 105593, fixed in GCC 13). An explicit -Wno- wins over -Wall in either order.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(rigid_bench PRIVATE -Wno-maybe-uninitialized)
    # The same GCC 12 AVX-512 packet loads, inside Eigen::umeyama (the alignment baseline):
    # a 512-bit load of a 3-vector that the packet path never executes (-Warray-bounds).
    set_source_files_properties(bench_algorithms.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
  endif()
endif()

# bench-report: run every benchmark with repetitions, keep the JSON (and the previous run's
# as bench-previous.json), turn it into bench-report.md and bench-ratios.png, print the table.
# It reports and never gates: report.py exits 0 whatever the ratios. Times are CPU times
# (items/s), so a busy machine stretches the wall time more than the figures.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  # The bar chart needs matplotlib; a Python on PATH (pyenv, venv) may lack the Debian
  # python3-matplotlib that /usr/bin/python3 has, so prefer the interpreter that has it.
  set(_rigid_bench_python "${Python3_EXECUTABLE}")
  execute_process(
    COMMAND "${_rigid_bench_python}" -c "import matplotlib"
    RESULT_VARIABLE _rigid_bench_mpl
    OUTPUT_QUIET ERROR_QUIET)
  if(NOT _rigid_bench_mpl EQUAL 0 AND EXISTS /usr/bin/python3)
    execute_process(
      COMMAND /usr/bin/python3 -c "import matplotlib"
      RESULT_VARIABLE _rigid_bench_mpl
      OUTPUT_QUIET ERROR_QUIET)
    if(_rigid_bench_mpl EQUAL 0)
      set(_rigid_bench_python /usr/bin/python3)
    endif()
  endif()

  # Describe the compiler and flags of rigid_bench in the report header.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _rigid_bench_config)
  set(_rigid_bench_flags "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_BUILD_TYPE}:")
  string(APPEND _rigid_bench_flags " ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_rigid_bench_config}}")
  if(RIGID_BENCH_NATIVE)
    string(APPEND _rigid_bench_flags " -march=native")
  endif()
  string(REGEX REPLACE " +" " " _rigid_bench_flags "${_rigid_bench_flags}")
  string(STRIP "${_rigid_bench_flags}" _rigid_bench_flags)

  if(RIGID_BENCH_TARGETS_ONLY)
    set(_rigid_bench_selection --rigid_targets_only)
  else()
    set(_rigid_bench_selection "--benchmark_filter=${RIGID_BENCH_FILTER}")
  endif()
  set(_rigid_bench_json "${CMAKE_BINARY_DIR}/bench.json")
  set(_rigid_bench_previous "${CMAKE_BINARY_DIR}/bench-previous.json")
  add_custom_target(
    bench-report
    # The last run's JSON becomes the previous one (a stale previous file goes when there is
    # no last run).
    COMMAND
      "${_rigid_bench_python}" -c
      "import os, shutil, sys; a, b = sys.argv[1:]; shutil.copyfile(a, b) if os.path.exists(a) else (os.path.exists(b) and os.remove(b))"
      "${_rigid_bench_json}" "${_rigid_bench_previous}"
    COMMAND
      rigid_bench "--benchmark_out=${_rigid_bench_json}" --benchmark_out_format=json
      "--benchmark_repetitions=${RIGID_BENCH_REPETITIONS}" --benchmark_report_aggregates_only=true
      "--benchmark_min_time=${RIGID_BENCH_MIN_TIME}" ${_rigid_bench_selection}
      # Repetitions in random order over the whole run: a burst of load on a shared machine
      # then hits rigid and its baseline alike instead of one of them.
      --benchmark_enable_random_interleaving=true
    COMMAND
      "${_rigid_bench_python}" "${CMAKE_CURRENT_SOURCE_DIR}/report.py" "${_rigid_bench_json}"
      "--flags=${_rigid_bench_flags}" --previous "${_rigid_bench_previous}" --png
      "${CMAKE_BINARY_DIR}/bench-ratios.png" --output "${CMAKE_BINARY_DIR}/bench-report.md"
    COMMAND "${CMAKE_COMMAND}" -E cat "${CMAKE_BINARY_DIR}/bench-report.md"
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
    COMMENT "Running rigid_bench and writing ${CMAKE_BINARY_DIR}/bench-report.md"
    USES_TERMINAL VERBATIM)

  # report.py's own tests (standard library only, well under a second).
  if(RIGID_BUILD_TESTS)
    add_test(NAME bench_report_py COMMAND "${Python3_EXECUTABLE}"
                                          "${CMAKE_CURRENT_SOURCE_DIR}/test_report.py")
  endif()
else()
  message(WARNING "python3 not found: the bench-report target is not available")
endif()
