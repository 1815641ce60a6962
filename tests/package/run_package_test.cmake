# Package test, run by CTest as `cmake -D... -P run_package_test.cmake`, in one of two modes:
#   MODE=install (the default): install the rigid build in RIGID_BUILD_DIR into
#     WORK_DIR/prefix (wiped first);
#   MODE=deb: build the Debian package with `cpack -G DEB` from RIGID_BUILD_DIR's
#     CPackConfig.cmake, check its file name, file list (dpkg-deb -c) and control fields
#     (dpkg-deb -f, against VERSION), and extract it (dpkg-deb -x) into WORK_DIR/root: the
#     prefix is WORK_DIR/root/usr.
# Then, against that prefix:
#   1. configure and build the consumer project CONSUMER_SOURCE_DIR with find_package(rigid),
#      check that find_package found rigid in the prefix, and run the consumer;
#   2. with PKG_CONFIG (a pkg-config executable), compile main.cpp with the flags of
#      `pkg-config --cflags rigid` read from the prefix's share/pkgconfig, and run it.
# Inputs: RIGID_BUILD_DIR, CONSUMER_SOURCE_DIR, WORK_DIR, CXX_COMPILER, BUILD_TYPE, GENERATOR,
# and optionally MODE, VERSION (MODE=deb), PKG_CONFIG, GENERATOR_PLATFORM, GENERATOR_TOOLSET,
# MAKE_PROGRAM, EXECUTABLE_SUFFIX, and WITH_CERES (ON: also the consumer of the ceres component).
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

# The output of a command that must succeed.
function(run_output out what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
                  ERROR_VARIABLE error)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "package test: ${what} failed (${result}): ${error}")
  endif()
  set(${out} "${output}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

set(config_args)
if(NOT "${BUILD_TYPE}" STREQUAL "")
  set(config_args --config "${BUILD_TYPE}")
endif()
if("${MODE}" STREQUAL "deb")
  if("${VERSION}" STREQUAL "")
    message(FATAL_ERROR "run_package_test.cmake: MODE=deb needs -DVERSION=...")
  endif()
  set(deb "${WORK_DIR}/librigid-dev_${VERSION}_all.deb")
  set(cpack_args)
  if(NOT "${BUILD_TYPE}" STREQUAL "")
    set(cpack_args -C "${BUILD_TYPE}")
  endif()
  run_step("cpack -G DEB" "${CMAKE_CPACK_COMMAND}" -G DEB --config
           "${RIGID_BUILD_DIR}/CPackConfig.cmake" -B "${WORK_DIR}" ${cpack_args})
  if(NOT EXISTS "${deb}")
    file(GLOB made "${WORK_DIR}/*.deb")
    message(FATAL_ERROR "package test: cpack made '${made}', expected '${deb}'")
  endif()

  run_output(listing "dpkg-deb -c" dpkg-deb -c "${deb}")
  foreach(
    file IN
    ITEMS ./usr/include/rigid/rigid.hpp
          ./usr/include/rigid/io.hpp
          ./usr/include/rigid/fmt.hpp
          ./usr/include/rigid/detail/io.hpp
          ./usr/share/cmake/rigid/rigidConfig.cmake
          ./usr/share/cmake/rigid/rigidConfigVersion.cmake
          ./usr/share/cmake/rigid/rigidTargets.cmake
          ./usr/share/pkgconfig/rigid.pc
          ./usr/share/doc/rigid/LICENSE
          ./usr/share/doc/rigid/README.md
          ./usr/share/doc/rigid/CHANGELOG.md
          ./usr/share/doc/rigid/docs/conventions.md)
    string(FIND "${listing}" " ${file}\n" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "package test: ${file} is not in ${deb}:\n${listing}")
    endif()
  endforeach()
  # Only what the package owns: nothing outside /usr, no build-tree or test files.
  string(REGEX MATCHALL " \\./[^ \n]*" paths "${listing}")
  foreach(path IN LISTS paths)
    string(STRIP "${path}" path)
    if(NOT path MATCHES "^\\./(usr/((include|share|share/doc|share/cmake)/)?)?$" AND NOT path MATCHES "^\\./usr/(include/rigid|share/(cmake/rigid|pkgconfig|doc/rigid))(/|$)")
      message(FATAL_ERROR "package test: ${deb} holds an unexpected ${path}")
    endif()
  endforeach()

  foreach(
    field_value IN
    ITEMS "Package=librigid-dev" "Version=${VERSION}" "Architecture=all"
          "Depends=libeigen3-dev (>= 3.4)" "Section=libdevel")
    string(FIND "${field_value}" "=" at)
    string(SUBSTRING "${field_value}" 0 ${at} field)
    math(EXPR at "${at} + 1")
    string(SUBSTRING "${field_value}" ${at} -1 expected)
    run_output(value "dpkg-deb -f ${field}" dpkg-deb -f "${deb}" "${field}")
    string(STRIP "${value}" value)
    if(NOT value STREQUAL expected)
      message(FATAL_ERROR "package test: ${field} is '${value}', expected '${expected}'")
    endif()
  endforeach()
  foreach(field IN ITEMS Maintainer Description)
    run_output(value "dpkg-deb -f ${field}" dpkg-deb -f "${deb}" "${field}")
    string(STRIP "${value}" value)
    if(value STREQUAL "")
      message(FATAL_ERROR "package test: the ${field} field of ${deb} is empty")
    endif()
  endforeach()

  run_step("extract ${deb}" dpkg-deb -x "${deb}" "${WORK_DIR}/root")
  set(prefix "${WORK_DIR}/root/usr")
  # The ceres component's files are the install's, checked by MODE=install; its consumer
  # compiles for a minute, so the package's tree builds the plain consumer only.
  set(WITH_CERES OFF)
else()
  run_step("install into ${prefix}" "${CMAKE_COMMAND}" --install "${RIGID_BUILD_DIR}" --prefix
           "${prefix}" ${config_args})
endif()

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

# pkg-config: the flags of the prefix's rigid.pc (which finds its prefix from its own place)
# build the same consumer without CMake.
if(NOT "${PKG_CONFIG}" STREQUAL "")
  set(ENV{PKG_CONFIG_PATH} "${prefix}/share/pkgconfig")
  run_output(version "pkg-config --modversion rigid" "${PKG_CONFIG}" --modversion rigid)
  string(STRIP "${version}" version)
  if(NOT "${VERSION}" STREQUAL "" AND NOT version STREQUAL VERSION)
    message(FATAL_ERROR "package test: pkg-config says rigid ${version}, expected ${VERSION}")
  endif()
  run_output(cflags "pkg-config --cflags rigid" "${PKG_CONFIG}" --cflags rigid)
  string(STRIP "${cflags}" cflags)
  message(STATUS "package test: pkg-config --cflags rigid: ${cflags}")
  separate_arguments(cflag_list UNIX_COMMAND "${cflags}")
  # The include directory it names is the prefix's.
  set(found_include OFF)
  foreach(flag IN LISTS cflag_list)
    if(flag MATCHES "^-I(.*)$")
      file(REAL_PATH "${CMAKE_MATCH_1}" dir)
      file(REAL_PATH "${prefix}/include" want)
      if(dir STREQUAL want)
        set(found_include ON)
      endif()
    endif()
  endforeach()
  if(NOT found_include)
    message(FATAL_ERROR "package test: pkg-config --cflags rigid ('${cflags}') names no -I${prefix}/include")
  endif()
  run_step("build the consumer with pkg-config's flags" "${CXX_COMPILER}" -std=c++17 ${cflag_list}
           "${CONSUMER_SOURCE_DIR}/main.cpp" -o "${consumer_bin}/consumer_pkgconfig")
  run_step("run the pkg-config consumer" "${consumer_bin}/consumer_pkgconfig")
endif()
message(STATUS "package test: passed")
