# gridgaze-gaze: one robot's gaze control over DDS.
add_executable(gridgaze_gaze gaze_main.cpp)
target_link_libraries(gridgaze_gaze PRIVATE gridgaze::service gridgaze::gaze gridgaze::grid_yaml)
set_target_properties(gridgaze_gaze PROPERTIES OUTPUT_NAME gridgaze-gaze)
gridgaze_warnings(gridgaze_gaze)
