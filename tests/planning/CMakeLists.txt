# Issue 19: path planning on the OccupancyGridMap — the planner on hand-made grids, its parameter
# table and config/planning.yaml, and the per-call benchmark (run by hand: build/bin/planning_bench).
gridgaze_test(planning_tests
  path_planner_test.cpp
  planning_parameters_test.cpp
)
target_link_libraries(planning_tests PRIVATE gridgaze::grid gridgaze::grid_planning
  gridgaze::grid_yaml)
target_compile_definitions(planning_tests PRIVATE GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

# The pipeline's PlanningStage (item 2), apart from pipeline_tests so that the planner's tests
# build without the gaze and team libraries.
gridgaze_test(planning_stage_tests planning_stage_test.cpp)
target_link_libraries(planning_stage_tests PRIVATE gridgaze::pipeline)
target_compile_definitions(planning_stage_tests PRIVATE
  GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

gridgaze_benchmark(planning_bench planning_bench.cpp)
target_link_libraries(planning_bench PRIVATE gridgaze::grid gridgaze::grid_planning
  gridgaze::opencv)
