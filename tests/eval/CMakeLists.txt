# Issue 8: CI runs the quick evaluation (gridgaze::eval::evaluate, what `gridgaze-eval --quick`
# runs) once and fails when a headline result regresses past the bound written next to it in
# eval_quick_test.cpp. One ctest entry (not one per TEST): the evaluation runs once per process.
if(TARGET gridgaze::eval)
  add_executable(eval_quick_test eval_quick_test.cpp)
  target_link_libraries(eval_quick_test PRIVATE gridgaze::eval GTest::gtest GTest::gtest_main)
  target_compile_definitions(eval_quick_test PRIVATE
    EVAL_QUICK_OUT="${CMAKE_CURRENT_BINARY_DIR}/eval-quick")
  gridgaze_warnings(eval_quick_test)
  add_test(NAME eval_quick COMMAND eval_quick_test)
  # About 5 s in Release on one core; sanitizer builds run about ten times slower.
  if(GRIDGAZE_SANITIZE)
    set(eval_timeout 180)
  else()
    set(eval_timeout 90)
  endif()
  set_tests_properties(eval_quick PROPERTIES LABELS "eval;unit" TIMEOUT ${eval_timeout})
  # The evaluation's measuring tools (issue 15): stricter map measures, seed sets, build info.
  add_executable(eval_audit_test eval_audit_test.cpp)
  target_link_libraries(eval_audit_test PRIVATE gridgaze::eval GTest::gtest GTest::gtest_main)
  if(GRIDGAZE_SANITIZE OR GRIDGAZE_TSAN)
    set(eval_expected_sanitized 1)
  else()
    set(eval_expected_sanitized 0)
  endif()
  target_compile_definitions(eval_audit_test PRIVATE
    EXPECTED_BUILD_TYPE="${CMAKE_BUILD_TYPE}" EXPECTED_SANITIZED=${eval_expected_sanitized}
    EXPECTED_COMPILER_ID="${CMAKE_CXX_COMPILER_ID}")
  gridgaze_warnings(eval_audit_test)
  add_test(NAME eval_audit COMMAND eval_audit_test)
  set_tests_properties(eval_audit PROPERTIES LABELS "unit")
  # Opponent scoring of the team experiment (issue 16).
  add_executable(opponent_score_test opponent_score_test.cpp)
  target_link_libraries(opponent_score_test PRIVATE gridgaze::eval GTest::gtest GTest::gtest_main)
  gridgaze_warnings(opponent_score_test)
  add_test(NAME opponent_score COMMAND opponent_score_test)
  set_tests_properties(opponent_score PROPERTIES LABELS "unit")
endif()
