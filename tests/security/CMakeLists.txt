# DDS Security tests (issue 9): certificates from services/security/make-team-certs (openssl)
# in a temporary folder, every participant its own gridgaze-security-probe process on loopback.
add_executable(gridgaze_security_probe security_probe.cpp)
target_link_libraries(gridgaze_security_probe PRIVATE gridgaze::dds)
set_target_properties(gridgaze_security_probe PROPERTIES OUTPUT_NAME gridgaze-security-probe)
gridgaze_warnings(gridgaze_security_probe)

add_executable(security_tests security_test.cpp ${PROJECT_SOURCE_DIR}/tests/services/process.cpp)
target_include_directories(security_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/services)
target_link_libraries(security_tests PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(security_tests PRIVATE
  GRIDGAZE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRIDGAZE_SECURITY_PROBE="$<TARGET_FILE:gridgaze_security_probe>")
gridgaze_warnings(security_tests)
add_dependencies(security_tests gridgaze_security_probe)
# One ctest test for the whole program: the certificates (three teams, about 5 s of openssl on
# a busy machine) are made once for all cases, which then take about 3 s each. Label
# multiprocess: tests/run --tsan runs it.
add_test(NAME security_dds COMMAND security_tests)
set_tests_properties(security_dds PROPERTIES LABELS "multiprocess;security" TIMEOUT 300)
