# The API reference: Doxygen over the public headers, README.md as the front page and docs/*.md
# as its pages (docs/Doxyfile.in states the settings). `cmake --workflow --preset docs` writes
# build/docs/html/index.html; any Doxygen warning (an undocumented public symbol, a broken
# link or command) fails the build.

find_package(Doxygen 1.9 REQUIRED)
find_path(
  RIGID_DOXYGEN_AWESOME_DIR doxygen-awesome.css
  PATHS /usr/share/doxygen-awesome-css
  DOC "The directory of doxygen-awesome.css (Debian: doxygen-awesome-css)")
if(NOT RIGID_DOXYGEN_AWESOME_DIR)
  message(FATAL_ERROR "RIGID_BUILD_DOCS: doxygen-awesome.css not found "
                      "(apt-get install doxygen-awesome-css, or set RIGID_DOXYGEN_AWESOME_DIR)")
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB _rigid_docs_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/rigid/*.hpp"
     "${PROJECT_SOURCE_DIR}/include/rigid/batch/*.hpp")

set(RIGID_DOCS_OUTPUT_DIR "${PROJECT_BINARY_DIR}")
configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)

# Doxygen takes about a second: the target always runs, so that no edited header or page is
# missed. The output is wiped first, so that no page of a removed symbol survives. Doxygen does
# not warn for an undocumented hidden friend (operator<< defined in its class):
# check_friends.py does.
add_custom_target(
  docs
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_friends.py"
          ${_rigid_docs_headers}
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${RIGID_DOCS_OUTPUT_DIR}/html"
  COMMAND Doxygen::doxygen "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  COMMAND "${CMAKE_COMMAND}" -E echo "API reference: ${RIGID_DOCS_OUTPUT_DIR}/html/index.html"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  COMMENT "Doxygen: the API reference (warnings are errors)"
  VERBATIM)
