# Tests of the per-robot pipeline stages (services/pipeline): parameters against the shipped
# YAML files, the MappingStage's and GazeStage's contracts with hand-made inputs, and the chain
# on the simulated world.
gridgaze_test(pipeline_tests
  pipeline_parameters_test.cpp
  mapping_stage_test.cpp
  gaze_stage_test.cpp
  time_base_test.cpp
)
target_link_libraries(pipeline_tests PRIVATE gridgaze::pipeline gridgaze::grid_yaml)
target_compile_definitions(pipeline_tests PRIVATE GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

if(TARGET gridgaze::eval)
  gridgaze_test(pipeline_world_tests robot_pipeline_test.cpp)
  target_link_libraries(pipeline_world_tests PRIVATE gridgaze::eval)
endif()
