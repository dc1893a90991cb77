# Not a plugin: the grid world the textbook environments share.
add_library(irl_grid_world STATIC grid_world.cpp)
target_include_directories(irl_grid_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(irl_grid_world PUBLIC irl_core)
set_target_properties(irl_grid_world PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
irl_set_warnings(irl_grid_world)
