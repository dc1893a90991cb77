# libFuzzer targets, one per reader of outside input (tools/fuzz.sh builds, replays and
# runs them). Configure with the fuzz preset: clang, and every project library built
# with coverage (-fsanitize=fuzzer-no-link), ASan and UBSan (IRL_SANITIZE).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "IRL_FUZZ needs clang's libFuzzer: cmake --preset fuzz")
endif()

# The readers alone, from the plugins' support libraries (plugins/lib): the fuzz build
# need not compile (with ASan, on two cores) the depth tracker, the decoder or the GWR
# recogniser.
set(src ${PROJECT_SOURCE_DIR}/plugins/lib)
add_library(irl_fuzz_readers STATIC
  ${src}/speech/wav.cpp
  ${src}/gesture/skeleton.cpp ${src}/gesture/depth.cpp ${src}/gesture/depth_png.cpp ${src}/gesture/gwr.cpp
  ${src}/gesture/gwr_file.cpp
  ${src}/mlp/mlp.cpp ${src}/mlp/network_file.cpp)
target_include_directories(irl_fuzz_readers PUBLIC ${src}/speech ${src}/gesture ${src}/mlp)
find_package(PNG REQUIRED)
target_link_libraries(irl_fuzz_readers PUBLIC irl_host Eigen3::Eigen fmt::fmt opencv_core
                                              PNG::PNG ${IRL_YAML_CPP})
irl_set_warnings(irl_fuzz_readers)

add_custom_target(irl_fuzz)

# irl_add_fuzzer(NAME): bin/NAME_fuzz from NAME_fuzz.cpp.
function(irl_add_fuzzer name)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE irl_fuzz_readers)
  target_include_directories(${name}_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  irl_set_warnings(${name}_fuzz)
  target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined
                                              -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(irl_fuzz ${name}_fuzz)
endfunction()

# The experiment target validates against the plugins of IRL_FUZZ_PLUGIN_DIR
# (tools/fuzz.sh: the release build's), else against this build's (irl_plugins).
foreach(name experiment wav skeleton depth manifest network gwr prediction_cache)
  irl_add_fuzzer(${name})
endforeach()
