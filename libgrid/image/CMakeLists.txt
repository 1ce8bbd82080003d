# grid_image: pictures of grid maps (the figure 6.7 analogue with robot, field of view and percept
# rays over it, a generic float grid → grey image for any map such as the entropy map) and the
# map_server export (PGM + YAML). Separate from grid so that libgrid itself needs Eigen only.
add_library(grid_image
  src/map_rendering.cpp
  src/map_server_export.cpp
)
target_include_directories(grid_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(grid_image PUBLIC gridgaze::grid gridgaze::opencv PRIVATE yaml-cpp)
gridgaze_warnings(grid_image)
add_library(gridgaze::grid_image ALIAS grid_image)
