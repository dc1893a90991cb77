# The host: the library irl_core (plugin API, registry, config, loop, runner,
# results) and the irl executable.
add_custom_target(irl_plugins)

add_library(irl_core SHARED
  src/affordance.cpp
  src/comparisons.cpp
  src/config_node.cpp
  src/episode_states.cpp
  src/errors.cpp
  src/experiment_load.cpp
  src/experiment_resolve.cpp
  src/file_io.cpp
  src/feedback_channel.cpp
  src/feedback_settings.cpp
  src/recorded_feedback.cpp
  src/interactive_loop.cpp
  src/optimal_policy.cpp
  src/q_table_file.cpp
  src/params.cpp
  src/params_check.cpp
  src/prediction_cache.cpp
  src/progress_line.cpp
  src/recording_bank.cpp
  src/plan.cpp
  src/registry.cpp
  src/results.cpp
  src/returns_file.cpp
  src/runner.cpp
  src/shell.cpp
  src/stats.cpp
  src/stage_inputs.cpp
  src/suite.cpp
  src/wav.cpp)
target_include_directories(irl_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(irl_core PUBLIC fmt::fmt Boost::filesystem ${CMAKE_DL_LIBS} Threads::Threads
                               PRIVATE ${IRL_YAML_CPP})
# The source and build trees are this build's business, not an installed plugin's.
target_compile_definitions(irl_core PUBLIC
  "$<BUILD_INTERFACE:IRL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\">"
  "$<BUILD_INTERFACE:IRL_BUILD_PLUGIN_DIR=\"${IRL_PLUGIN_OUTPUT_DIR}\">")
set_target_properties(irl_core PROPERTIES INSTALL_RPATH "$ORIGIN" EXPORT_NAME core)
irl_set_warnings(irl_core)

# irl_host: the host's own headers (core/src) for what is built with the host: the
# executable, the drawing and live libraries, the tests and tools. Plugins (irl::api)
# see include/irl only.
add_library(irl_host INTERFACE)
target_include_directories(irl_host INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(irl_host INTERFACE irl_core)

# irl::api: what a plugin compiles and links against (the headers of include/irl and
# the host library that defines their out-of-line parts).
add_library(irl_api INTERFACE)
target_link_libraries(irl_api INTERFACE irl_core)
target_compile_features(irl_api INTERFACE cxx_std_20)
set_target_properties(irl_api PROPERTIES EXPORT_NAME api)
add_library(irl::api ALIAS irl_api)

add_subdirectory(src/live)

# What the executable and the drawing library share (position-independent, as the
# library needs).
add_library(irl_cli_support STATIC src/cli/args.cpp src/cli/command_support.cpp)
target_link_libraries(irl_cli_support PUBLIC irl_host)
set_target_properties(irl_cli_support PROPERTIES POSITION_INDEPENDENT_CODE ON)
irl_set_warnings(irl_cli_support)

# libirl_drawing.so: irl replay and irl live, the commands that draw the table with
# OpenCV. The host loads it only when one of them runs (src/cli/drawing_commands.cpp).
set_target_properties(irl_live PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(irl_drawing SHARED
  src/cli/drawing_library.cpp
  src/cli/live_command.cpp
  src/cli/replay_command.cpp
  src/cli/replay_media.cpp
  src/cli/replay_session.cpp
  src/cli/table_captions.cpp
  src/cli/table_renderer.cpp)
target_link_libraries(irl_drawing PRIVATE irl_cli_support irl_host irl_live irl_live_server
                                          opencv_imgproc opencv_imgcodecs opencv_videoio)
set_target_properties(irl_drawing PROPERTIES INSTALL_RPATH "$ORIGIN")
irl_set_warnings(irl_drawing)

add_executable(irl
  src/cli/affordance_command.cpp
  src/cli/bench_command.cpp
  src/cli/command_table.cpp
  src/cli/drawing_commands.cpp
  src/cli/env_command.cpp
  src/cli/main.cpp
  src/cli/merge_command.cpp
  src/cli/plan_command.cpp
  src/cli/plugins_command.cpp
  src/cli/recognizer_command.cpp
  src/cli/progress.cpp
  src/cli/run_command.cpp
  src/cli/slurm_command.cpp)
target_link_libraries(irl PRIVATE irl_cli_support irl_host)
target_compile_definitions(irl PRIVATE IRL_VERSION="${PROJECT_VERSION}")
set_target_properties(irl PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
irl_set_warnings(irl)
# Building irl builds the plugins it loads; the drawing library (irl replay, irl live)
# is built with everything else, not with the irl target alone, which is what the quick
# start builds first (tools/quickstart.sh).
add_dependencies(irl irl_plugins)

install(TARGETS irl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS irl_drawing LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS irl_core irl_api EXPORT irlTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/irl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
