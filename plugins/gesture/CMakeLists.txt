# Not a plugin: what the gesture recogniser and the synthetic trainer share (the
# skeleton and depth formats and their readers, the depth hand tracker, the motion
# features, the Growing When Required networks). One idea per file; the glob keeps
# this list from being a place where every change collides.
file(GLOB gesture_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(OpenCV REQUIRED core imgproc imgcodecs)
add_library(irl_gesture STATIC ${gesture_sources})
set_target_properties(irl_gesture PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(irl_gesture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(irl_gesture PUBLIC irl_core Eigen3::Eigen fmt::fmt opencv_core opencv_imgproc
                                         opencv_imgcodecs yaml-cpp)
irl_set_warnings(irl_gesture)
