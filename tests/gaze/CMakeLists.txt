# libgaze: unit tests on maps built in code, the 7.4/7.5 scenarios on the simulated world with
# the mapping pipeline, pictures, and the per-frame benchmark.
gridgaze_test(gaze_tests
  search_space_test.cpp
  particles_test.cpp
  entropy_grid_map_test.cpp
  field_of_view_entropy_test.cpp
  head_behaviors_test.cpp
  active_gaze_control_test.cpp
  gaze_parameters_test.cpp
)
target_link_libraries(gaze_tests PRIVATE gridgaze::gaze gridgaze::grid_yaml)
target_compile_definitions(gaze_tests PRIVATE GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

gridgaze_benchmark(gaze_bench gaze_bench.cpp)
target_link_libraries(gaze_bench PRIVATE gridgaze::gaze)

# 7.4/7.5 on the simulated world with the mapping pipeline, and the pictures of 6.9-6.11.
# The harness is the evaluation's (services/eval, issue 8).
if(TARGET gridgaze::world AND TARGET gridgaze::eval)
  gridgaze_test(gaze_scenario_tests gaze_scenario_test.cpp)
  target_link_libraries(gaze_scenario_tests PRIVATE gridgaze::gaze gridgaze::gaze_image
                        gridgaze::world gridgaze::eval)
  target_compile_definitions(gaze_scenario_tests PRIVATE
    GAZE_FIGURE_DIR="${CMAKE_BINARY_DIR}/gaze-figures")
  if(GRIDGAZE_SANITIZE)
    target_compile_definitions(gaze_scenario_tests PRIVATE GRIDGAZE_SHORT_SCENARIOS)
  endif()
endif()
