# Multi-process tests of the DDS services on loopback. One ctest test per program: the team
# starts once per program and its checks run in order. Each program has its own DDS domain.
add_library(services_test_harness STATIC team_harness.cpp process.cpp)
target_include_directories(services_test_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(services_test_harness PUBLIC gridgaze::dds gridgaze::world)
target_compile_definitions(services_test_harness PUBLIC
  GRIDGAZE_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
gridgaze_warnings(services_test_harness)

add_executable(services_team_tests team_on_loopback_test.cpp)
target_link_libraries(services_team_tests PRIVATE GTest::gtest GTest::gtest_main
                                                  services_test_harness)
gridgaze_warnings(services_team_tests)
add_dependencies(services_team_tests gridgaze_world_service gridgaze_mapper gridgaze_gaze
                 gridgaze_param)
add_test(NAME services_team_on_loopback COMMAND services_team_tests)
set_tests_properties(services_team_on_loopback PROPERTIES TIMEOUT 300 LABELS multiprocess)

# Each kind of service killed and restarted (issue "Reliability and security").
add_executable(services_faults_tests faults_test.cpp)
target_link_libraries(services_faults_tests PRIVATE GTest::gtest GTest::gtest_main
                                                    services_test_harness)
gridgaze_warnings(services_faults_tests)
add_dependencies(services_faults_tests gridgaze_world_service gridgaze_mapper gridgaze_gaze)
add_test(NAME services_faults COMMAND services_faults_tests)
set_tests_properties(services_faults PROPERTIES TIMEOUT 300 LABELS multiprocess)

# The team on links that drop 10 % and 30 % of each process's packets.
add_executable(services_lossy_tests lossy_links_test.cpp)
target_link_libraries(services_lossy_tests PRIVATE GTest::gtest GTest::gtest_main
                                                   services_test_harness)
gridgaze_warnings(services_lossy_tests)
add_dependencies(services_lossy_tests gridgaze_world_service gridgaze_mapper gridgaze_gaze)
add_test(NAME services_lossy_links COMMAND services_lossy_tests)
set_tests_properties(services_lossy_links PROPERTIES TIMEOUT 300 LABELS multiprocess)
