# Multi-process tests of the DDS services on loopback. One ctest test per program: the team
# starts once per program and its checks run in order. Each program has its own DDS domain.
add_executable(services_team_tests team_on_loopback_test.cpp process.cpp)
target_link_libraries(services_team_tests PRIVATE GTest::gtest GTest::gtest_main gridgaze::dds
                                                  gridgaze::world)
target_compile_definitions(services_team_tests PRIVATE
  GRIDGAZE_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
gridgaze_warnings(services_team_tests)
add_dependencies(services_team_tests gridgaze_world_service gridgaze_mapper gridgaze_gaze
                 gridgaze_param)
add_test(NAME services_team_on_loopback COMMAND services_team_tests)
set_tests_properties(services_team_on_loopback PROPERTIES TIMEOUT 300 LABELS multiprocess)
