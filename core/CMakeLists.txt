# The host: the library irl_core and the irl executable. The library's sources are in
# rooms by layer, bottom up (core/src/README.md): util, api, registry, config, feedback,
# run, results; cli and live are above them.
add_custom_target(irl_plugins)

add_library(irl_core SHARED
  src/util/errors.cpp
  src/util/progress_line.cpp
  src/util/shell.cpp
  src/util/stats.cpp
  src/util/text_file.cpp
  src/util/threads.cpp
  src/util/yaml_quote.cpp
  src/api/affordance.cpp
  src/api/episode_states.cpp
  src/api/file_io.cpp
  src/api/hash.cpp
  src/api/optimal_policy.cpp
  src/api/params.cpp
  src/api/q_table_file.cpp
  src/api/stream.cpp
  src/api/view.cpp
  src/api/wav.cpp
  src/registry/plugin_code.cpp
  src/registry/registry.cpp
  src/config/comparison.cpp
  src/config/config_node.cpp
  src/config/experiment_load.cpp
  src/config/experiment_resolve.cpp
  src/config/feedback_settings.cpp
  src/config/params_check.cpp
  src/config/returns_format.cpp
  src/config/stage_inputs.cpp
  src/config/suite.cpp
  src/feedback/channel_factory.cpp
  src/feedback/prediction_cache.cpp
  src/feedback/recorded_feedback.cpp
  src/feedback/recording_bank.cpp
  src/feedback/teacher_split.cpp
  src/run/interactive_loop.cpp
  src/run/plan.cpp
  src/run/runner.cpp
  src/results/comparisons.cpp
  src/results/results.cpp
  src/results/returns_file.cpp)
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
  src/cli/frames.cpp)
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
