# team: what crosses between robots (thesis 8.1): down/up-sampling, quantising and zstd coding of
# shares, their fusion into the DynamicMapObjectList, teammate and opponent models, prediction,
# team-aware gaze coverage and the bandwidth budget. No DDS: the services translate.
add_library(team
  src/team_parameters.cpp
  src/quantisation.cpp
  src/grid_sampling.cpp
  src/share_codec.cpp
  src/zstd_frame.cpp
  src/team_fusion.cpp
  src/team_coverage.cpp
  src/kalman_filter.cpp
  src/opponent_tracker.cpp
  src/bandwidth.cpp
  src/team_ball.cpp
  src/clock_offset.cpp
)
target_include_directories(team PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(team PUBLIC gridgaze::grid PRIVATE zstd::libzstd_shared)
gridgaze_warnings(team)
add_library(gridgaze::team ALIAS team)
