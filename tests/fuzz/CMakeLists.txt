# Fuzz targets (issue 7): the team share decoder, with its fusion and drawing behind it.
# libFuzzer needs clang, the project builds with g++: the fuzzer is built in a separate
# configuration (CC=clang CXX=clang++ cmake -DGRIDGAZE_FUZZ=ON, see run-short.sh / run-long.sh).
# The normal build gets two tests instead: the same target replayed without libFuzzer over seeds
# and deterministic mutations (share_decoder_replay), and the short clang fuzz run itself
# (share_decoder_fuzz_short, label "fuzz"; skipped when clang is missing).
option(GRIDGAZE_FUZZ "Build the libFuzzer targets (clang only)" OFF)

# The seeds are realistic maps of the team tests' synthetic world.
set(fuzz_includes ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/team)

if(GRIDGAZE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRIDGAZE_FUZZ needs clang for libFuzzer: CC=clang CXX=clang++ cmake ...")
  endif()
  # The library under test gets coverage instrumentation and the sanitizers; UB aborts.
  set(sanitizers address,undefined)
  target_compile_options(team PRIVATE -fsanitize=fuzzer-no-link,${sanitizers}
                                      -fno-sanitize-recover=undefined)
  add_executable(share_decoder_fuzzer share_decoder_fuzzer.cpp)
  target_include_directories(share_decoder_fuzzer PRIVATE ${fuzz_includes})
  target_link_libraries(share_decoder_fuzzer PRIVATE gridgaze::team)
  target_compile_options(share_decoder_fuzzer PRIVATE -fsanitize=fuzzer,${sanitizers}
                                                      -fno-sanitize-recover=undefined)
  target_link_options(share_decoder_fuzzer PRIVATE -fsanitize=fuzzer,${sanitizers})
  gridgaze_warnings(share_decoder_fuzzer)

  add_executable(share_fuzz_seeds share_fuzz_seeds.cpp)
  target_include_directories(share_fuzz_seeds PRIVATE ${fuzz_includes})
  target_link_libraries(share_fuzz_seeds PRIVATE gridgaze::team zstd::libzstd_shared)
  target_link_options(share_fuzz_seeds PRIVATE -fsanitize=fuzzer-no-link,${sanitizers})
  gridgaze_warnings(share_fuzz_seeds)
else()
  add_executable(share_decoder_replay share_decoder_replay.cpp share_decoder_fuzzer.cpp)
  target_include_directories(share_decoder_replay PRIVATE ${fuzz_includes})
  target_link_libraries(share_decoder_replay PRIVATE gridgaze::team zstd::libzstd_shared)
  gridgaze_warnings(share_decoder_replay)
  add_test(NAME share_decoder_replay COMMAND share_decoder_replay 5000)
  set_tests_properties(share_decoder_replay PROPERTIES LABELS unit TIMEOUT 300)

  # A clang configure + build of grid, team and the fuzzer (about a minute of CPU on 2 cores),
  # then 20 s of fuzzing: well inside the CI budget. Registered once, in the normal build: the
  # sanitizer build would build and run the very same clang fuzzer again.
  if(NOT GRIDGAZE_SANITIZE)
    add_test(NAME share_decoder_fuzz_short COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-short.sh)
    set_tests_properties(share_decoder_fuzz_short PROPERTIES LABELS fuzz TIMEOUT 900
                                                             SKIP_RETURN_CODE 77 RUN_SERIAL ON)
  endif()
endif()
