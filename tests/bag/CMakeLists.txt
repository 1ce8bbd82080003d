# Bags (issue 21): the bag file, CDR decoding and the offline replay's bad-input handling in one
# process; the record-replay determinism of a team run as a multi-process test.
gridgaze_test(bag_tests bag_file_test.cpp cdr_test.cpp)
target_link_libraries(bag_tests PRIVATE gridgaze::bag)

# Record a three-robot lockstep team run, replay it offline, compare (domain 110).
add_executable(bag_record_replay_tests record_replay_test.cpp)
target_link_libraries(bag_record_replay_tests PRIVATE GTest::gtest GTest::gtest_main
                                                      services_test_harness gridgaze::bag
                                                      gridgaze_eval_bag)
gridgaze_warnings(bag_record_replay_tests)
add_dependencies(bag_record_replay_tests gridgaze_world_service gridgaze_mapper gridgaze_gaze
                 gridgaze_record)
add_test(NAME bag_record_replay COMMAND bag_record_replay_tests)
set_tests_properties(bag_record_replay PROPERTIES TIMEOUT 300 LABELS multiprocess)
