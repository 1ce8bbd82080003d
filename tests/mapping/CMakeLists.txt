# Issue 4: the single-robot mapping pipeline (6.1.6, 6.2, 6.2.1, 4.2) — unit tests on hand-made
# percepts, scenario tests on the simulated world against its ground truth, and the per-frame
# benchmark (run by hand: build/bin/mapping_bench).
gridgaze_test(mapping_tests
  camera_sensor_model_test.cpp
  obstacle_map_modeling_test.cpp
  mapping_parameters_test.cpp
  sector_model_test.cpp
  map_rendering_test.cpp
)
target_link_libraries(mapping_tests PRIVATE gridgaze::grid gridgaze::grid_yaml gridgaze::grid_image
  yaml-cpp)
target_compile_definitions(mapping_tests PRIVATE GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

# Scenario tests need the simulated world (services/world) and the evaluation's experiment
# runners (services/eval, issue 8); skipped while either is left out.
if(TARGET gridgaze::world AND TARGET gridgaze::eval)
  gridgaze_test(mapping_scenario_tests scenario_test.cpp)
  target_link_libraries(mapping_scenario_tests PRIVATE gridgaze::grid gridgaze::grid_image
    gridgaze::world gridgaze::eval)
endif()

gridgaze_benchmark(mapping_bench mapping_bench.cpp)
target_link_libraries(mapping_bench PRIVATE gridgaze::grid)
