include(GoogleTest)

# What every test executable shares, compiled once: the test helpers (test_support.h)
# and the precompiled header of googletest, fmt and the standard headers (each test
# executable reuses it: one precompiled header instead of one per executable).
add_library(irl_test_support STATIC test_support.cpp)
target_link_libraries(irl_test_support PUBLIC irl_host GTest::gtest)
target_include_directories(irl_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(irl_test_support PRIVATE IRL_EXE="$<TARGET_FILE:irl>")
target_compile_options(irl_test_support PRIVATE -Og)
target_precompile_headers(irl_test_support PRIVATE <gtest/gtest.h> <fmt/format.h> <filesystem> <map>
                          <memory> <string> <vector>)
irl_set_warnings(irl_test_support)

# irl_add_test(NAME SOURCES ...): every test target is made the same way.
function(irl_add_test name)
  cmake_parse_arguments(ARG "" "LOCK" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # Not in unity builds (the asan preset's): test files of one suite each have their
  # own file-local fixtures and helpers of the same names (kBase, experiment(), Case).
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  target_link_libraries(${name} PRIVATE irl_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    IRL_EXE="$<TARGET_FILE:irl>"
    IRL_FAULTY_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/faulty_plugins"
    IRL_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/test_plugins")
  add_dependencies(${name} irl irl_plugins irl_faulty_plugins irl_test_plugins)
  # The test code itself at -Og (the host and plugins under test keep the build's -O3 or
  # -O2), with irl_test_support's precompiled header: building the tests is most of the
  # README's test command on a fresh machine, and their code is mostly assertions, whose
  # optimisation costs more than it saves. -Og, not -O0: at -O0 with the precompiled
  # header GCC 12 refuses Eigen's _mm_prefetch (docs/development.md, "Test command time").
  target_compile_options(${name} PRIVATE -Og)
  target_precompile_headers(${name} REUSE_FROM irl_test_support)
  irl_set_warnings(${name})
  # LOCK: a resource its tests hold while they run (tests/live/CMakeLists.txt, chromium).
  set(lock)
  if(ARG_LOCK)
    set(lock RESOURCE_LOCK ${ARG_LOCK})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30
                       PROPERTIES TIMEOUT 300 ENVIRONMENT_MODIFICATION "IRL_PLUGIN_PATH=unset:" ${lock})
endfunction()

# The tests of the calling folder run without the user's IRL_PLUGIN_PATH: plugins of
# their own would change what the tests load (irl_add_test's tests set the same).
function(irl_isolate_tests)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(tests)
    set_tests_properties(${tests} PROPERTIES ENVIRONMENT_MODIFICATION "IRL_PLUGIN_PATH=unset:")
  endif()
endfunction()

# Plugins built broken on purpose, each in a folder of its own.
add_custom_target(irl_faulty_plugins)
foreach(fault no_symbol wrong_api wrong_layout wrong_abi)
  irl_add_plugin(fault_${fault} SOURCES faulty_plugins/${fault}/${fault}.cpp
                 OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/faulty_plugins/${fault})
  add_dependencies(irl_faulty_plugins irl_fault_${fault})
endforeach()
target_compile_definitions(irl_fault_wrong_abi PRIVATE _GLIBCXX_USE_CXX11_ABI=0)
foreach(copy a b)
  irl_add_plugin(fault_duplicate_${copy} SOURCES faulty_plugins/duplicate/duplicate.cpp
                 OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/faulty_plugins/duplicate)
  target_compile_definitions(irl_fault_duplicate_${copy} PRIVATE DUPLICATE_VERSION="0.0.${copy}")
  add_dependencies(irl_faulty_plugins irl_fault_duplicate_${copy})
endforeach()

# Plugins that only the tests use (--plugin-path IRL_TEST_PLUGIN_DIR), each in a folder
# of its own holding NAME.cpp: none is among the built plugins the contract tests
# enumerate, and none is installed.
add_custom_target(irl_test_plugins)
file(GLOB test_plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/test_plugins/*)
foreach(dir ${test_plugin_dirs})
  get_filename_component(plugin ${dir} NAME)
  irl_add_plugin(${plugin} SOURCES ${dir}/${plugin}.cpp
                 OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
  set_target_properties(irl_${plugin} PROPERTIES EXCLUDE_FROM_ALL ON)
  add_dependencies(irl_test_plugins irl_${plugin})
endforeach()

# Every test file of a folder is found by its name (*_test.cpp): adding a test, or a
# plugin with tests of its own (plugins/NAME/*_test.cpp), edits nothing here.
file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
irl_add_test(core_tests SOURCES ${core_test_sources})

# The plugins: the contract tests of every kind (tests/plugins/*_contract_test.cpp,
# each over every built plugin of its kind), the tests of plugins by kind, and the tests
# a plugin's folder holds.
file(GLOB plugin_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*_test.cpp
     ${PROJECT_SOURCE_DIR}/plugins/*/*_test.cpp)
irl_add_test(plugin_tests SOURCES ${plugin_test_sources} plugins/contract.cpp)
# The recogniser contract makes its gesture bank with the build's irl_make_gesture_bank;
# gesture_gwr's own tests train on the gesture library's banks.
# speech_adaptation_test plants and damages the speech recognisers' saved adaptations.
target_link_libraries(plugin_tests PRIVATE irl_gesture irl_speech
                      $<TARGET_NAME_IF_EXISTS:irl_gesture_synth>)
add_dependencies(plugin_tests irl_make_gesture_bank)

# The support libraries' own tests (tests/lib mirrors plugins/lib).
irl_add_test(mlp_tests SOURCES lib/mlp/levenberg_marquardt_test.cpp lib/mlp/fixed_order_test.cpp)
target_link_libraries(mlp_tests PRIVATE irl_mlp)

file(GLOB speech_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/speech/*_test.cpp)
irl_add_test(speech_tests SOURCES ${speech_test_sources})
target_link_libraries(speech_tests PRIVATE irl_speech)


# The gesture library's tests.
file(GLOB gesture_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/gesture/*_test.cpp)
irl_add_test(gesture_tests SOURCES ${gesture_test_sources})
# depth_test writes PNGs of its own kinds (8-bit, colour) with OpenCV, which the library no longer links.
target_link_libraries(gesture_tests PRIVATE irl_gesture opencv_imgcodecs $<TARGET_NAME_IF_EXISTS:irl_gesture_synth>)

file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
irl_add_test(cli_tests SOURCES ${cli_test_sources})
target_link_libraries(cli_tests PRIVATE ${IRL_YAML_CPP})
# The commands' tests that open what they wrote with OpenCV's video and image codecs, in
# an executable of their own: Debian's codecs bring over 200 libraries, 0.25 s of loading
# that every test process of the executable paid (cli_tests has some 150).
file(GLOB cli_media_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/media/*_test.cpp)
irl_add_test(cli_media_tests SOURCES ${cli_media_test_sources})
target_link_libraries(cli_media_tests PRIVATE opencv_videoio opencv_imgcodecs ${IRL_YAML_CPP})


# The fuzz targets' inputs replayed by ctest: the files that once crashed a target
# (fuzz/regressions/<target>/) and its seed corpus, each fed once to the target's
# LLVMFuzzerTestOneInput by a plain main, built with the normal compiler (tools/fuzz.sh
# fuzzes the same targets with clang's libFuzzer, ASan and UBSan).
function(irl_add_fuzz_replay name)
  add_executable(${name}_replay fuzz/${name}_fuzz.cpp fuzz/replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${ARGN})
  target_include_directories(${name}_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  # Not in a unity source: GCC then warns that the weak LLVMFuzzerInitialize's address
  # "will never be NULL" (-Waddress), which is what replay_main.cpp tests.
  set_target_properties(${name}_replay PROPERTIES UNITY_BUILD OFF)
  target_compile_options(${name}_replay PRIVATE -Og)  # as the tests' own code
  irl_set_warnings(${name}_replay)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${name})
  endif()
  add_test(NAME Fuzz.${name}.ReplaysRegressionsAndSeedCorpus COMMAND ${name}_replay ${inputs})
  set_tests_properties(Fuzz.${name}.ReplaysRegressionsAndSeedCorpus PROPERTIES TIMEOUT 120)
endfunction()
foreach(name experiment manifest prediction_cache)
  irl_add_fuzz_replay(${name} irl_host)
endforeach()
add_dependencies(experiment_replay irl_plugins)  # it validates against the built plugins
foreach(name depth skeleton gwr)
  irl_add_fuzz_replay(${name} irl_gesture)
endforeach()
irl_add_fuzz_replay(network irl_mlp)
irl_add_fuzz_replay(wav irl_speech)

# A test that is a script (tests/tools, tests/cli, tests/golden): its name, the seconds
# it may take, then its command.
function(irl_add_script_test name timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout})
endfunction()

irl_add_script_test(PlotTool.DrawsCurvesAndRefusesBadInput 120
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/plot_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

# The Python tools' statistics (tools/irl_stats.py) against irl's on the same runs.
irl_add_script_test(Statistics.PythonToolsGiveTheIntervalsIrlWrites 120
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/stats_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

irl_add_script_test(PlotTool.ReturnsReaderNamesFaultsAndSmoothingMatchesTheLoop 60
                    /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/plot_returns_test.py ${PROJECT_SOURCE_DIR})

irl_add_script_test(NpyReturns.NumpyReadsTheRunAndMergePlotReportAgree 120
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/npy_returns_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

irl_add_script_test(DrawingLibrary.MissingIsNamedAndLiveHelpStillAnswers 60
                    ${CMAKE_CURRENT_SOURCE_DIR}/cli/drawing_library_missing_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

# core/src's rooms: no include loops, no include that points up (core/src/README.md).
irl_add_script_test(IncludeGraph.NoLoopsAndNoArrowsBackUp 60
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/include_graph_test.sh ${PROJECT_SOURCE_DIR})

irl_add_script_test(Tools.EveryToolAnswersHelpBeforeABuild 120
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/tools_help_test.sh ${PROJECT_SOURCE_DIR})

irl_add_script_test(SetupScripts.AnswerHelpRefuseUnknownOptionsAndSplitThePackages 30
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/setup_scripts_test.sh ${PROJECT_SOURCE_DIR})

irl_add_script_test(StartupBench.PrintsItsFiguresAndRefusesBadInput 120
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/startup_bench_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

irl_add_script_test(ReportTool.TablesFiguresAndRefusesBadInput 180
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/report_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

# Where the paper's findings hold (docs/claims_map.md), on a tiny grid.
irl_add_script_test(ClaimsMap.TinyGridGivesHeatmapsTablesAndTheReadmeBlock 300
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/claims_map_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

irl_add_script_test(Paper.ReducedPaperYamlRunsEndToEndWithReportAndFigures 600
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/paper_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
# The suite's longest test: started first on a fresh clone (COST), and never beside a
# browser test (the chromium lock: tests/live/CMakeLists.txt).
set_tests_properties(Paper.ReducedPaperYamlRunsEndToEndWithReportAndFigures PROPERTIES
                     COST 60 RESOURCE_LOCK chromium)

irl_add_script_test(Sweep.KilledWithSigkillAndResumedEqualsAnUninterruptedRun 180
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/resume_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

# Numbers that must not drift between machines (tests/golden/expected.txt).
irl_add_script_test(Golden.SameNumbersAsCommitted 300
                    ${PROJECT_SOURCE_DIR}/tests/golden/golden_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

# Installs the built tree into a temporary prefix and builds examples/plugin_template
# against it (installs only: run after the build).
irl_add_script_test(Install.PluginTemplateBuildsAgainstThePackageAndRuns 300
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})

irl_add_script_test(Completion.OffersCommandsOptionsAndExperimentFiles 120
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/completion_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})

# Packs the built tree with cpack -G DEB and runs the host unpacked from it.
irl_add_script_test(Package.DebianPackageDeclaresItsDependenciesAndRuns 300
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/deb_test.sh ${PROJECT_BINARY_DIR})

# tools/make_speech_bank --out: refuses an unrelated folder, replaces its own bank whole.
irl_add_script_test(SpeechBank.RefusesAnUnrelatedFolderAndReplacesItsOwnBankWhole 60
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/speech_bank_test.sh ${PROJECT_SOURCE_DIR})

# Starts a real single-node Slurm (root, slurm-wlm and munge from tools/install-deps.sh).
irl_add_script_test(Slurm.JobArrayMergedEqualsALocalRun 300
                    ${CMAKE_CURRENT_SOURCE_DIR}/tools/slurm_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
# Not RUN_SERIAL: it mostly waits on Slurm's scheduler (1.1 core-seconds in 18 s), so it
# runs beside other tests; COST starts it early on a fresh clone, not last.
set_tests_properties(Slurm.JobArrayMergedEqualsALocalRun PROPERTIES COST 40 SKIP_RETURN_CODE 77)

irl_isolate_tests()

add_subdirectory(live)

# Benchmarks (not tests): Google Benchmark executables, run by hand, built by
# `cmake --build --preset release --target benchmarks` (and by the asan preset, so that
# CI compiles them), not by the test command.
add_custom_target(benchmarks)
find_package(benchmark QUIET)
if(benchmark_FOUND)
  function(irl_add_bench name source)
    add_executable(${name} EXCLUDE_FROM_ALL ${source})
    add_dependencies(benchmarks ${name})
    target_link_libraries(${name} PRIVATE irl_test_support ${ARGN} benchmark::benchmark)
    add_dependencies(${name} irl_plugins)
    irl_set_warnings(${name})
  endfunction()
  irl_add_bench(gesture_bench bench/gesture_bench.cpp irl_gesture_synth)
  irl_add_bench(affordance_bench bench/affordance_bench.cpp irl_mlp)
endif()
