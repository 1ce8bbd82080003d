cmake_minimum_required(VERSION 3.25)
# C is needed because Cyclone's idlc generates C sources for the DDS types.
project(gridgaze VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Parts (folder names under services/ and tests/) left out of this build, e.g. "world;dds"
# while they are being written.
set(GRIDGAZE_SKIP_PARTS "" CACHE STRING "Parts of services/ and tests/ to leave out")
# ccache, when present, makes rebuilds of an unchanged tree (CI's fresh clones included, with
# CCACHE_BASEDIR set by tests/run) nearly free.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
option(GRIDGAZE_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GRIDGAZE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(GRIDGAZE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # -O1 -g1 instead of RelWithDebInfo's -O2 -g: what the sanitizers' manuals advise, reports keep
  # file and line, and the sanitizer build, which CI compiles from scratch, takes much less time.
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
endif()
# ThreadSanitizer, for the multi-process tests (tests/run --tsan, build-tsan/): it cannot be
# combined with ASan, and only our code is instrumented (Cyclone comes from Debian), so races
# inside libddsc stay invisible while its locking of what it hands us is seen through the
# pthread interceptors. Suppressions, each with its reason: tests/tsan.supp.
option(GRIDGAZE_TSAN "Build with ThreadSanitizer" OFF)
if(GRIDGAZE_TSAN)
  if(GRIDGAZE_SANITIZE)
    message(FATAL_ERROR "GRIDGAZE_TSAN and GRIDGAZE_SANITIZE (ASan) exclude each other")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Warnings as errors in our own code only; generated DDS code keeps the compiler defaults.
function(gridgaze_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror>)
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(zstd REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(octomap REQUIRED)
find_package(Threads REQUIRED)

# Debian ships OpenCV's CMake package only with the full libopencv-dev; the component -dev
# packages we install (core, imgproc, imgcodecs) carry headers and libraries, so we import them.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(gridgaze_opencv INTERFACE)
foreach(component core imgproc imgcodecs)
  find_library(OPENCV_${component}_LIBRARY opencv_${component} REQUIRED)
  target_link_libraries(gridgaze_opencv INTERFACE ${OPENCV_${component}_LIBRARY})
endforeach()
target_include_directories(gridgaze_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
add_library(gridgaze::opencv ALIAS gridgaze_opencv)

add_subdirectory(libgrid)
add_subdirectory(libgaze)
add_subdirectory(team)
add_subdirectory(idl)
add_subdirectory(services)

enable_testing()
add_subdirectory(tests)
