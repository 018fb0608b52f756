# The OSMesa renderer, PNG/MP4 writers and media sink: target crater_render.
#
# Included by the top-level CMakeLists.txt when CRATER_WITH_RENDER is ON. shaders/*.vert,
# shaders/*.frag and src/render/gl_bindings.hpp are embedded into a generated .cpp
# (cmake/embed_files.cmake), so the binary needs no shader files.

include(${CMAKE_CURRENT_LIST_DIR}/embed_files.cmake)

find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Freetype REQUIRED)
# OSMesa alone: it exports every GL entry point, and adding libGL breaks glGetString.
pkg_check_modules(CRATER_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CRATER_FFMPEG REQUIRED IMPORTED_TARGET
                  libavcodec libavformat libswscale libavutil)

get_filename_component(crater_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
file(GLOB crater_render_sources CONFIGURE_DEPENDS ${crater_root}/src/render/*.cpp)
file(GLOB crater_shader_files CONFIGURE_DEPENDS
     ${crater_root}/shaders/*.vert ${crater_root}/shaders/*.frag)
list(SORT crater_shader_files)
set(crater_embed_inputs ${crater_shader_files} ${crater_root}/src/render/gl_bindings.hpp)
set(crater_embedded_cpp ${CMAKE_BINARY_DIR}/generated/crater_embedded_shaders.cpp)

crater_embed_files(OUTPUT ${crater_embedded_cpp} HEADER render/shader_sources.hpp
                   FUNCTION embeddedShader COMMENT "Embedding shaders"
                   INPUTS ${crater_embed_inputs})

add_library(crater_render STATIC ${crater_render_sources} ${crater_embedded_cpp})
# Position-independent like the other layers (CMakeLists.txt), for the Python module.
set_target_properties(crater_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(crater_render PRIVATE -fno-semantic-interposition)
target_include_directories(crater_render PUBLIC ${crater_root}/src)
target_link_libraries(crater_render
  PUBLIC crater_core
  PRIVATE crater_analysis PkgConfig::CRATER_OSMESA PkgConfig::CRATER_FFMPEG PNG::PNG ZLIB::ZLIB
          Freetype::Freetype)
if(TARGET crater_warnings)
  target_link_libraries(crater_render PRIVATE crater_warnings)
endif()
# The DejaVu font of Debian's fonts-dejavu-core, for the overlay's text.
target_compile_definitions(crater_render PRIVATE
  CRATER_DEFAULT_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
