# stplan::render — OSMesa frames, PNG and video; the only OpenGL user.
stplan_library(render
  SOURCES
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
  PUBLIC stplan_geometry
  PRIVATE stplan_io Freetype::Freetype PNG::PNG ${CMAKE_DL_LIBS})  # io: the atomic file writer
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
