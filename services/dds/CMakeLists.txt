# gridgaze_dds: the thin C++ layer over Cyclone's C API (participant, topics, readers, writers,
# QoS presets, partitions, waitsets) and the conversions between DDS samples and library types.
add_library(gridgaze_dds
  src/convert.cpp
  src/path_convert.cpp
  src/gaze_command.cpp
  src/gaze_feed.cpp
  src/grid_codec.cpp
  src/error.cpp
  src/matched.cpp
  src/participant.cpp
  src/qos.cpp
  src/sample.cpp
  src/shutdown.cpp
  src/topics.cpp
  src/waitset.cpp
)
target_include_directories(gridgaze_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# pipeline: the GazeFeed it converts (and through it team/, whose zstd frame checks validation
# shares with the share decoder, team/zstd_frame.hpp).
target_link_libraries(gridgaze_dds PUBLIC gridgaze::idl gridgaze::grid gridgaze::pipeline CycloneDDS::ddsc
                                          Threads::Threads)
gridgaze_warnings(gridgaze_dds)
add_library(gridgaze::dds ALIAS gridgaze_dds)

# JSON printers of the sample types (display for gridgaze-inspect; tested in tests/dds).
add_library(gridgaze_dds_json STATIC tools/json_print.cpp)
target_include_directories(gridgaze_dds_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(gridgaze_dds_json PUBLIC gridgaze::dds)
gridgaze_warnings(gridgaze_dds_json)

# gridgaze-inspect itself is in services/tools (it uses the command line of services/common).
