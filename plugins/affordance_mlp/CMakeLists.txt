# The perceptron and its Levenberg-Marquardt trainer as a library of their own, so
# that the tests can exercise them directly; the plugin adds the affordance wiring.
add_library(irl_mlp STATIC mlp.cpp levenberg_marquardt.cpp network_file.cpp)
target_include_directories(irl_mlp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(irl_mlp PUBLIC irl_core Eigen3::Eigen fmt::fmt)
set_target_properties(irl_mlp PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                         VISIBILITY_INLINES_HIDDEN ON)
irl_set_warnings(irl_mlp)
irl_add_plugin(affordance_mlp SOURCES affordance_mlp.cpp LIBRARIES irl_mlp)
