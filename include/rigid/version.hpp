/// @file
/// rigid — the library's version, the one place it is written (CMake's project() reads it).
#pragma once

/// @addtogroup common
/// @{

/// Major version: incremented by changes that break the API (semantic versioning).
#define RIGID_VERSION_MAJOR 0
/// Minor version: incremented by additions that keep the API compatible.
#define RIGID_VERSION_MINOR 1
/// Patch version: incremented by fixes that change no API.
#define RIGID_VERSION_PATCH 0

/// The version as one comparable number, MAJOR * 10000 + MINOR * 100 + PATCH (0.1.0 is 100),
/// for `#if RIGID_VERSION >= 100`.
#define RIGID_VERSION \
  (RIGID_VERSION_MAJOR * 10000 + RIGID_VERSION_MINOR * 100 + RIGID_VERSION_PATCH)

// Two levels, so that the argument is macro-expanded before # turns it into a string.
#define RIGID_DETAIL_VERSION_STR2(x) #x
#define RIGID_DETAIL_VERSION_STR(x) RIGID_DETAIL_VERSION_STR2(x)
/// The version as a string literal, "MAJOR.MINOR.PATCH" ("0.1.0").
#define RIGID_VERSION_STRING                                                      \
  RIGID_DETAIL_VERSION_STR(RIGID_VERSION_MAJOR)                                   \
  "." RIGID_DETAIL_VERSION_STR(RIGID_VERSION_MINOR) "." RIGID_DETAIL_VERSION_STR( \
      RIGID_VERSION_PATCH)

/// @}
