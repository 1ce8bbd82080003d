# DDS tests: the C++ layer over Cyclone, the IDL types, QoS presets, isolation, liveliness
# across processes, waitsets, validation, gridgaze-inspect and the services' status reports.
# Every test that creates a participant uses config/cyclonedds-loopback.xml and its own domain
# id (support.hpp), so that ctest -j runs them side by side.

# Child processes of the tests: a writer to kill, a loop to stop with SIGTERM.
add_executable(gridgaze_dds_test_helper dds_test_helper.cpp)
target_link_libraries(gridgaze_dds_test_helper PRIVATE gridgaze::dds)
gridgaze_warnings(gridgaze_dds_test_helper)

gridgaze_test(dds_tests
  support.cpp
  topics_test.cpp
  roundtrip_test.cpp
  qos_test.cpp
  isolation_test.cpp
  liveliness_test.cpp
  waitset_test.cpp
  validation_test.cpp
  gaze_feed_test.cpp
  json_print_test.cpp
  path_convert_test.cpp
)
target_link_libraries(dds_tests PRIVATE gridgaze::dds gridgaze_dds_json)
target_compile_definitions(dds_tests PRIVATE
  GRIDGAZE_LOOPBACK_XML="${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml"
  GRIDGAZE_DDS_TEST_HELPER="$<TARGET_FILE:gridgaze_dds_test_helper>")
add_dependencies(dds_tests gridgaze_dds_test_helper)

# gridgaze-inspect against writers of the test (services/tools; not in the fuzz build).
if(TARGET gridgaze_inspect)
  gridgaze_test(inspect_tests support.cpp inspect_test.cpp)
  target_link_libraries(inspect_tests PRIVATE gridgaze::dds foreign_idl)
  target_compile_definitions(inspect_tests PRIVATE
    GRIDGAZE_LOOPBACK_XML="${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml"
    GRIDGAZE_DDS_TEST_HELPER="$<TARGET_FILE:gridgaze_dds_test_helper>"
    GRIDGAZE_INSPECT="$<TARGET_FILE:gridgaze_inspect>")
  add_dependencies(inspect_tests gridgaze_dds_test_helper gridgaze_inspect)
  # A type that is not gridgaze's, for `list`'s type discovery.
  idlc_generate(TARGET foreign_idl_generated FILES foreign_type.idl)
  get_target_property(foreign_idl_sources foreign_idl_generated INTERFACE_SOURCES)
  add_library(foreign_idl STATIC ${foreign_idl_sources})
  add_dependencies(foreign_idl foreign_idl_generated_generate)
  target_include_directories(foreign_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(foreign_idl PUBLIC CycloneDDS::ddsc)
endif()

# The services' status reports as a reader gets them. Apart from dds_tests: the fuzz build
# configures tests/dds without services/common (tests/fuzz/fuzz-build.sh).
if(TARGET gridgaze_service)
  gridgaze_test(status_reporter_tests support.cpp status_reporter_test.cpp)
  target_link_libraries(status_reporter_tests PRIVATE gridgaze::service)
  target_compile_definitions(status_reporter_tests PRIVATE
    GRIDGAZE_LOOPBACK_XML="${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml"
    GRIDGAZE_DDS_TEST_HELPER="$<TARGET_FILE:gridgaze_dds_test_helper>"
    GRIDGAZE_INSPECT="$<TARGET_FILE:gridgaze_inspect>")
endif()
