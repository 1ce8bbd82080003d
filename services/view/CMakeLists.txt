# gridgaze-view (issue 18 item 1): the team in the browser. The page's data (JSON, grids in
# base64) is built by gridgaze_view_model, which knows DDS sample types but no participant, so
# that tests/view checks it without processes; the executable is the thin DDS + HTTP edge.
add_library(gridgaze_view_model STATIC src/view_model.cpp src/view_page.cpp)
target_include_directories(gridgaze_view_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gridgaze_view_model PUBLIC gridgaze::dds gridgaze::grid)
gridgaze_warnings(gridgaze_view_model)
add_library(gridgaze::view_model ALIAS gridgaze_view_model)

# cpp-httplib: Debian's libcpp-httplib-dev (0.11, a shared library; its pkg-config file carries
# the feature macros the library was built with, which the header must see alike).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPHTTPLIB IMPORTED_TARGET cpp-httplib)
if(CPPHTTPLIB_FOUND)
  add_executable(gridgaze_view view_main.cpp)
  target_link_libraries(gridgaze_view PRIVATE gridgaze::view_model gridgaze::service
                                              PkgConfig::CPPHTTPLIB)
  set_target_properties(gridgaze_view PROPERTIES OUTPUT_NAME gridgaze-view)
  gridgaze_warnings(gridgaze_view)
else()
  message(WARNING "cpp-httplib not found (Debian libcpp-httplib-dev): gridgaze-view is not built")
endif()
