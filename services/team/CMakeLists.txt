# gridgaze-team: the team on loopback (world + N x (mapper, gaze) as separate processes).
add_executable(gridgaze_team team_main.cpp)
target_link_libraries(gridgaze_team PRIVATE gridgaze::service gridgaze::dds gridgaze::grid_image
                                            gridgaze::opencv)
set_target_properties(gridgaze_team PROPERTIES OUTPUT_NAME gridgaze-team)
gridgaze_warnings(gridgaze_team)
