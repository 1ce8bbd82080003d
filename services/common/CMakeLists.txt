# The command-line conventions of every binary (issue 18 item 6); no DDS, so that gridgaze-eval
# and the other offline tools use them too.
add_library(gridgaze_cli src/command_line.cpp)
target_include_directories(gridgaze_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(gridgaze_cli PRIVATE GRIDGAZE_VERSION="${PROJECT_VERSION}")
target_link_libraries(gridgaze_cli PRIVATE gridgaze::grid_yaml)
gridgaze_warnings(gridgaze_cli)
add_library(gridgaze::cli ALIAS gridgaze_cli)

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
target_link_libraries(gridgaze_service PUBLIC gridgaze::cli gridgaze::dds gridgaze::grid gridgaze::team gridgaze::pipeline
                                             PRIVATE gridgaze::grid_yaml)
gridgaze_warnings(gridgaze_service)
add_library(gridgaze::service ALIAS gridgaze_service)
