# gridgaze-demo: the deployed pipeline in one process on the simulated world (see demo_main.cpp).
if(TARGET gridgaze::eval)
  add_executable(gridgaze-demo demo_main.cpp)
  target_link_libraries(gridgaze-demo PRIVATE gridgaze::eval gridgaze::grid_image gridgaze::cli)
  gridgaze_warnings(gridgaze-demo)
endif()
