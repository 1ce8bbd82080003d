# libgaze (namespace gaze): entropy map, search space and movement costs, particles, field of
# view entropy, inhibition of return, body exclusion, head behaviours and the per-frame
# ActiveGazeControl (thesis 6.3). Depends on libgrid; parameter files through grid_yaml.
add_library(gaze
  src/gaze_parameters.cpp
  src/body_exclusion.cpp
  src/search_space.cpp
  src/particles.cpp
  src/inhibition_of_return.cpp
  src/entropy_grid_map.cpp
  src/field_of_view_entropy.cpp
  src/head_behaviors.cpp
  src/active_gaze_control.cpp
)
target_include_directories(gaze PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gaze PUBLIC gridgaze::grid gridgaze::grid_yaml)
gridgaze_warnings(gaze)
# The per-cell weight of 6.26-6.33 vectorises only when the compiler may evaluate both sides of
# a select and use sqrtps: no errno from sqrt, no floating-point traps. Nothing in libgaze reads
# errno or floating-point exception flags.
target_compile_options(gaze PRIVATE -fno-math-errno -fno-trapping-math)
add_library(gridgaze::gaze ALIAS gaze)

# Pictures like figures 6.9-6.11 (OpenCV), a separate target so that libgaze needs no OpenCV.
add_library(gaze_image image/src/gaze_image.cpp)
target_include_directories(gaze_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/image/include)
target_link_libraries(gaze_image PUBLIC gaze gridgaze::grid_image gridgaze::opencv)
gridgaze_warnings(gaze_image)
add_library(gridgaze::gaze_image ALIAS gaze_image)
