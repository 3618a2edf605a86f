# stplan::render — OSMesa frames, PNG and video; the only OpenGL user.
add_library(stplan_render
  src/image.cpp
  src/png.cpp
  src/gl_context.cpp
  src/font.cpp
  src/painter.cpp
  src/plot.cpp
  src/scene2d.cpp
  src/scene3d.cpp
  src/renderer.cpp
  src/figure4.cpp
  src/video.cpp
)
add_library(stplan::render ALIAS stplan_render)
set_target_properties(stplan_render PROPERTIES EXPORT_NAME render POSITION_INDEPENDENT_CODE ON)
target_include_directories(stplan_render
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
# stplan_io only for its atomic file writer.
target_link_libraries(stplan_render
  PUBLIC stplan_planner
  PRIVATE stplan_io PkgConfig::OSMESA Freetype::Freetype PNG::PNG)
