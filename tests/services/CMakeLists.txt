# Multi-process tests of the DDS services on loopback. One ctest test per program: the team
# starts once per program and its checks run in order. Each program has its own DDS domain.
add_library(services_test_harness STATIC team_harness.cpp process.cpp)
target_include_directories(services_test_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(services_test_harness PUBLIC gridgaze::dds gridgaze::world)
target_compile_definitions(services_test_harness PUBLIC
  GRIDGAZE_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
gridgaze_warnings(services_test_harness)

# One program, one ctest test (label multiprocess), built after the services it starts.
function(gridgaze_services_test test target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main services_test_harness)
  gridgaze_warnings(${target})
  add_dependencies(${target} gridgaze_world_service gridgaze_mapper gridgaze_gaze gridgaze_param)
  add_test(NAME ${test} COMMAND ${target})
  set_tests_properties(${test} PROPERTIES TIMEOUT 300 LABELS multiprocess)
endfunction()

# The team of three robots and a second team: maps, gaze, sharing, parameters, a kill, SIGTERM.
gridgaze_services_test(services_team_on_loopback services_team_tests team_on_loopback_test.cpp)
# Each kind of service killed and restarted (issue "Reliability and security").
gridgaze_services_test(services_faults services_faults_tests faults_test.cpp)
# The team on links that drop 10 % and 30 % of each process's packets.
gridgaze_services_test(services_lossy_links services_lossy_tests lossy_links_test.cpp)

# Hostile peers against the running team (issue 17): floods, oversize, corrupt, bomb, impostor and
# replayed shares, bad poses and times; counters, maps, RSS and cycling after each.
gridgaze_services_test(services_hostile services_hostile_tests hostile_test.cpp)
idlc_generate(TARGET hostile_idl_generated FILES hostile_percepts.idl)
get_target_property(hostile_idl_sources hostile_idl_generated INTERFACE_SOURCES)
add_library(hostile_idl STATIC ${hostile_idl_sources})
add_dependencies(hostile_idl hostile_idl_generated_generate)
target_include_directories(hostile_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(hostile_idl PUBLIC CycloneDDS::ddsc)
target_link_libraries(services_hostile_tests PRIVATE gridgaze::service hostile_idl
                      zstd::libzstd_shared)
set_tests_properties(services_hostile PROPERTIES LABELS "multiprocess;hostile" TIMEOUT 600)

# One scenario through the stages in one process and through the services in lockstep.
gridgaze_services_test(services_pipeline_equivalence services_equivalence_tests
                       pipeline_equivalence_test.cpp)
target_link_libraries(services_equivalence_tests PRIVATE gridgaze::eval)

# TeamShareReader and a MappingStage in one process: shares count only from their robot's own
# partition.
gridgaze_test(team_link_tests team_link_test.cpp)
target_link_libraries(team_link_tests PRIVATE gridgaze::service)
target_compile_definitions(team_link_tests PRIVATE
  GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

# ServiceHost and Outbox in one process: failed DDS calls are counted, the loop goes on.
gridgaze_test(service_host_tests service_host_test.cpp)
target_link_libraries(service_host_tests PRIVATE gridgaze::service)
target_compile_definitions(service_host_tests PRIVATE
  GRIDGAZE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

# The command-line conventions (issue 18 item 6): the parser in one process, then every binary as a
# user runs it (none joins DDS: each stops while parsing).
gridgaze_test(command_line_tests command_line_test.cpp)
target_link_libraries(command_line_tests PRIVATE gridgaze::service)
add_executable(cli_conventions_tests cli_conventions_test.cpp)
target_link_libraries(cli_conventions_tests PRIVATE GTest::gtest GTest::gtest_main
                      services_test_harness)
gridgaze_warnings(cli_conventions_tests)
foreach(binary gridgaze_world_service gridgaze_mapper gridgaze_gaze gridgaze_param gridgaze_team
               gridgaze_inspect gridgaze_eval_main gridgaze_eval_sweep gridgaze-demo gridgaze_view
               gridgaze_record gridgaze_replay)
  if(TARGET ${binary})
    add_dependencies(cli_conventions_tests ${binary})
  endif()
endforeach()
add_test(NAME cli_conventions COMMAND cli_conventions_tests)
set_tests_properties(cli_conventions PROPERTIES TIMEOUT 120 LABELS unit)

# The team across hosts (issue 17 item 6): a network namespace per robot on a bridge, 1 Mbit/s
# links, separate clocks, a link outage. Needs root and iproute2 (skipped otherwise, and in
# sanitizer builds: see the test).
gridgaze_services_test(services_multihost services_multihost_tests multihost_test.cpp)
target_sources(services_multihost_tests PRIVATE netns.cpp)
set_tests_properties(services_multihost PROPERTIES TIMEOUT 240 LABELS "multiprocess;multihost")
if(GRIDGAZE_SANITIZE OR GRIDGAZE_TSAN)
  target_compile_definitions(services_multihost_tests PRIVATE GRIDGAZE_SANITIZER_BUILD=1)
  target_compile_definitions(services_lossy_tests PRIVATE GRIDGAZE_SANITIZER_BUILD=1)
  target_compile_definitions(services_hostile_tests PRIVATE GRIDGAZE_SANITIZER_BUILD=1)
endif()
