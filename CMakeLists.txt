cmake_minimum_required(VERSION 3.25)
project(irl VERSION 0.1.0 DESCRIPTION "Interactive RL with multi-modal feedback and contextual affordances" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The same numbers on every machine: never fuse a multiply and an add into one rounding
# (a build for a CPU with FMA instructions would otherwise; core/include/irl/portable_math.h).
add_compile_options(-ffp-contract=off)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IRL_WERROR "Treat compiler warnings as errors" OFF)
option(IRL_BUILD_TESTS "Build the test suite" ON)
set(IRL_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(IRL_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; the fuzz preset)" OFF)

find_package(yaml-cpp REQUIRED)
# yaml-cpp 0.8 (Debian 13) names its target yaml-cpp::yaml-cpp and deprecates the plain
# yaml-cpp, the only name of 0.7 (Debian 12): the project links whichever it has.
if(TARGET yaml-cpp::yaml-cpp)
  set(IRL_YAML_CPP yaml-cpp::yaml-cpp)
else()
  set(IRL_YAML_CPP yaml-cpp)
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED core imgproc imgcodecs videoio)
# Boost's own CMake package (1.74 on Debian 12, 1.83 on Debian 13), not CMake's FindBoost
# module, which CMake 3.30 and later deprecate.
if(POLICY CMP0167)
  cmake_policy(SET CMP0167 NEW)
endif()
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(IRL_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/irl/plugins)

include(GNUInstallDirs)
include(cmake/IrlWarnings.cmake)
include(cmake/IrlPlugin.cmake)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(tools/gesture_bank)
include(cmake/IrlInstall.cmake)
include(cmake/IrlPackage.cmake)

if(IRL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(IRL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
