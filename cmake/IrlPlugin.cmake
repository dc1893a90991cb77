# irl_add_plugin(NAME SOURCES ... [LIBRARIES ...] [OUTPUT_DIRECTORY DIR])
# irl_add_plugin_library(NAME [SHARED] SOURCES ... [LIBRARIES ...] [PRIVATE_LIBRARIES ...])
#
# irl_add_plugin:
# Builds the module irl_<NAME>.so against irl::api with hidden visibility, so that the
# descriptor and its ABI stamp are its only exported symbols, and installs it into
# LIBDIR/irl/plugins. The same file serves this repository's plugins and, installed
# with the irl CMake package (find_package(irl)), plugins built outside of it.
include(GNUInstallDirs)

function(irl_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_OUTPUT_DIRECTORY)
    if(DEFINED IRL_PLUGIN_OUTPUT_DIR)
      set(ARG_OUTPUT_DIRECTORY ${IRL_PLUGIN_OUTPUT_DIR})
    else()
      set(ARG_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endif()
  endif()
  add_library(irl_${name} MODULE ${ARG_SOURCES})
  target_link_libraries(irl_${name} PRIVATE irl::api ${ARG_LIBRARIES})
  target_compile_features(irl_${name} PRIVATE cxx_std_20)
  set_target_properties(irl_${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY}
    INSTALL_RPATH "$ORIGIN/../..")
  # The host refuses a plugin file or folder that its group or others can write
  # (docs/plugins.md), which a build under umask 002 would make: take that away.
  add_custom_command(TARGET irl_${name} POST_BUILD
    COMMAND chmod go-w $<TARGET_FILE:irl_${name}> $<TARGET_FILE_DIR:irl_${name}>
    VERBATIM)
  if(COMMAND irl_set_warnings)
    irl_set_warnings(irl_${name})
  endif()
  if(TARGET irl_plugins)
    # In this repository: only the plugins the host ships (not the test faults).
    if(ARG_OUTPUT_DIRECTORY STREQUAL IRL_PLUGIN_OUTPUT_DIR)
      install(TARGETS irl_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/irl/plugins)
      add_dependencies(irl_plugins irl_${name})
    endif()
  else()
    install(TARGETS irl_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/irl/plugins)
  endif()
endfunction()

# irl_add_plugin_library: code that several plugins share (and tests reach directly),
# as the library irl_<NAME> whose folder is its public include directory, built
# against irl::api. Static by default, position-independent with hidden visibility
# like the plugins that link it, so that nothing of it is exported from them. SHARED
# when the plugins must share one copy of its state (irl_speech: one lock around
# espeak-ng's globals); a shared one is installed into LIBDIR beside libirl_core.
function(irl_add_plugin_library name)
  cmake_parse_arguments(ARG "SHARED" "" "SOURCES;LIBRARIES;PRIVATE_LIBRARIES" ${ARGN})
  if(ARG_SHARED)
    add_library(irl_${name} SHARED ${ARG_SOURCES})
    set_target_properties(irl_${name} PROPERTIES INSTALL_RPATH "$ORIGIN")
    install(TARGETS irl_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  else()
    add_library(irl_${name} STATIC ${ARG_SOURCES})
    set_target_properties(irl_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
                          CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  endif()
  target_include_directories(irl_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(irl_${name} PUBLIC irl::api ${ARG_LIBRARIES} PRIVATE ${ARG_PRIVATE_LIBRARIES})
  if(COMMAND irl_set_warnings)
    irl_set_warnings(irl_${name})
  endif()
endfunction()
