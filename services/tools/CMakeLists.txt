# gridgaze-param: live parameter changes over DDS.
add_executable(gridgaze_param param_main.cpp)
target_link_libraries(gridgaze_param PRIVATE gridgaze::dds gridgaze::service)
set_target_properties(gridgaze_param PROPERTIES OUTPUT_NAME gridgaze-param)
gridgaze_warnings(gridgaze_param)

# gridgaze-inspect: lists a team's topics from DDS discovery (with QoS mismatches and other
# programs' types), prints samples as JSON lines, and measures rates, periods and delays.
add_executable(gridgaze_inspect inspect_main.cpp)
target_link_libraries(gridgaze_inspect PRIVATE gridgaze_dds_json gridgaze::service)
set_target_properties(gridgaze_inspect PROPERTIES OUTPUT_NAME gridgaze-inspect)
gridgaze_warnings(gridgaze_inspect)
