# DDS types (IDL), compiled by Cyclone's idlc into C (hence LANGUAGES C in the top-level
# project). Every struct is @final (XCDR1, readable by every DDS vendor, DDS-NOTES.md).
# idlc_generate makes an INTERFACE target whose sources would be compiled into every target that
# links it; we compile them once, into the static library gridgaze_idl, instead.
set(GRIDGAZE_IDL_FILES
  common.idl
  percepts.idl
  robot_state.idl
  ball.idl
  grid.idl
  team_share.idl
  gaze.idl
  gaze_feed.idl
  param.idl
  status.idl
  ros_map.idl
  path.idl
  ros_tf.idl
)
idlc_generate(TARGET gridgaze_idl_generated FILES ${GRIDGAZE_IDL_FILES}
              INCLUDES ${CMAKE_CURRENT_SOURCE_DIR})
get_target_property(gridgaze_idl_sources gridgaze_idl_generated INTERFACE_SOURCES)

add_library(gridgaze_idl STATIC ${gridgaze_idl_sources})
add_dependencies(gridgaze_idl gridgaze_idl_generated_generate)
# The generated headers are included as "percepts.h" etc.; SYSTEM keeps our warning flags off
# code we do not write.
target_include_directories(gridgaze_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(gridgaze_idl PUBLIC CycloneDDS::ddsc)
set_target_properties(gridgaze_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(gridgaze::idl ALIAS gridgaze_idl)
