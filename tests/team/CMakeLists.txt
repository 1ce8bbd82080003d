# Tests of the team library (issue 7): unit tests with hand-worked numbers, the in-process
# two-robot scenario, and the benchmark team_bench (run by hand: build/bin/team_bench).
gridgaze_test(team_tests
  quantisation_test.cpp
  grid_sampling_test.cpp
  share_codec_test.cpp
  team_fusion_test.cpp
  scenario_test.cpp
  kalman_filter_test.cpp
  opponent_tracker_test.cpp
  team_coverage_test.cpp
  bandwidth_test.cpp
  team_parameters_test.cpp
  team_ball_test.cpp
  clock_offset_test.cpp
)
# zstd directly: the codec tests build malformed frames of their own.
target_link_libraries(team_tests PRIVATE gridgaze::team gridgaze::grid_yaml zstd::libzstd_shared)
target_compile_definitions(team_tests PRIVATE GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

gridgaze_benchmark(team_bench team_bench.cpp)
target_link_libraries(team_bench PRIVATE gridgaze::team)

# Sharing between two robots' MappingStages on the simulated world; skipped while services/eval
# (and with it the world) is left out of the build.
if(TARGET gridgaze::eval)
  gridgaze_test(team_world_tests world_scenario_test.cpp)
  target_link_libraries(team_world_tests PRIVATE gridgaze::eval)
endif()
