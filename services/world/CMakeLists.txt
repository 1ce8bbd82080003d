# gridgaze_world: the simulated RoboCup KidSize world (issue 3), the stand-in for the thesis'
# MuRoSimF (3.2). A plain library, no DDS: the world service translates its outputs.
add_library(gridgaze_world
  src/random.cpp
  src/footprint.cpp
  src/shadow.cpp
  src/objects.cpp
  src/occlusion.cpp
  src/camera_rig.cpp
  src/detection_errors.cpp
  src/head.cpp
  src/head_measurement.cpp
  src/obstacle_perceptor.cpp
  src/ball.cpp
  src/ball_perceptor.cpp
  src/ball_model.cpp
  src/landmarks.cpp
  src/failures.cpp
  src/localization.cpp
  src/motion.cpp
  src/ground_truth.cpp
  src/scenario.cpp
  src/world.cpp
)
add_library(gridgaze::world ALIAS gridgaze_world)
target_include_directories(gridgaze_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gridgaze_world PUBLIC gridgaze::grid Eigen3::Eigen PRIVATE yaml-cpp)
target_compile_definitions(gridgaze_world PUBLIC
  GRIDGAZE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/config/scenarios")
gridgaze_warnings(gridgaze_world)

# gridgaze-world: the world service (DDS), see service_main.cpp.
if(TARGET gridgaze::service)
  add_executable(gridgaze_world_service service_main.cpp)
  target_link_libraries(gridgaze_world_service PRIVATE gridgaze_world gridgaze::service)
  set_target_properties(gridgaze_world_service PROPERTIES OUTPUT_NAME gridgaze-world)
  gridgaze_warnings(gridgaze_world_service)
endif()
