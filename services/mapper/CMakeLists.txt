# gridgaze-mapper: one robot's mapping pipeline over DDS.
add_executable(gridgaze_mapper mapper_main.cpp)
target_link_libraries(gridgaze_mapper PRIVATE gridgaze::service gridgaze::grid gridgaze::grid_yaml)
set_target_properties(gridgaze_mapper PROPERTIES OUTPUT_NAME gridgaze-mapper)
gridgaze_warnings(gridgaze_mapper)
