# gridgaze::eval: the measurement code of thesis chapter 7 (issue 8) — experiment runners and
# metrics on the simulated world, the OctoMap comparison, the report — used by gridgaze-eval and
# by the scenario tests of tests/mapping and tests/gaze. No DDS.
add_library(gridgaze_eval
  src/mapped_robot.cpp
  src/mapping_experiments.cpp
  src/coverage.cpp
  src/opponent_score.cpp
  src/team_experiment.cpp
  src/world_pipeline.cpp
  src/octomap_comparison.cpp
  src/plot.cpp
  src/report.cpp
  src/markdown.cpp
  src/experiments/context.cpp
  src/experiments/runtime.cpp
  src/experiments/octomap.cpp
  src/experiments/validity.cpp
  src/experiments/accuracy.cpp
  src/experiments/coverage.cpp
  src/experiments/inhibition_of_return.cpp
  src/experiments/team.cpp
  src/experiments/targets.cpp
  src/experiments/audit.cpp
  src/evaluation.cpp
  src/seeds.cpp
  src/build_info.cpp
  src/map_audit.cpp
)
add_library(gridgaze::eval ALIAS gridgaze_eval)
target_include_directories(gridgaze_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gridgaze_eval
  PUBLIC gridgaze::pipeline gridgaze::world gridgaze::grid gridgaze::gaze gridgaze::team gridgaze::grid_image
         gridgaze::opencv
  PRIVATE ${OCTOMAP_LIBRARIES})
# OctoMap's headers are not ours: no warnings-as-errors from them.
target_include_directories(gridgaze_eval SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
gridgaze_warnings(gridgaze_eval)
# How this build was made, for the report (issue 15 item 4): on build_info.cpp alone, so that a
# change of flags recompiles one file. A sanitizer build refuses to time.
string(TOUPPER "${CMAKE_BUILD_TYPE}" gridgaze_build_type_upper)
get_directory_property(gridgaze_directory_options COMPILE_OPTIONS)
string(JOIN " " gridgaze_eval_flags ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${gridgaze_build_type_upper}}
       ${gridgaze_directory_options})
string(STRIP "${gridgaze_eval_flags}" gridgaze_eval_flags)
if(GRIDGAZE_SANITIZE OR GRIDGAZE_TSAN)
  set(gridgaze_sanitizer_build 1)
else()
  set(gridgaze_sanitizer_build 0)
endif()
set_source_files_properties(src/build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "GRIDGAZE_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";GRIDGAZE_CXX_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";GRIDGAZE_CXX_FLAGS=\"${gridgaze_eval_flags}\";GRIDGAZE_SANITIZER_BUILD=${gridgaze_sanitizer_build}")

# gridgaze-eval: lands in build/bin with every other executable (CMAKE_RUNTIME_OUTPUT_DIRECTORY).
# gridgaze-eval --bag: the metrics that need no ground truth on a recorded run (issue 21 item 4).
# Apart from gridgaze::eval, which stays free of DDS: the bag's samples are CDR (Cyclone's code).
add_library(gridgaze_eval_bag src/bag_evaluation.cpp)
target_link_libraries(gridgaze_eval_bag PUBLIC gridgaze::eval PRIVATE gridgaze::bag)
gridgaze_warnings(gridgaze_eval_bag)

add_executable(gridgaze_eval_main eval_main.cpp)
target_link_libraries(gridgaze_eval_main PRIVATE gridgaze::eval gridgaze_eval_bag gridgaze::cli)
set_target_properties(gridgaze_eval_main PROPERTIES OUTPUT_NAME gridgaze-eval)
gridgaze_warnings(gridgaze_eval_main)

# gridgaze-eval-sweep: one experiment with gaze parameters overridden, for choosing defaults on
# the report's own runs and seeds (a developer's tool, not installed).
add_executable(gridgaze_eval_sweep eval_sweep.cpp)
target_link_libraries(gridgaze_eval_sweep PRIVATE gridgaze::eval gridgaze::cli)
set_target_properties(gridgaze_eval_sweep PROPERTIES OUTPUT_NAME gridgaze-eval-sweep)
gridgaze_warnings(gridgaze_eval_sweep)
