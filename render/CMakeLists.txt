# stplan::render — OSMesa frames, PNG and video; the only OpenGL user.
add_library(stplan_render
  src/image.cpp
  src/png.cpp
  src/gl_loader.cpp
  src/gl_context.cpp
  src/font.cpp
  src/painter.cpp
  src/plot.cpp
  src/scene2d.cpp
  src/scene3d.cpp
  src/renderer.cpp
  src/motion.cpp
  src/video.cpp
)
add_library(stplan::render ALIAS stplan_render)
set_target_properties(stplan_render PROPERTIES EXPORT_NAME render POSITION_INDEPENDENT_CODE ON)
target_include_directories(stplan_render
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
# stplan_io only for its atomic file writer.
target_link_libraries(stplan_render
  PUBLIC stplan_geometry
  PRIVATE stplan_io Freetype::Freetype PNG::PNG ${CMAKE_DL_LIBS})
# libOSMesa is opened at run time by its soname (src/gl.h): its headers at
# build time, the library only when a frame is drawn.
target_include_directories(stplan_render PRIVATE ${OSMESA_INCLUDE_DIRS})
find_library(STPLAN_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
file(REAL_PATH "${STPLAN_OSMESA_LIBRARY}" osmesa_file)
get_filename_component(osmesa_file "${osmesa_file}" NAME)
string(REGEX MATCH "^lib[^.]+\\.so\\.[0-9]+" osmesa_soname "${osmesa_file}")
if(NOT osmesa_soname)
  message(FATAL_ERROR "cannot tell the soname of ${STPLAN_OSMESA_LIBRARY}")
endif()
set_source_files_properties(src/gl_loader.cpp PROPERTIES
  COMPILE_DEFINITIONS STPLAN_OSMESA_SONAME="${osmesa_soname}")
