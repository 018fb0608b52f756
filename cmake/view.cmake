# The interactive viewer (crater view): target crater_view, built when the renderer is built
# and cpp-httplib (Debian's libcpp-httplib-dev) is found; skipped with a message otherwise.
#
# src/view/page/* (the page's HTML, JS and CSS) is embedded into a generated .cpp
# (cmake/embed_files.cmake).

include(${CMAKE_CURRENT_LIST_DIR}/embed_files.cmake)

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CRATER_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
endif()
find_path(CRATER_HTTPLIB_HEADER httplib.h)
if(NOT TARGET crater_render OR NOT CRATER_HTTPLIB_FOUND OR NOT CRATER_HTTPLIB_HEADER)
  message(STATUS "crater view: skipped (needs the renderer and libcpp-httplib-dev)")
  return()
endif()

get_filename_component(crater_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
file(GLOB crater_view_sources CONFIGURE_DEPENDS ${crater_root}/src/view/*.cpp)
file(GLOB crater_page_files CONFIGURE_DEPENDS
     ${crater_root}/src/view/page/*.html ${crater_root}/src/view/page/*.js
     ${crater_root}/src/view/page/*.css)
list(SORT crater_page_files)
set(crater_embedded_page ${CMAKE_BINARY_DIR}/generated/crater_embedded_page.cpp)

crater_embed_files(OUTPUT ${crater_embedded_page} HEADER view/page_assets.hpp
                   FUNCTION embeddedPageFile COMMENT "Embedding the viewer's page"
                   INPUTS ${crater_page_files})

add_library(crater_view STATIC ${crater_view_sources} ${crater_embedded_page})
target_include_directories(crater_view PUBLIC ${crater_root}/src)
target_link_libraries(crater_view
  PUBLIC crater_render crater_run crater_scene crater_io crater_analysis crater_core
         Threads::Threads
  PRIVATE PkgConfig::CRATER_HTTPLIB nlohmann_json::nlohmann_json)
if(TARGET crater_warnings)
  target_link_libraries(crater_view PRIVATE crater_warnings)
endif()
