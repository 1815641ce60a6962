# Package test, run by CTest as `cmake -D... -P run_package_test.cmake`:
#   1. install the rigid build in RIGID_BUILD_DIR into WORK_DIR/prefix (wiped first),
#   2. configure and build the consumer project CONSUMER_SOURCE_DIR against that prefix,
#   3. check that find_package found rigid in the prefix, and run the consumer.
# Inputs: RIGID_BUILD_DIR, CONSUMER_SOURCE_DIR, WORK_DIR, CXX_COMPILER, BUILD_TYPE, GENERATOR,
# and optionally GENERATOR_PLATFORM, GENERATOR_TOOLSET, MAKE_PROGRAM, EXECUTABLE_SUFFIX, and
# WITH_CERES (ON: also the consumer of the ceres component).
cmake_minimum_required(VERSION 3.25)

foreach(var IN ITEMS RIGID_BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR CXX_COMPILER GENERATOR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_package_test.cmake: -D${var}=... is required")
  endif()
endforeach()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer")
set(consumer_bin "${WORK_DIR}/bin")

function(run_step what)
  message(STATUS "package test: ${what}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result COMMAND_ECHO STDOUT)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "package test: ${what} failed (${result})")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

set(config_args)
if(NOT "${BUILD_TYPE}" STREQUAL "")
  set(config_args --config "${BUILD_TYPE}")
endif()
run_step("install into ${prefix}" "${CMAKE_COMMAND}" --install "${RIGID_BUILD_DIR}" --prefix
         "${prefix}" ${config_args})

set(configure_args -S "${CONSUMER_SOURCE_DIR}" -B "${consumer_build}" -G "${GENERATOR}"
                   "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_PREFIX_PATH=${prefix}"
                   "-DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON"
                   "-DCMAKE_RUNTIME_OUTPUT_DIRECTORY=${consumer_bin}")
if(NOT "${GENERATOR_PLATFORM}" STREQUAL "")
  list(APPEND configure_args -A "${GENERATOR_PLATFORM}")
endif()
if(NOT "${GENERATOR_TOOLSET}" STREQUAL "")
  list(APPEND configure_args -T "${GENERATOR_TOOLSET}")
endif()
if(NOT "${MAKE_PROGRAM}" STREQUAL "")
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(NOT "${BUILD_TYPE}" STREQUAL "")
  # Multi-config generators would otherwise put the binary in a per-config subdirectory.
  string(TOUPPER "${BUILD_TYPE}" build_type_upper)
  list(APPEND configure_args "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
       "-DCMAKE_RUNTIME_OUTPUT_DIRECTORY_${build_type_upper}=${consumer_bin}")
endif()
if(WITH_CERES)
  list(APPEND configure_args -DRIGID_PACKAGE_TEST_CERES=ON)
endif()
run_step("configure the consumer" "${CMAKE_COMMAND}" ${configure_args})

# find_package must have used the freshly installed package, not some other rigid.
file(STRINGS "${consumer_build}/CMakeCache.txt" rigid_dir_line REGEX "^rigid_DIR:")
string(REGEX REPLACE "^rigid_DIR:[A-Z]+=" "" rigid_dir "${rigid_dir_line}")
if(NOT rigid_dir STREQUAL "${prefix}/share/cmake/rigid")
  message(FATAL_ERROR "package test: rigid was found in '${rigid_dir}', "
                      "expected '${prefix}/share/cmake/rigid'")
endif()

# The licence travels with the headers.
if(NOT EXISTS "${prefix}/share/doc/rigid/LICENSE")
  message(FATAL_ERROR "package test: ${prefix}/share/doc/rigid/LICENSE was not installed")
endif()

run_step("build the consumer" "${CMAKE_COMMAND}" --build "${consumer_build}" ${config_args})
run_step("run the consumer" "${consumer_bin}/consumer${EXECUTABLE_SUFFIX}")
if(WITH_CERES)
  run_step("run the ceres consumer" "${consumer_bin}/consumer_ceres${EXECUTABLE_SUFFIX}")
endif()
message(STATUS "package test: passed")
