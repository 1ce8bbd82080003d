# What every service shares: command line, status reports, live parameters.
add_library(gridgaze_service
  src/options.cpp
  src/status.cpp
  src/parameter_service.cpp
  src/team_link.cpp
  src/intake.cpp
  src/service_host.cpp
  src/frame_assembly.cpp
)
target_include_directories(gridgaze_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gridgaze_service PUBLIC gridgaze::dds gridgaze::grid gridgaze::team gridgaze::pipeline
                                             PRIVATE gridgaze::grid_yaml)
gridgaze_warnings(gridgaze_service)
add_library(gridgaze::service ALIAS gridgaze_service)
