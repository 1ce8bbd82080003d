# The single-robot mapping pipeline (issue 4, thesis 6.1.6, 6.2, 4.2): camera sensor model,
# ObstacleMapModeling, table 6.1 parameters and the sector-model baseline. Included from
# libgrid/CMakeLists.txt so that the sources join the grid target.
target_sources(grid PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/mapping_parameters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/camera_sensor_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/obstacle_map_modeling.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/sector_model.cpp
)
