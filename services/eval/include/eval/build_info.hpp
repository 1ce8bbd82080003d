// How the evaluation binary was built (issue 15 item 4): build type, compiler and flags, as CMake
// passed them to build_info.cpp, and whether a sanitizer is compiled in. report.md and
// report.json state them; a sanitizer build times nothing (its times say nothing of the code's).
#pragma once

#include <string>

namespace eval {

struct BuildInfo {
  std::string buildType;   // CMAKE_BUILD_TYPE, e.g. "Release"
  std::string compiler;    // CMAKE_CXX_COMPILER_ID and _VERSION, e.g. "GNU 12.2.0"
  std::string flags;       // CMAKE_CXX_FLAGS, those of the build type and the directory's options
  bool sanitized = false;  // AddressSanitizer/UBSan (GRIDGAZE_SANITIZE) or ThreadSanitizer
};

// This binary's.
const BuildInfo& buildInfo();

// What report.md prints instead of a timing from a sanitizer build.
inline constexpr const char* kNotTimed = "not timed: sanitizer build";

}  // namespace eval
