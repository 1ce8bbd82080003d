gridgaze_test(world_tests
  geometry_test.cpp
  perceptor_test.cpp
  head_test.cpp
  localization_test.cpp
  ball_test.cpp
  motion_test.cpp
  scenario_test.cpp
  ball_placement_test.cpp
  world_test.cpp
  camera_rig_test.cpp
)
target_link_libraries(world_tests PRIVATE gridgaze::world)

gridgaze_benchmark(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE gridgaze::world)
