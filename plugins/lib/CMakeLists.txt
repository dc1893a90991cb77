# Not plugins: the code several plugins share, each folder one library made with
# irl_add_plugin_library() (cmake/IrlPlugin.cmake), its folder its include directory.
add_subdirectory(grid_world)
add_subdirectory(mlp)
add_subdirectory(gesture)
add_subdirectory(speech)
