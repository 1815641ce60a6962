find_package(GTest REQUIRED)
include(GoogleTest)

# All unit-test sources, compiled into one executable. To add a test file, append it here.
set(RIGID_TEST_SOURCES
    test_lie_groups.cpp
    test_lie_groups_extended.cpp
    test_quaternion.cpp
    test_so3.cpp
    test_euler.cpp
    test_se3.cpp
    test_sim3.cpp
    test_se23.cpp
    test_chain.cpp
    test_kinematics.cpp
    test_rigid_body.cpp
    test_jacobians_so3.cpp
    test_jacobians_se3.cpp
    test_batch.cpp
    test_algorithms.cpp
    test_slerp.cpp
    test_migration.cpp
    test_spline.cpp
    test_io.cpp
    test_so2.cpp
    test_se2.cpp)

# GoogleTest's TYPED_TEST_SUITE(Suite, Types) leaves its `...` empty, which clang's -Wpedantic
# flags in C++17 (googletest issue #2271, left open: "turn the warning off"). The flag must come
# after rigid_warnings' -Wpedantic, hence an interface target linked after it.
add_library(rigid_test_flags INTERFACE)
target_compile_options(
  rigid_test_flags
  INTERFACE $<$<CXX_COMPILER_ID:Clang,AppleClang>:-Wno-gnu-zero-variadic-macro-arguments>)

# What the test build compiles and how CTest runs it. The CI presets (CMakePresets.json) use
# these so that each piece of work is done once per CI run: the unit tests under the
# sanitizers (dev, in shards) and once more with Clang; the Ceres tests, the header check, the
# bit-exact and accuracy tests and the docs' code blocks in the ci-clang workflow only (the
# sanitizers find nothing there that the unit tests do not reach). RIGID_TEST_UNIT_OPTIONS
# lets ci-clang build its unit and Ceres tests unoptimised: Clang's diagnostics do not depend on
# the optimisation level, nor do these tests' results on the x86-64 baseline target (no FMA to
# contract, no reassociation), and the optimiser's work on the suite's instantiations, Jet
# arithmetic above all, is most of that workflow's build. The tests of optimised code (native,
# bit-exact, accuracy, Python, docs, package) keep the build type's flags.
option(RIGID_TEST_CERES "Build the Ceres and autodiff tests (when Ceres is found)" ON)
option(RIGID_TEST_HEADERS "Compile every public header on its own (the header check)" ON)
option(RIGID_TEST_BITEXACT "Build test_batch.cpp without FMA contraction, its comparisons exact"
       ON)
option(RIGID_TEST_ACCURACY "Build and run the accuracy table against the 113-bit reference" ON)
option(RIGID_TEST_DOCS "Compile and run every C++ block of README.md and docs/*.md" ON)
set(RIGID_TEST_UNIT_OPTIONS
    ""
    CACHE STRING
          "Compile options added to the unit and Ceres test executables after the build type's \
(the ci-clang preset: -O0, where the targets that test optimised code keep -O3)")
set(RIGID_TEST_SHARDS
    "0"
    CACHE STRING
          "0: one CTest test per GoogleTest test; N > 0: each test executable as N CTest tests, \
its GoogleTest shards (one process start per shard, which a sanitizer build pays dearly)")

# A GoogleTest executable of rigid's tests: warnings as errors, the reference data read from the
# source tree, every test registered with CTest under LABEL (names prefixed by PREFIX), or with
# RIGID_TEST_SHARDS = N the executable's N shards (PREFIX<name>.shard<i>of<N>).
function(rigid_add_gtest_executable name label prefix)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rigid::rigid rigid_warnings rigid_test_flags
                                        GTest::gtest_main)
  target_compile_definitions(${name}
                             PRIVATE "RIGID_TEST_DATA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/data\"")
  if(RIGID_TEST_SHARDS GREATER 0)
    math(EXPR _last "${RIGID_TEST_SHARDS} - 1")
    foreach(_shard RANGE ${_last})
      set(_test "${prefix}${name}.shard${_shard}of${RIGID_TEST_SHARDS}")
      add_test(NAME ${_test} COMMAND ${name})
      set_tests_properties(
        ${_test} PROPERTIES LABELS ${label} ENVIRONMENT
                            "GTEST_TOTAL_SHARDS=${RIGID_TEST_SHARDS};GTEST_SHARD_INDEX=${_shard}")
    endforeach()
  else()
    gtest_discover_tests(
      ${name}
      TEST_PREFIX "${prefix}"
      DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS ${label})
  endif()
endfunction()

# On x86 without FMA instructions in the flags (no -mfma, no -march that has them) nothing can
# be contracted, so rigid_tests' copy of test_batch.cpp would run the same code as
# rigid_tests_bitexact's (below) under weaker assertions: there test_batch.cpp is compiled and
# run once, in rigid_tests_bitexact.
set(_rigid_unit_sources ${RIGID_TEST_SOURCES})
if(RIGID_TEST_BITEXACT AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  include(CheckCXXSourceCompiles)
  check_cxx_source_compiles(
    "#if !(defined(__x86_64__) || defined(__i386__)) || defined(__FMA__) || defined(__FMA4__)
#error the target may contract a * b + c
#endif
int main() { return 0; }"
    RIGID_TEST_NO_FMA_TARGET)
  if(RIGID_TEST_NO_FMA_TARGET)
    list(REMOVE_ITEM _rigid_unit_sources test_batch.cpp)
  endif()
endif()
rigid_add_gtest_executable(rigid_tests unit "" ${_rigid_unit_sources})
separate_arguments(_rigid_unit_options NATIVE_COMMAND "${RIGID_TEST_UNIT_OPTIONS}")
target_compile_options(rigid_tests PRIVATE ${_rigid_unit_options})
# The headers every unit-test file reads, parsed once per build (a precompiled header) rather
# than once per file. Each file still includes what it uses; that every public header compiles
# on its own is the header check's (below).
target_precompile_headers(rigid_tests PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry>
                          [["rigid/rigid.hpp"]])

# rigid/fmt.hpp's formatters, where {fmt} is installed (Debian libfmt-dev): one more source in
# the unit-test executable.
find_package(fmt QUIET CONFIG)
if(fmt_FOUND)
  target_sources(rigid_tests PRIVATE test_fmt.cpp)
  target_link_libraries(rigid_tests PRIVATE fmt::fmt)
endif()

# rigid with real autodiff scalars (ceres::Jet, Eigen::AutoDiffScalar) and rigid/ceres.hpp's
# manifolds and cost functions: one executable, two translation units (Ceres headers compile
# slowly), built when Ceres is found.
if(TARGET rigid::ceres AND RIGID_TEST_CERES)
  rigid_add_gtest_executable(rigid_tests_ceres ceres "" test_autodiff.cpp test_ceres.cpp)
  target_link_libraries(rigid_tests_ceres PRIVATE rigid::ceres GTest::gmock)
  target_compile_options(rigid_tests_ceres PRIVATE ${_rigid_unit_options})
endif()

# The register-level SIMD paths (AVX in batch.hpp, AVX2 + FMA in se3.hpp's Jacobians) compile
# only when the target has those instructions, which the default x86-64 (SSE2) builds above do
# not: with RIGID_TEST_NATIVE the tests that reach them run once more, built for this machine.
if(RIGID_TEST_NATIVE)
  rigid_add_gtest_executable(rigid_tests_native native "native." test_batch.cpp
                             test_jacobians_se3.cpp)
  target_compile_options(rigid_tests_native PRIVATE -march=native)
  # GCC 12's AVX-512 intrinsics and -Wmaybe-uninitialized: see bench/CMakeLists.txt.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(rigid_tests_native PRIVATE -Wno-maybe-uninitialized)
  endif()
endif()

# Scalar and batch agree bit for bit where they evaluate the same formula (the one function of
# include/rigid/detail/formulas/): test_batch.cpp once more, compiled without FMA contraction,
# its same-formula comparisons exact instead of within 2 ulp (RIGID_TEST_BITEXACT); kernels
# whose scalar path calls libm keep their derived bound. Twice: for the default target, and
# with AVX2 (-mavx2), where the AVX register kernels compile. Not with -march=native: where
# the target has FMA instructions, GCC 12's vectoriser fuses alternating multiply-add and
# multiply-subtract lanes (vfmaddsub, vfmsubadd) even under -ffp-contract=off, so there only
# the 2-ulp bound of rigid_tests_native holds.
if(RIGID_TEST_BITEXACT AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  rigid_add_gtest_executable(rigid_tests_bitexact unit "bitexact." test_batch.cpp)
  target_compile_options(rigid_tests_bitexact PRIVATE -ffp-contract=off)
  target_compile_definitions(rigid_tests_bitexact PRIVATE RIGID_TEST_BITEXACT=1)
  if(RIGID_TEST_NATIVE)
    rigid_add_gtest_executable(rigid_tests_bitexact_avx2 native "bitexact_avx2." test_batch.cpp)
    target_compile_options(rigid_tests_bitexact_avx2 PRIVATE -mavx2 -ffp-contract=off)
    target_compile_definitions(rigid_tests_bitexact_avx2 PRIVATE RIGID_TEST_BITEXACT=1)
  endif()
endif()

# Where the build dispatches (GCC or Clang on x86-64, RIGID_BATCH_DISPATCH), test_batch.cpp's
# tests take the AVX register tier by default on a CPU that has AVX; they run once more at the
# baseline level (RIGID_BATCH_ISA=baseline), so that every level this machine can execute is
# tested.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND RIGID_BATCH_DISPATCH)
  if(TARGET rigid_tests_bitexact)
    set(_rigid_batch_exe rigid_tests_bitexact)
  else()
    set(_rigid_batch_exe rigid_tests)
  endif()
  add_test(NAME isa_baseline.${_rigid_batch_exe} COMMAND ${_rigid_batch_exe}
                                                         --gtest_filter=Batch*:*/BatchTest*)
  set_tests_properties(isa_baseline.${_rigid_batch_exe} PROPERTIES LABELS unit ENVIRONMENT
                                                                   RIGID_BATCH_ISA=baseline)
  add_test(NAME isa_invalid.${_rigid_batch_exe} COMMAND ${_rigid_batch_exe}
                                                        --gtest_filter=BatchIsa.*)
  set_tests_properties(isa_invalid.${_rigid_batch_exe} PROPERTIES LABELS unit ENVIRONMENT
                                                                  RIGID_BATCH_ISA=avx-512)
endif()

# The accuracy table: every kernel against a higher-precision reference (its own executable).
if(RIGID_TEST_ACCURACY)
  add_subdirectory(accuracy)
endif()

# ---------------------------------------------------------------------------------------------
# Package test: install into a prefix inside the build tree, then configure, build and run the
# consumer project in tests/package/ against it with find_package(rigid).
# ---------------------------------------------------------------------------------------------
if(RIGID_INSTALL)
  get_property(_rigid_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
  if(_rigid_multi_config)
    set(_rigid_package_config "$<CONFIG>")
  else()
    set(_rigid_package_config "${CMAKE_BUILD_TYPE}")
  endif()
  set(_rigid_package_ceres OFF)
  if(TARGET rigid_ceres)
    set(_rigid_package_ceres ON)
  endif()
  # pkg-config checks the installed rigid.pc where it is installed (Debian: pkg-config).
  find_program(RIGID_PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf)
  if(NOT RIGID_PKG_CONFIG_EXECUTABLE)
    set(RIGID_PKG_CONFIG_EXECUTABLE "")
    message(STATUS "rigid: the package tests skip rigid.pc (no pkg-config: apt-get install pkg-config)")
  endif()
  set(_rigid_package_args
      "-DRIGID_BUILD_DIR=${PROJECT_BINARY_DIR}"
      "-DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package"
      "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DBUILD_TYPE=${_rigid_package_config}"
      "-DGENERATOR=${CMAKE_GENERATOR}"
      "-DGENERATOR_PLATFORM=${CMAKE_GENERATOR_PLATFORM}"
      "-DGENERATOR_TOOLSET=${CMAKE_GENERATOR_TOOLSET}"
      "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
      "-DEXECUTABLE_SUFFIX=${CMAKE_EXECUTABLE_SUFFIX}"
      "-DWITH_CERES=${_rigid_package_ceres}"
      "-DPKG_CONFIG=${RIGID_PKG_CONFIG_EXECUTABLE}"
      "-DVERSION=${PROJECT_VERSION}")
  add_test(NAME package
           COMMAND "${CMAKE_COMMAND}" ${_rigid_package_args}
                   "-DWORK_DIR=${PROJECT_BINARY_DIR}/package-test" -DMODE=install -P
                   "${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.cmake")
  set_tests_properties(package PROPERTIES LABELS package TIMEOUT 300)
  # The Debian package (CPack's DEB generator), where dpkg-deb is there to inspect it.
  find_program(RIGID_DPKG_DEB_EXECUTABLE dpkg-deb)
  if(RIGID_DPKG_DEB_EXECUTABLE)
    add_test(NAME package_deb
             COMMAND "${CMAKE_COMMAND}" ${_rigid_package_args}
                     "-DWORK_DIR=${PROJECT_BINARY_DIR}/package-deb-test" -DMODE=deb -P
                     "${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.cmake")
    set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 300)
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# Every public header compiles on its own: one generated translation unit per header, which
# includes nothing else, built as an object library (a missing #include fails the build).
# ---------------------------------------------------------------------------------------------
# Off (RIGID_TEST_HEADERS) where another build of the same tree checks them.
if(RIGID_TEST_HEADERS)
  # Public subfolders (rigid/batch/...) are included; detail/ is private and reached through them.
  file(
    GLOB_RECURSE _rigid_public_headers CONFIGURE_DEPENDS
    RELATIVE "${PROJECT_SOURCE_DIR}/include"
    "${PROJECT_SOURCE_DIR}/include/rigid/*.hpp")
  list(FILTER _rigid_public_headers EXCLUDE REGEX "/detail/")
  # rigid/ceres.hpp needs Ceres: checked (with rigid::ceres) only when Ceres is found.
  if(NOT TARGET rigid::ceres)
    list(FILTER _rigid_public_headers EXCLUDE REGEX "^rigid/ceres\\.hpp$")
  endif()
  # rigid/fmt.hpp needs {fmt}: checked (with fmt::fmt) only when fmt is found.
  if(NOT fmt_FOUND)
    list(FILTER _rigid_public_headers EXCLUDE REGEX "^rigid/fmt\\.hpp$")
  endif()
  set(_rigid_header_check_sources)
  foreach(_header IN LISTS _rigid_public_headers)
    # rigid/batch/so3.hpp -> header_check/batch_so3.cpp (unique per header).
    string(REGEX REPLACE "^rigid/(.*)\\.hpp$" "\\1" _name "${_header}")
    string(REPLACE "/" "_" _name "${_name}")
    set(_source "${CMAKE_CURRENT_BINARY_DIR}/header_check/${_name}.cpp")
    file(CONFIGURE OUTPUT "${_source}" CONTENT "#include \"${_header}\"\n")
    list(APPEND _rigid_header_check_sources "${_source}")
  endforeach()
  add_library(rigid_header_check OBJECT ${_rigid_header_check_sources})
  target_link_libraries(rigid_header_check PRIVATE rigid::rigid rigid_warnings)
  if(TARGET rigid::ceres)
    target_link_libraries(rigid_header_check PRIVATE rigid::ceres)
  endif()
  if(fmt_FOUND)
    target_link_libraries(rigid_header_check PRIVATE fmt::fmt)
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# rigid with -fno-exceptions: the try_ factories on good and bad input, and the documented
# abort of a throwing factory (a contract violation there).
# ---------------------------------------------------------------------------------------------
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_executable(rigid_no_exceptions no_exceptions/main.cpp)
  target_link_libraries(rigid_no_exceptions PRIVATE rigid::rigid rigid_warnings)
  target_compile_options(rigid_no_exceptions PRIVATE -fno-exceptions)
  add_test(NAME no_exceptions COMMAND rigid_no_exceptions)
  add_test(NAME no_exceptions_abort COMMAND rigid_no_exceptions abort)
  add_test(NAME no_exceptions_batch_abort COMMAND rigid_no_exceptions batch_abort)
  set_tests_properties(no_exceptions no_exceptions_abort no_exceptions_batch_abort
                       PROPERTIES LABELS no_exceptions)
  set_tests_properties(
    no_exceptions_abort
    PROPERTIES PASS_REGULAR_EXPRESSION "contract violation [^:]*: rigid::SO3::from_matrix: det R"
               FAIL_REGULAR_EXPRESSION "FAILED")
  # The batch kernel names the bad column (1) and the scalar factory's reason.
  set_tests_properties(
    no_exceptions_batch_abort
    PROPERTIES PASS_REGULAR_EXPRESSION
               "contract violation [^:]*: rigid::batch::from_matrix: column 1: rigid::SO3::from_matrix: det R"
               FAIL_REGULAR_EXPRESSION "FAILED")
endif()
