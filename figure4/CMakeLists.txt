# The reproduction of Figure 4 of Shih, Lee & Gruver (1990): application
# code on top of the renderer (the panels, the composed figure and its
# caption), used by `stplan figure4` and its tests; not installed.
add_library(stplan_figure4 STATIC src/figure.cpp)
target_include_directories(stplan_figure4 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stplan_figure4 PUBLIC stplan_render)
