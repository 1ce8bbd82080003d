add_executable(gridgaze-demo demo_main.cpp)
target_link_libraries(gridgaze-demo PRIVATE gridgaze::grid gridgaze::opencv)
gridgaze_warnings(gridgaze-demo)
