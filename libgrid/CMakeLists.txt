# libgrid: grid maps, cells, merging, drawings, map objects, camera sensor model and map
# generation (thesis 6.1, 6.2). Depends on Eigen only; images are the separate grid_image target.
add_library(grid
  src/grid_map.cpp
  src/field_geometry.cpp
  src/camera_model.cpp
  src/map_object.cpp
  src/parameter_table.cpp
)
target_include_directories(grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(grid PUBLIC Eigen3::Eigen)
gridgaze_warnings(grid)
# sqrt without errno (the beams' 6.9 distance per cell) and no floating-point traps, as libgaze:
# the results are the same, nothing in libgrid reads errno or exception flags (issue 22).
target_compile_options(grid PRIVATE -fno-math-errno -fno-trapping-math)
add_library(gridgaze::grid ALIAS grid)

# Parameter files (yaml-cpp), a separate target so that libgrid itself needs Eigen only.
add_library(grid_yaml yaml/src/yaml_parameters.cpp)
target_include_directories(grid_yaml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/yaml/include)
target_link_libraries(grid_yaml PUBLIC grid PRIVATE yaml-cpp)
gridgaze_warnings(grid_yaml)
add_library(gridgaze::grid_yaml ALIAS grid_yaml)

include(mapping.cmake)
add_subdirectory(image)
add_subdirectory(planning)
