# irl_add_plugin(NAME SOURCES ... [LIBRARIES ...] [OUTPUT_DIRECTORY DIR])
# Builds plugins/<NAME> as the module irl_<NAME>.so with hidden visibility, so that
# the descriptor alias is its only exported symbol.
function(irl_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${IRL_PLUGIN_OUTPUT_DIR})
  endif()
  add_library(irl_${name} MODULE ${ARG_SOURCES})
  target_link_libraries(irl_${name} PRIVATE irl_core ${ARG_LIBRARIES})
  set_target_properties(irl_${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY}
    INSTALL_RPATH "$ORIGIN/../..")
  irl_set_warnings(irl_${name})
  if(ARG_OUTPUT_DIRECTORY STREQUAL IRL_PLUGIN_OUTPUT_DIR)
    install(TARGETS irl_${name} LIBRARY DESTINATION lib/irl/plugins)
    add_dependencies(irl_plugins irl_${name})
  endif()
endfunction()
