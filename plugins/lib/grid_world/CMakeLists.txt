# The grid world the textbook environments share, and its view (drawn with OpenCV's
# imgproc).
find_package(OpenCV REQUIRED core imgproc)
irl_add_plugin_library(grid_world SOURCES grid_world.cpp grid_view.cpp
                       LIBRARIES opencv_core opencv_imgproc)
