# ROS 2 conventions (issue 18): a probe built from ROS 2's own message definitions only (no
# gridgaze IDL, no gridgaze library) reads a running team's map and tf (label multiprocess).
idlc_generate(TARGET ros2_messages_generated FILES ros2_messages.idl)
get_target_property(ros2_messages_sources ros2_messages_generated INTERFACE_SOURCES)
add_executable(gridgaze_ros2_probe ros2_probe.cpp ${ros2_messages_sources})
add_dependencies(gridgaze_ros2_probe ros2_messages_generated_generate)
target_include_directories(gridgaze_ros2_probe SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(gridgaze_ros2_probe PRIVATE CycloneDDS::ddsc)
gridgaze_warnings(gridgaze_ros2_probe)

add_executable(ros2_reader_tests ros2_reader_test.cpp)
target_link_libraries(ros2_reader_tests PRIVATE GTest::gtest GTest::gtest_main
                                                services_test_harness)
gridgaze_warnings(ros2_reader_tests)
add_dependencies(ros2_reader_tests gridgaze_world_service gridgaze_mapper gridgaze_gaze
                 gridgaze_ros2_probe)
add_test(NAME ros2_reader COMMAND ros2_reader_tests)
set_tests_properties(ros2_reader PROPERTIES TIMEOUT 180 LABELS multiprocess)
