#include "eval/build_info.hpp"

// GRIDGAZE_BUILD_TYPE, GRIDGAZE_CXX_COMPILER, GRIDGAZE_CXX_FLAGS and GRIDGAZE_SANITIZER_BUILD
// come from services/eval/CMakeLists.txt; the compilers' own macros catch a sanitizer added by
// hand (CXXFLAGS=-fsanitize=...).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GRIDGAZE_COMPILER_SANITIZES 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(undefined_behavior_sanitizer)
#define GRIDGAZE_COMPILER_SANITIZES 1
#endif
#endif
#ifndef GRIDGAZE_COMPILER_SANITIZES
#define GRIDGAZE_COMPILER_SANITIZES 0
#endif

namespace eval {

const BuildInfo& buildInfo() {
  static const BuildInfo info{GRIDGAZE_BUILD_TYPE, GRIDGAZE_CXX_COMPILER, GRIDGAZE_CXX_FLAGS,
                              GRIDGAZE_SANITIZER_BUILD != 0 || GRIDGAZE_COMPILER_SANITIZES != 0};
  return info;
}

}  // namespace eval
