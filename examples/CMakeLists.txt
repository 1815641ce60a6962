# Works both from the top level (add_subdirectory(examples), using the in-tree rigid::rigid)
# and as its own project against an installed rigid:
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=<rigid prefix>
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(rigid_examples LANGUAGES CXX)
endif()

if(NOT TARGET rigid::rigid)
  find_package(rigid REQUIRED)
endif()

# Every example lands in <build>/bin (e.g. build/dev/bin/rigid-tour with the dev preset).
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

rigid_add_example(rigid-tour tour.cpp)

# Later examples, e.g.:
#   find_package(CLI11 REQUIRED)
#   rigid_add_example(rigid-convert convert.cpp)
#   target_link_libraries(rigid-convert PRIVATE CLI11::CLI11)

if(RIGID_BUILD_TESTS)
  add_test(NAME tour COMMAND rigid-tour)
  set_tests_properties(tour PROPERTIES LABELS example)
endif()
