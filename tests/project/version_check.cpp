// version.hpp against the version CMake's project() has, passed in as compile definitions.
#include <cstdio>
#include <cstring>

#include "rigid/version.hpp"

static_assert(RIGID_VERSION_MAJOR == RIGID_CMAKE_VERSION_MAJOR, "major version");
static_assert(RIGID_VERSION_MINOR == RIGID_CMAKE_VERSION_MINOR, "minor version");
static_assert(RIGID_VERSION_PATCH == RIGID_CMAKE_VERSION_PATCH, "patch version");
static_assert(RIGID_VERSION == RIGID_CMAKE_VERSION_MAJOR * 10000 + RIGID_CMAKE_VERSION_MINOR * 100 +
                                   RIGID_CMAKE_VERSION_PATCH,
              "combined version number");

int main() {
  // The string, at run time: a static_assert cannot compare string literals in C++17.
  if (std::strcmp(RIGID_VERSION_STRING, RIGID_CMAKE_VERSION_STRING) != 0) {
    std::printf("RIGID_VERSION_STRING is \"%s\", CMake's version \"%s\"\n", RIGID_VERSION_STRING,
                RIGID_CMAKE_VERSION_STRING);
    return 1;
  }
  std::printf("rigid %s\n", RIGID_VERSION_STRING);
  return 0;
}
