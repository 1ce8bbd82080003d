# The executables and their libraries; each part lives in its own folder, a part that is not
# there yet is skipped.
foreach(part pipeline dds common world mapper gaze team tools eval demo bag view)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST GRIDGAZE_SKIP_PARTS)
    add_subdirectory(${part})
  endif()
endforeach()
