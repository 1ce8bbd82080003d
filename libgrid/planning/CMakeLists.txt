# grid_planning (issue 19, thesis 8 and 8.1): path planning on the OccupancyGridMap, a cost map
# with the robot's radius inflated by cv::distanceTransform, A* with line-of-sight smoothing and
# hysteresis, and the potential-field planner of the outlook. Separate from grid so that libgrid
# itself needs Eigen only (as grid_image).
add_library(grid_planning
  src/planning_parameters.cpp
  src/path_planner.cpp
)
target_include_directories(grid_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(grid_planning PUBLIC gridgaze::grid PRIVATE gridgaze::opencv
                                    gridgaze::grid_yaml yaml-cpp)
gridgaze_warnings(grid_planning)
add_library(gridgaze::grid_planning ALIAS grid_planning)
