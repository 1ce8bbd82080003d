# Fuzz targets (issues 7 and 9): the team share decoder with its fusion and drawing behind it,
# the YAML parameter loader, and the validation of every incoming DDS sample type behind
# Cyclone's deserialiser. libFuzzer needs clang, the project builds with g++: the fuzzers are
# built in a separate configuration (CC=clang CXX=clang++ cmake -DGRIDGAZE_FUZZ=ON, see
# fuzz-build.sh, run-short.sh, run-long.sh). The normal build gets, per target, the same target
# replayed without libFuzzer over its seeds and deterministic mutations (*_replay), and one
# short clang fuzz run of all targets (fuzz_short, label "fuzz"; skipped when clang is missing).
option(GRIDGAZE_FUZZ "Build the libFuzzer targets (clang only)" OFF)

# The share seeds are realistic maps of the team tests' synthetic world.
set(fuzz_includes ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/team)
set(fuzz_config_dir GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

if(GRIDGAZE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRIDGAZE_FUZZ needs clang for libFuzzer: CC=clang CXX=clang++ cmake ...")
  endif()
  # The libraries under test get coverage instrumentation and the sanitizers; UB aborts.
  set(sanitizers address,undefined)
  foreach(library grid grid_yaml gaze team gridgaze_dds)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link,${sanitizers}
                                              -fno-sanitize-recover=undefined)
  endforeach()
  function(gridgaze_fuzzer name)
    add_executable(${name} ${ARGN})
    target_include_directories(${name} PRIVATE ${fuzz_includes})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${sanitizers}
                                           -fno-sanitize-recover=undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,${sanitizers})
    gridgaze_warnings(${name})
  endfunction()

  gridgaze_fuzzer(share_decoder_fuzzer share_decoder_fuzzer.cpp)
  target_link_libraries(share_decoder_fuzzer PRIVATE gridgaze::team)
  gridgaze_fuzzer(yaml_parameters_fuzzer yaml_parameters_fuzzer.cpp)
  target_link_libraries(yaml_parameters_fuzzer PRIVATE gridgaze::grid_yaml gridgaze::gaze
                                                       gridgaze::team)
  gridgaze_fuzzer(sample_validation_fuzzer sample_validation_fuzzer.cpp)
  target_link_libraries(sample_validation_fuzzer PRIVATE gridgaze::dds)

  add_executable(share_fuzz_seeds share_fuzz_seeds.cpp)
  target_include_directories(share_fuzz_seeds PRIVATE ${fuzz_includes})
  target_link_libraries(share_fuzz_seeds PRIVATE gridgaze::team zstd::libzstd_shared)
  target_link_options(share_fuzz_seeds PRIVATE -fsanitize=fuzzer-no-link,${sanitizers})
  gridgaze_warnings(share_fuzz_seeds)

  add_executable(fuzz_seeds fuzz_seeds_main.cpp)
  target_include_directories(fuzz_seeds PRIVATE ${fuzz_includes})
  target_link_libraries(fuzz_seeds PRIVATE gridgaze::dds)
  target_link_options(fuzz_seeds PRIVATE -fsanitize=fuzzer-no-link,${sanitizers})
  gridgaze_warnings(fuzz_seeds)
else()
  add_executable(share_decoder_replay share_decoder_replay.cpp share_decoder_fuzzer.cpp)
  target_include_directories(share_decoder_replay PRIVATE ${fuzz_includes})
  target_link_libraries(share_decoder_replay PRIVATE gridgaze::team zstd::libzstd_shared)
  gridgaze_warnings(share_decoder_replay)
  add_test(NAME share_decoder_replay COMMAND share_decoder_replay 5000
                                    ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

  add_executable(yaml_parameters_replay yaml_parameters_replay.cpp yaml_parameters_fuzzer.cpp)
  target_include_directories(yaml_parameters_replay PRIVATE ${fuzz_includes})
  target_compile_definitions(yaml_parameters_replay PRIVATE ${fuzz_config_dir})
  target_link_libraries(yaml_parameters_replay PRIVATE gridgaze::grid_yaml gridgaze::gaze
                                                       gridgaze::team)
  gridgaze_warnings(yaml_parameters_replay)
  add_test(NAME yaml_parameters_replay COMMAND yaml_parameters_replay 1000)

  if(TARGET gridgaze_dds)
    add_executable(sample_validation_replay sample_validation_replay.cpp
                                            sample_validation_fuzzer.cpp)
    target_include_directories(sample_validation_replay PRIVATE ${fuzz_includes})
    target_link_libraries(sample_validation_replay PRIVATE gridgaze::dds)
    gridgaze_warnings(sample_validation_replay)
    add_test(NAME sample_validation_replay COMMAND sample_validation_replay 2000
                                        ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
  endif()
  foreach(replay share_decoder_replay yaml_parameters_replay sample_validation_replay)
    if(TEST ${replay})
      set_tests_properties(${replay} PROPERTIES LABELS unit TIMEOUT 300)
    endif()
  endforeach()

  # A clang configure + build of grid, gaze, team, dds and the fuzzers (ccache makes repeated
  # builds cheap), then GRIDGAZE_FUZZ_SECONDS (default 30) of fuzzing split over the three
  # targets: well inside the CI budget. Registered once, in the normal build: the sanitizer build
  # would build and run the very same clang fuzzers again.
  if(NOT GRIDGAZE_SANITIZE AND NOT GRIDGAZE_TSAN)
    add_test(NAME fuzz_short COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-short.sh)
    set_tests_properties(fuzz_short PROPERTIES LABELS fuzz TIMEOUT 900 SKIP_RETURN_CODE 77
                                               RUN_SERIAL ON)
  endif()
endif()
