# gridgaze-mapper: one robot's MappingStage over DDS.
add_executable(gridgaze_mapper mapper_main.cpp)
target_link_libraries(gridgaze_mapper PRIVATE gridgaze::service gridgaze::pipeline)
set_target_properties(gridgaze_mapper PROPERTIES OUTPUT_NAME gridgaze-mapper)
gridgaze_warnings(gridgaze_mapper)
