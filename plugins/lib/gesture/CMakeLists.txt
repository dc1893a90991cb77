# What the gesture recogniser, the synthetic trainer and the live session share (the
# skeleton and depth formats and their readers, the depth hand tracker, the motion
# features, the Growing When Required networks). One idea per file; the glob keeps
# this list from being a place where every change collides.
file(GLOB gesture_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Depth frames' PNGs through libpng, not OpenCV's imgcodecs (depth_png.h says why).
find_package(OpenCV REQUIRED core imgproc)
find_package(PNG REQUIRED)
irl_add_plugin_library(gesture SOURCES ${gesture_sources}
                       LIBRARIES Eigen3::Eigen fmt::fmt opencv_core opencv_imgproc PNG::PNG
                                 ${IRL_YAML_CPP})
