cmake_minimum_required(VERSION 3.25)

project(
  rigid
  VERSION 0.1.0
  DESCRIPTION "Header-only rigid-body geometry (SO3, SE3, quaternions, Euler angles) over Eigen"
  LANGUAGES CXX)

include(GNUInstallDirs)

# Everything beyond the library target itself is opt-in for projects that embed rigid with
# add_subdirectory(); as the top-level project all of it is on.
option(RIGID_BUILD_TESTS "Build the rigid unit tests and the package test" ${PROJECT_IS_TOP_LEVEL})
option(RIGID_BUILD_BENCHMARKS "Build the rigid benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(RIGID_BUILD_EXAMPLES "Build the rigid examples" ${PROJECT_IS_TOP_LEVEL})
option(RIGID_INSTALL "Generate the rigid install rules" ${PROJECT_IS_TOP_LEVEL})
option(RIGID_BENCH_NATIVE "Compile the benchmarks (only them) with -march=native" OFF)
option(RIGID_TEST_NATIVE
       "Also build the tests of the SIMD code paths with -march=native (rigid_tests_native)" OFF)
option(RIGID_WARNINGS_AS_ERRORS "Add -Werror to the warnings of rigid's own targets" ON)
option(RIGID_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (Clang only)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Optional: Ceres Solver >= 2.1 (the ceres::Manifold API; Debian libceres-dev) for
# rigid/ceres.hpp, its tests, the pose-graph example and its benchmarks.
find_package(Ceres 2.1 QUIET CONFIG)

# ---------------------------------------------------------------------------------------------
# The library
# ---------------------------------------------------------------------------------------------
add_library(rigid INTERFACE)
add_library(rigid::rigid ALIAS rigid)
target_include_directories(rigid INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rigid INTERFACE cxx_std_17)
target_link_libraries(rigid INTERFACE Eigen3::Eigen)

# rigid::ceres: rigid plus Ceres, for rigid/ceres.hpp (find_package(rigid COMPONENTS ceres)).
if(Ceres_FOUND)
  add_library(rigid_ceres INTERFACE)
  add_library(rigid::ceres ALIAS rigid_ceres)
  set_target_properties(rigid_ceres PROPERTIES EXPORT_NAME ceres)
  target_link_libraries(rigid_ceres INTERFACE rigid Ceres::ceres)
endif()

# ---------------------------------------------------------------------------------------------
# Our own targets (tests, benchmarks, examples)
# ---------------------------------------------------------------------------------------------
if(RIGID_BUILD_TESTS
   OR RIGID_BUILD_BENCHMARKS
   OR RIGID_BUILD_EXAMPLES
   OR RIGID_BUILD_FUZZERS)
  if(PROJECT_IS_TOP_LEVEL)
    # Plain -std=c++17 rather than gnu++17 for our own targets; consumers choose their own.
    set(CMAKE_CXX_EXTENSIONS OFF)
  endif()

  # Warnings for rigid's own targets only: not installed, not exported. -Wshadow and
  # -Wconversion hold every own target (tests, examples, benchmarks, header check) to explicit
  # casts: the tests instantiate everything for float, double and a dual number, where an
  # implicit double -> float or long double -> double conversion silently loses precision.
  add_library(rigid_warnings INTERFACE)
  target_compile_options(
    rigid_warnings
    INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Wpedantic;-Wshadow;-Wconversion>
              $<$<AND:$<BOOL:${RIGID_WARNINGS_AS_ERRORS}>,$<CXX_COMPILER_ID:GNU,Clang,AppleClang>>:-Werror>)
endif()

if(RIGID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RIGID_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(RIGID_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(RIGID_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---------------------------------------------------------------------------------------------
# Installation: headers, rigidTargets (rigid::rigid), rigidConfig + version file
# ---------------------------------------------------------------------------------------------
if(RIGID_INSTALL)
  include(CMakePackageConfigHelpers)

  set(RIGID_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/rigid")

  install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/rigid" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

  install(TARGETS rigid EXPORT rigidTargets)
  install(
    EXPORT rigidTargets
    NAMESPACE rigid::
    DESTINATION "${RIGID_INSTALL_CMAKEDIR}")
  # The ceres component in its own export set: plain find_package(rigid) never loads it, so
  # it needs no Ceres.
  if(TARGET rigid_ceres)
    install(TARGETS rigid_ceres EXPORT rigidCeresTargets)
    install(
      EXPORT rigidCeresTargets
      NAMESPACE rigid::
      DESTINATION "${RIGID_INSTALL_CMAKEDIR}")
  endif()

  configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/rigidConfig.cmake.in" "${PROJECT_BINARY_DIR}/rigidConfig.cmake"
    INSTALL_DESTINATION "${RIGID_INSTALL_CMAKEDIR}")
  write_basic_package_version_file(
    "${PROJECT_BINARY_DIR}/rigidConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES "${PROJECT_BINARY_DIR}/rigidConfig.cmake"
                "${PROJECT_BINARY_DIR}/rigidConfigVersion.cmake"
          DESTINATION "${RIGID_INSTALL_CMAKEDIR}")
endif()
