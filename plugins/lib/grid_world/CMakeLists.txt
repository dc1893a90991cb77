# The grid world the textbook environments share.
irl_add_plugin_library(grid_world SOURCES grid_world.cpp)
