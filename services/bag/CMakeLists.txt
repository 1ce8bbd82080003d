# gridgaze_bag: rosbag2-compatible SQLite3 bags (issue 21): the bag file (bag_file.hpp, no DDS),
# CDR decoding of recorded samples (cdr.hpp, Cyclone's stream code, no participant), bag topic
# names, and the offline replay into the pipeline stages. gridgaze-record and gridgaze-replay
# are its DDS edges.
find_package(SQLite3 REQUIRED)

add_library(gridgaze_bag
  src/bag_file.cpp
  src/bag_topics.cpp
  src/cdr.cpp
  src/offline_replay.cpp
)
target_include_directories(gridgaze_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gridgaze_bag PUBLIC gridgaze::dds gridgaze::pipeline gridgaze::service
                                          SQLite::SQLite3)
gridgaze_warnings(gridgaze_bag)
add_library(gridgaze::bag ALIAS gridgaze_bag)

add_executable(gridgaze_record record_main.cpp)
target_link_libraries(gridgaze_record PRIVATE gridgaze::bag)
set_target_properties(gridgaze_record PROPERTIES OUTPUT_NAME gridgaze-record)
gridgaze_warnings(gridgaze_record)

add_executable(gridgaze_replay replay_main.cpp)
target_link_libraries(gridgaze_replay PRIVATE gridgaze::bag gridgaze::grid_image)
set_target_properties(gridgaze_replay PROPERTIES OUTPUT_NAME gridgaze-replay)
gridgaze_warnings(gridgaze_replay)
