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
  # Clang before 18 cannot compile a floating-point non-type template parameter, which
  # libgrid's WrapperCell<class T, T Initial = T{0}> is for T = float. Until libgrid changes that
  # (see the team report), this configuration compiles a copy of grid_cell.hpp whose WrapperCell
  # takes an int initial value instead; every use in libgrid and team/ is the default 0, so the
  # code is the same. Generated from the real header on every configure; a no-op once the
  # pattern is gone.
  set(grid_cell ${PROJECT_SOURCE_DIR}/libgrid/include/grid/grid_cell.hpp)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${grid_cell})
  file(READ ${grid_cell} grid_cell_text)
  set(float_nttp "template <class T, T Initial = T{0}>")
  string(FIND "${grid_cell_text}" "${float_nttp}" at)
  if(CMAKE_CXX_COMPILER_VERSION VERSION_LESS 18 AND NOT at EQUAL -1)
    string(REPLACE "${float_nttp}" "template <class T, int Initial = 0>" grid_cell_text
           "${grid_cell_text}")
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/clang-compat/grid/grid_cell.hpp "${grid_cell_text}")
    target_include_directories(grid BEFORE PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/clang-compat)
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

  # A clang configure + build of grid, team and the fuzzer (about a minute on 2 cores), then
  # 20 s of fuzzing: well inside the CI budget.
  add_test(NAME share_decoder_fuzz_short COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-short.sh)
  set_tests_properties(share_decoder_fuzz_short PROPERTIES LABELS fuzz TIMEOUT 900
                                                           SKIP_RETURN_CODE 77 RUN_SERIAL ON)
endif()
