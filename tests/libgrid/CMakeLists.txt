gridgaze_test(libgrid_tests
  grid_cell_test.cpp
  grid_map_test.cpp
  map_merger_test.cpp
  entropy_test.cpp
  field_geometry_test.cpp
  camera_model_test.cpp
  bresenham_test.cpp
  drawings_test.cpp
  map_object_test.cpp
  parameter_table_test.cpp
)
target_link_libraries(libgrid_tests PRIVATE gridgaze::grid gridgaze::grid_yaml yaml-cpp)

gridgaze_benchmark(libgrid_bench libgrid_bench.cpp)
target_link_libraries(libgrid_bench PRIVATE gridgaze::grid)
# OctoMap is the yardstick of the beam and merge benchmarks (issue 22); its headers are not ours.
target_link_libraries(libgrid_bench PRIVATE ${OCTOMAP_LIBRARIES})
target_include_directories(libgrid_bench SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
