# gridgaze-param: live parameter changes over DDS.
add_executable(gridgaze_param param_main.cpp)
target_link_libraries(gridgaze_param PRIVATE gridgaze::dds)
set_target_properties(gridgaze_param PROPERTIES OUTPUT_NAME gridgaze-param)
gridgaze_warnings(gridgaze_param)
