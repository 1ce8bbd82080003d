# gridgaze-gaze: one robot's GazeStage over DDS.
add_executable(gridgaze_gaze gaze_main.cpp)
target_link_libraries(gridgaze_gaze PRIVATE gridgaze::service gridgaze::pipeline)
set_target_properties(gridgaze_gaze PROPERTIES OUTPUT_NAME gridgaze-gaze)
gridgaze_warnings(gridgaze_gaze)
