# gridgaze::pipeline: one robot's per-frame pipeline as DDS-free stages (DESIGN.md "The pipeline
# of one robot"): MappingStage (6.1, 6.2, 8.1) and GazeStage (6.3), and the one function that
# chains them. The services wrap these stages; gridgaze-eval, the scenario tests and the demo
# chain them in one process with the same function.
add_library(gridgaze_pipeline
  src/pipeline_parameters.cpp
  src/mapping_stage.cpp
  src/gaze_stage.cpp
  src/robot_pipeline.cpp
  src/time_base.cpp
  src/planning_stage.cpp
)
target_include_directories(gridgaze_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gridgaze_pipeline PUBLIC gridgaze::grid gridgaze::grid_planning gridgaze::gaze
                                        gridgaze::team
                                        PRIVATE gridgaze::grid_yaml)
gridgaze_warnings(gridgaze_pipeline)
add_library(gridgaze::pipeline ALIAS gridgaze_pipeline)
