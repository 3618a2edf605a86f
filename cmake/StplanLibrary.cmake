# stplan_library(NAME SOURCES ... [PUBLIC libs...] [PRIVATE libs...]): one of
# stplan's libraries, stplan_NAME with the alias stplan::NAME, its public
# headers in include/ beside this call, its internal ones in src/.
function(stplan_library name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(stplan_${name} ${L_SOURCES})
  add_library(stplan::${name} ALIAS stplan_${name})
  set_target_properties(stplan_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(stplan_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE src)
  target_link_libraries(stplan_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
endfunction()
