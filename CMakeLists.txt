cmake_minimum_required(VERSION 3.25)

# The version is written once, in include/rigid/version.hpp; project() takes it from there.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/include/rigid/version.hpp" _rigid_version_lines
     REGEX "^#define RIGID_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(_part IN ITEMS MAJOR MINOR PATCH)
  string(REGEX MATCH "RIGID_VERSION_${_part} ([0-9]+)" _match "${_rigid_version_lines}")
  if(NOT _match)
    message(FATAL_ERROR "include/rigid/version.hpp: no '#define RIGID_VERSION_${_part} <n>'")
  endif()
  set(_rigid_version_${_part} "${CMAKE_MATCH_1}")
endforeach()

project(
  rigid
  VERSION ${_rigid_version_MAJOR}.${_rigid_version_MINOR}.${_rigid_version_PATCH}
  DESCRIPTION
    "Header-only rigid-body geometry (SO3, SE3, quaternions, Euler angles) over Eigen; MIT licence"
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
option(RIGID_BATCH_DISPATCH
       "Portable x86-64 builds (GCC, Clang) run the batch kernels' AVX register code where the CPU has AVX (off: RIGID_NO_DISPATCH)"
       ON)
option(RIGID_WARNINGS_AS_ERRORS "Add -Werror to the warnings of rigid's own targets" ON)
option(RIGID_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (Clang only)" OFF)
option(RIGID_BUILD_DOCS "Build the API reference with Doxygen (target docs; needs doxygen and doxygen-awesome-css)"
       OFF)
# The Python module (python/): on by default for the top-level build when pybind11 and a
# Python 3 with NumPy are found. The interpreter is searched for as Debian's /usr/bin/python3
# first: an interpreter earlier on PATH (pyenv, a venv) may lack NumPy. Sanitizer builds skip
# it: an ASan-instrumented extension cannot be imported by a plain python3.
option(RIGID_BUILD_PYTHON "Build the rigid Python module (needs pybind11, Python 3, NumPy)"
       ${PROJECT_IS_TOP_LEVEL})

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
if(NOT RIGID_BATCH_DISPATCH)
  target_compile_definitions(rigid INTERFACE RIGID_NO_DISPATCH)
endif()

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
  # casts: the tests instantiate everything for float, double and autodiff numbers, where an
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
  # The project's own files: version header, README commands, docs' code blocks.
  add_subdirectory(tests/project)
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

if(RIGID_BUILD_DOCS)
  add_subdirectory(docs)
endif()

if(RIGID_BUILD_PYTHON)
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    message(STATUS "rigid: the Python module is skipped in this sanitizer build "
                   "(python3 cannot load an ASan-instrumented extension)")
  else()
    if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
      set(Python3_EXECUTABLE /usr/bin/python3)
    endif()
    find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy)
    find_package(pybind11 2.10 CONFIG QUIET)
    if(Python3_FOUND
       AND Python3_NumPy_FOUND
       AND pybind11_FOUND)
      add_subdirectory(python)
    else()
      message(STATUS "rigid: the Python module is skipped (needs pybind11, Python 3 and NumPy: "
                     "apt-get install pybind11-dev python3-dev python3-numpy)")
    endif()
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# Installation: headers, rigidTargets (rigid::rigid), rigidConfig + version file, LICENSE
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
  install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
  # The documentation travels with the headers: the README, the changelog and docs/*.md.
  file(GLOB _rigid_doc_pages CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/*.md")
  install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/CHANGELOG.md"
          DESTINATION "${CMAKE_INSTALL_DOCDIR}")
  install(FILES ${_rigid_doc_pages} DESTINATION "${CMAKE_INSTALL_DOCDIR}/docs")

  # pkg-config (rigid.pc) for build systems that read it (Meson, Make, Bazel rules): in the
  # arch-independent share/pkgconfig, as the library is header-only.
  set(RIGID_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_DATADIR}/pkgconfig")
  file(RELATIVE_PATH RIGID_PC_RELATIVE_PREFIX "/prefix/${RIGID_INSTALL_PKGCONFIGDIR}" "/prefix")
  string(REGEX REPLACE "/$" "" RIGID_PC_RELATIVE_PREFIX "${RIGID_PC_RELATIVE_PREFIX}")
  configure_file("${PROJECT_SOURCE_DIR}/cmake/rigid.pc.in" "${PROJECT_BINARY_DIR}/rigid.pc" @ONLY)
  install(FILES "${PROJECT_BINARY_DIR}/rigid.pc" DESTINATION "${RIGID_INSTALL_PKGCONFIGDIR}")

  # Nothing that is built is installed (the library is headers), so installing, and CPack's
  # preinstall step, need not build the tests and benchmarks first.
  set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
  include(cmake/RigidCPack.cmake)
endif()
