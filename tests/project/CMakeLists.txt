# Checks of the project's own files: the version header against project(), the README's
# commands against .ci/run, and every ```cpp block of README.md and docs/*.md compiled (and
# run) as C++, so the docs cannot rot.

# ---------------------------------------------------------------------------------------------
# version.hpp: its macros against the version CMake read from it (a parse error shows here).
# ---------------------------------------------------------------------------------------------
add_executable(rigid_version_check version_check.cpp)
target_link_libraries(rigid_version_check PRIVATE rigid::rigid rigid_warnings)
target_compile_definitions(
  rigid_version_check
  PRIVATE "RIGID_CMAKE_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}"
          "RIGID_CMAKE_VERSION_MINOR=${PROJECT_VERSION_MINOR}"
          "RIGID_CMAKE_VERSION_PATCH=${PROJECT_VERSION_PATCH}"
          "RIGID_CMAKE_VERSION_STRING=\"${PROJECT_VERSION}\"")
add_test(NAME version COMMAND rigid_version_check)
set_tests_properties(version PROPERTIES LABELS project)

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# ---------------------------------------------------------------------------------------------
# A newcomer who copies the README's commands runs what CI runs (standard library only).
# ---------------------------------------------------------------------------------------------
add_test(NAME readme_commands
         COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_readme_commands.py"
                 "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/.ci/run")
set_tests_properties(readme_commands PROPERTIES LABELS project)

# ---------------------------------------------------------------------------------------------
# The docs' code blocks. extract_snippets.py (its docstring states the fence words) writes the
# sources at configure time; editing a page re-runs the configure step of the next build.
# ---------------------------------------------------------------------------------------------
# Off (RIGID_TEST_DOCS) where another build of the same tree compiles them.
if(RIGID_TEST_DOCS)
  file(GLOB _rigid_doc_pages CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/*.md")
  set(_rigid_doc_pages "${PROJECT_SOURCE_DIR}/README.md" ${_rigid_doc_pages})
  set(_rigid_extract "${CMAKE_CURRENT_SOURCE_DIR}/extract_snippets.py")
  set_property(
    DIRECTORY
    APPEND
    PROPERTY CMAKE_CONFIGURE_DEPENDS ${_rigid_doc_pages} "${_rigid_extract}")
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" "${_rigid_extract}" --root "${PROJECT_SOURCE_DIR}" --output-dir
            "${CMAKE_CURRENT_BINARY_DIR}/snippets" ${_rigid_doc_pages}
    RESULT_VARIABLE _rigid_extract_result)
  if(NOT _rigid_extract_result EQUAL 0)
    message(FATAL_ERROR "extract_snippets.py failed on the docs (see above)")
  endif()

  # A fence word beyond global/nocompile names a requirement: the package found for it and the
  # target a block links.
  set(_rigid_docs_requirement_ceres Ceres Ceres::ceres)
  set(_rigid_docs_requirement_fmt fmt fmt::fmt)

  # A snippet shows a result without always using it. Clang applies warning flags in order, so
  # these come after rigid_warnings' -Wall: an interface target linked after it.
  add_library(rigid_docs_flags INTERFACE)
  target_compile_options(
    rigid_docs_flags
    INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-unused-variable;-Wno-unused-but-set-variable>)

  # rigid_docs_snippet(<unit> <source> [<requirement>...]), called by the generated snippets.cmake.
  function(rigid_docs_snippet unit source)
    set(libraries)
    foreach(requirement IN LISTS ARGN)
      if(NOT DEFINED _rigid_docs_requirement_${requirement})
        message(FATAL_ERROR "docs: unknown fence word '${requirement}' (unit ${unit}); "
                            "known: global, nocompile, ceres, fmt (tests/project/CMakeLists.txt)")
      endif()
      list(GET _rigid_docs_requirement_${requirement} 0 package)
      list(GET _rigid_docs_requirement_${requirement} 1 target)
      if(NOT TARGET ${target})
        find_package(${package} QUIET)
      endif()
      if(NOT TARGET ${target})
        message(STATUS "docs: ${unit} skipped, ${requirement} not found")
        return()
      endif()
      list(APPEND libraries ${target})
    endforeach()
    set(exe "rigid_${unit}")
    add_executable(${exe} "${source}")
    target_link_libraries(${exe} PRIVATE rigid::rigid rigid_warnings rigid_docs_flags ${libraries})
    add_test(NAME ${unit} COMMAND ${exe})
    set_tests_properties(${unit} PROPERTIES LABELS docs)
  endfunction()

  include("${CMAKE_CURRENT_BINARY_DIR}/snippets/snippets.cmake")
  message(STATUS "docs: ${RIGID_DOCS_BLOCKS} C++ block(s) in README.md and docs/*.md")
endif()
