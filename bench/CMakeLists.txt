find_package(benchmark REQUIRED)

# All benchmark sources, compiled into one executable. To add a benchmark file, append it here.
set(RIGID_BENCH_SOURCES
    bench_so3.cpp
    bench_euler.cpp
    bench_se3.cpp
    bench_kinematics.cpp
    bench_jacobians_so3.cpp
    bench_jacobians_se3.cpp
    bench_batch.cpp)

set(RIGID_BENCH_MIN_TIME
    "0.2"
    CACHE STRING "Minimum time per benchmark in seconds for the bench-report target")

add_executable(rigid_bench ${RIGID_BENCH_SOURCES})
target_link_libraries(rigid_bench PRIVATE rigid::rigid rigid_warnings benchmark::benchmark_main)
if(RIGID_BENCH_NATIVE)
  target_compile_options(rigid_bench PRIVATE -march=native)
endif()

# bench-report: run every benchmark with repetitions, keep the JSON, turn it into Markdown.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  # Describe the compiler and flags of rigid_bench in the report header.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _rigid_bench_config)
  set(_rigid_bench_flags "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_BUILD_TYPE}:")
  string(APPEND _rigid_bench_flags " ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_rigid_bench_config}}")
  if(RIGID_BENCH_NATIVE)
    string(APPEND _rigid_bench_flags " -march=native")
  endif()
  string(REGEX REPLACE " +" " " _rigid_bench_flags "${_rigid_bench_flags}")
  string(STRIP "${_rigid_bench_flags}" _rigid_bench_flags)

  add_custom_target(
    bench-report
    COMMAND
      rigid_bench "--benchmark_out=${CMAKE_BINARY_DIR}/bench.json" --benchmark_out_format=json
      --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
      "--benchmark_min_time=${RIGID_BENCH_MIN_TIME}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/report.py"
            "${CMAKE_BINARY_DIR}/bench.json" "--flags=${_rigid_bench_flags}" --output
            "${CMAKE_BINARY_DIR}/bench-report.md"
    COMMAND "${CMAKE_COMMAND}" -E cat "${CMAKE_BINARY_DIR}/bench-report.md"
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
    COMMENT "Running rigid_bench and writing ${CMAKE_BINARY_DIR}/bench-report.md"
    USES_TERMINAL VERBATIM)
else()
  message(WARNING "python3 not found: the bench-report target is not available")
endif()
