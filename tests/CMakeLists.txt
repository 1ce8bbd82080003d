include(GoogleTest)

# A GoogleTest executable whose tests ctest discovers one by one.
function(gridgaze_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock)
  gridgaze_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

# A Google Benchmark executable: built with the tests, run by hand (speed is reported, never
# asserted in a test).
function(gridgaze_benchmark name)
  add_executable(${name} ${ARGN})
  if(NOT GRIDGAZE_BENCHMARKS)
    # Defined but not built by default, so that target_link_libraries calls keep working.
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
  gridgaze_warnings(${name})
endfunction()

# One folder per part; a part that is not there yet is skipped.
foreach(part libgrid planning world mapping gaze pipeline dds services team eval security fuzz bench bag view ros2)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST GRIDGAZE_SKIP_PARTS)
    add_subdirectory(${part})
  endif()
endforeach()
