irl_add_plugin(oracle SOURCES oracle.cpp)
