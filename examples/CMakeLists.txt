# Works both from the top level (add_subdirectory(examples), using the in-tree rigid::rigid)
# and as its own project against an installed rigid:
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=<rigid prefix>
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(rigid_examples LANGUAGES CXX)
  option(RIGID_BUILD_TESTS "Add the examples' CTest tests" ON)
  if(RIGID_BUILD_TESTS)
    enable_testing()
  endif()
endif()

if(NOT TARGET rigid::rigid)
  find_package(rigid REQUIRED OPTIONAL_COMPONENTS ceres)
endif()

# Every example lands in <build>/bin (e.g. build/tour/bin/rigid-tour with the tour preset).
set(RIGID_EXAMPLES_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# rigid_add_example(<name> <sources>...): an executable linked to rigid::rigid (and to the
# project's warnings when built from the top level). Add extra libraries afterwards with
# target_link_libraries(<name> PRIVATE ...).
function(rigid_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rigid::rigid)
  if(TARGET rigid_warnings)
    target_link_libraries(${name} PRIVATE rigid_warnings)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                           "${RIGID_EXAMPLES_OUTPUT_DIRECTORY}")
endfunction()

# The tour needs nothing but rigid (and Eigen).
rigid_add_example(rigid-tour tour.cpp)

# run-tour builds the tour and runs it: the build target of the `tour` workflow preset, so that
# `cmake --workflow --preset tour` on a fresh clone compiles this one program and prints it.
add_custom_target(
  run-tour
  COMMAND rigid-tour
  COMMENT "Running rigid-tour"
  USES_TERMINAL VERBATIM)

# The command-line tools parse their options with CLI11 (Debian libcli11-dev installs its config
# under /usr/share/cmake/CLI11). Their tests need them, so with tests CLI11 is required; without
# (the tour preset) the tools are skipped when CLI11 is missing.
if(RIGID_BUILD_TESTS)
  find_package(CLI11 CONFIG REQUIRED)
else()
  find_package(CLI11 CONFIG QUIET)
  if(NOT CLI11_FOUND)
    message(STATUS "CLI11 not found: building the tour only, not the command-line tools")
    return()
  endif()
endif()

rigid_add_example(rigid-convert convert.cpp)
target_link_libraries(rigid-convert PRIVATE CLI11::CLI11)

rigid_add_example(rigid-chain chain.cpp)
target_link_libraries(rigid-chain PRIVATE CLI11::CLI11)

rigid_add_example(rigid-align align.cpp)
target_link_libraries(rigid-align PRIVATE CLI11::CLI11)

rigid_add_example(quadrotor-sim quadrotor.cpp)
target_link_libraries(quadrotor-sim PRIVATE CLI11::CLI11)

# The pose-graph solver needs Ceres (rigid::ceres, rigid/ceres.hpp).
if(TARGET rigid::ceres)
  rigid_add_example(rigid-posegraph posegraph.cpp)
  target_link_libraries(rigid-posegraph PRIVATE rigid::ceres CLI11::CLI11)
endif()

if(RIGID_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(tests_dir "${CMAKE_CURRENT_SOURCE_DIR}/tests")

  # The tour's printed numbers against the notes' values and closed forms.
  add_test(NAME tour COMMAND Python3::Interpreter "${tests_dir}/check_tour.py"
                             $<TARGET_FILE:rigid-tour>)

  # The converter's number parser on its own (no Eigen, compiles in a moment).
  add_executable(test_parse_numbers tests/test_parse_numbers.cpp)
  if(TARGET rigid_warnings)
    target_link_libraries(test_parse_numbers PRIVATE rigid_warnings)
  endif()
  target_compile_features(test_parse_numbers PRIVATE cxx_std_17)
  add_test(NAME convert_parse_numbers COMMAND test_parse_numbers)
  # Round trips of every pair, closed-form values, bad inputs, a 10^5-line stream.
  add_test(NAME convert COMMAND Python3::Interpreter "${tests_dir}/check_convert.py"
                                $<TARGET_FILE:rigid-convert>)

  # The notes' revolute-prismatic T_03 and Jacobians in closed form; --joint and --file.
  add_test(NAME chain COMMAND Python3::Interpreter "${tests_dir}/check_chain.py"
                              $<TARGET_FILE:rigid-chain>)

  # Generated trajectories with a known transform and noise: alignment, ATE, RPE, bad files.
  add_test(NAME align COMMAND Python3::Interpreter "${tests_dir}/check_align.py"
                              $<TARGET_FILE:rigid-align> "${CMAKE_CURRENT_BINARY_DIR}/align_check")

  # Hover holds, upsets and steps settle, the circle tracks (tolerances in the script).
  add_test(NAME quadrotor COMMAND Python3::Interpreter "${tests_dir}/check_quadrotor.py"
                                  $<TARGET_FILE:quadrotor-sim>)

  # The plot script writes a PNG. It needs matplotlib (Debian python3-matplotlib), which a
  # pyenv or venv interpreter found first may lack: fall back to the system's, else skip.
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import matplotlib" RESULT_VARIABLE no_mpl
                  OUTPUT_QUIET ERROR_QUIET)
  set(plot_python "${Python3_EXECUTABLE}")
  if(no_mpl AND EXISTS /usr/bin/python3)
    set(plot_python /usr/bin/python3)
  endif()
  add_test(NAME quadrotor_plot
           COMMAND "${plot_python}" "${tests_dir}/check_plot.py" $<TARGET_FILE:quadrotor-sim>
                   "${CMAKE_CURRENT_SOURCE_DIR}/plot_quadrotor.py"
                   "${CMAKE_CURRENT_BINARY_DIR}/quadrotor_plot")
  set_tests_properties(quadrotor_plot PROPERTIES SKIP_RETURN_CODE 77)

  # The small sphere graph: the optimum against the truth and against Ceres's own quaternion
  # manifold, bad input, and the plot. The generator needs numpy (Debian python3-numpy).
  if(TARGET rigid-posegraph)
    add_test(NAME posegraph
             COMMAND "${plot_python}" "${tests_dir}/check_posegraph.py" $<TARGET_FILE:rigid-posegraph>
                     "${CMAKE_CURRENT_SOURCE_DIR}/make_sphere_graph.py"
                     "${CMAKE_CURRENT_SOURCE_DIR}/plot_posegraph.py"
                     "${CMAKE_CURRENT_BINARY_DIR}/posegraph")
    set_tests_properties(posegraph PROPERTIES LABELS example)
  endif()

  set_tests_properties(tour convert_parse_numbers convert chain align quadrotor quadrotor_plot
                       PROPERTIES LABELS example)
endif()
