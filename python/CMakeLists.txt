# The `rigid` Python package: the extension rigid/_core (three translation units: the Euler
# kernels' 24 instantiations and the algorithms build in parallel with the rest) and the
# pure-Python modules, assembled in ${CMAKE_CURRENT_BINARY_DIR} so that
# PYTHONPATH=<build>/python imports it.

# NO_EXTRAS: no LTO, whose serial link step costs more build time than it gains here.
pybind11_add_module(rigid_python_core MODULE NO_EXTRAS src/module.cpp src/euler.cpp
                    src/algorithms.cpp)
set_target_properties(
  rigid_python_core
  PROPERTIES OUTPUT_NAME _core
             LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/rigid"
             CXX_VISIBILITY_PRESET hidden)
target_link_libraries(rigid_python_core PRIVATE rigid::rigid)
# The kernels keep quaternion <-> matrix, compose and rotate in AVX registers where the
# compiler may use AVX: for a module built where it runs (cmake --install from source), the
# build machine's instruction set. OFF builds a module for any x86-64.
option(RIGID_PYTHON_NATIVE "Compile the Python extension with -march=native" ON)
if(RIGID_PYTHON_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(rigid_python_core PRIVATE -march=native)
  # GCC 12's AVX-512 intrinsics and -Wmaybe-uninitialized: see bench/CMakeLists.txt.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(rigid_python_core PRIVATE -Wno-maybe-uninitialized)
  endif()
endif()
# pybind11's own headers are not -Wshadow / -Wconversion clean: the strict set applies to
# rigid's targets that include only rigid and Eigen.
target_compile_options(
  rigid_python_core
  PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall;-Wextra;-Wpedantic>
          $<$<AND:$<BOOL:${RIGID_WARNINGS_AS_ERRORS}>,$<CXX_COMPILER_ID:GNU,Clang>>:-Werror>)

set(RIGID_PYTHON_SOURCES
    rigid/__init__.py rigid/_rotation.py rigid/_slerp.py rigid/_transform.py rigid/so3.py
    rigid/se3.py rigid/euler.py rigid/__init__.pyi rigid/so3.pyi rigid/se3.pyi rigid/euler.pyi
    rigid/py.typed)
set(_rigid_py_copies)
foreach(f IN LISTS RIGID_PYTHON_SOURCES)
  add_custom_command(
    OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/${f}"
            "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${f}")
  list(APPEND _rigid_py_copies "${CMAKE_CURRENT_BINARY_DIR}/${f}")
endforeach()
# `cmake --build <dir> --target rigid_python` builds the package: the extension and the copies.
add_custom_target(rigid_python ALL DEPENDS rigid_python_core ${_rigid_py_copies})

message(STATUS "rigid: the Python module builds into ${CMAKE_CURRENT_BINARY_DIR}/rigid "
               "(PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}, ${Python3_EXECUTABLE})")

if(RIGID_BUILD_TESTS)
  add_test(
    NAME python_tests
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
            "${CMAKE_CURRENT_SOURCE_DIR}/tests"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
                                               LABELS python)
endif()

# cmake --install: the package into site-packages of the interpreter found (Python3_SITEARCH
# relative to its prefix, so that --prefix redirects it), or RIGID_PYTHON_INSTALL_DIR.
if(NOT DEFINED RIGID_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
            "import sysconfig; print(sysconfig.get_path('platlib', vars={'platbase': '.'}))"
    OUTPUT_VARIABLE _rigid_site
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  # Debian's scheme adds local/ (it installs under /usr/local): relative to the prefix without it.
  string(REGEX REPLACE "^\\./" "" _rigid_site "${_rigid_site}")
  string(REGEX REPLACE "^local/" "" _rigid_site "${_rigid_site}")
  set(RIGID_PYTHON_INSTALL_DIR "${_rigid_site}"
      CACHE STRING "Where cmake --install puts the rigid Python package (relative: to the prefix)")
endif()
if(RIGID_BUILD_TESTS AND NOT IS_ABSOLUTE "${RIGID_PYTHON_INSTALL_DIR}")
  # The install rules: the package installed into a scratch prefix imports and works.
  set(_prefix "${CMAKE_CURRENT_BINARY_DIR}/install-test")
  add_test(
    NAME python_install
    COMMAND
      sh -c "rm -rf '${_prefix}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' \
             --component python --prefix '${_prefix}' >/dev/null && cd '${_prefix}' && \
             PYTHONPATH='${_prefix}/${RIGID_PYTHON_INSTALL_DIR}' '${Python3_EXECUTABLE}' -c \
             'import rigid; assert rigid.__file__.startswith(\"${_prefix}\"); \
              print(rigid.Rotation.from_euler(\"ZXY\", [0.1, 0.2, 0.3]).as_euler(\"ZXY\"))'")
  set_tests_properties(python_install PROPERTIES LABELS python)
endif()
install(TARGETS rigid_python_core LIBRARY DESTINATION "${RIGID_PYTHON_INSTALL_DIR}/rigid"
                                  COMPONENT python)
foreach(f IN LISTS RIGID_PYTHON_SOURCES)
  install(FILES ${f} DESTINATION "${RIGID_PYTHON_INSTALL_DIR}/rigid" COMPONENT python)
endforeach()
