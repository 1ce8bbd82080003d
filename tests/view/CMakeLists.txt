# gridgaze-view (issue 18): the page's data without processes (unit), and the page in headless
# Chromium over a running team (labels browser and multiprocess).
gridgaze_test(view_tests view_model_test.cpp)
target_link_libraries(view_tests PRIVATE gridgaze::view_model)

if(TARGET gridgaze_view)
  add_executable(view_browser_tests browser_test.cpp)
  target_link_libraries(view_browser_tests PRIVATE GTest::gtest GTest::gtest_main
                                                   services_test_harness gridgaze::opencv)
  target_compile_definitions(view_browser_tests PRIVATE
    GRIDGAZE_VIEW_ARTEFACTS="${CMAKE_CURRENT_BINARY_DIR}/artefacts")
  gridgaze_warnings(view_browser_tests)
  add_dependencies(view_browser_tests gridgaze_world_service gridgaze_mapper gridgaze_gaze
                   gridgaze_view)
  add_test(NAME view_browser COMMAND view_browser_tests)
  set_tests_properties(view_browser PROPERTIES TIMEOUT 120 LABELS "multiprocess;browser")
endif()
