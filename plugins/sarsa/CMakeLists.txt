irl_add_plugin(sarsa SOURCES sarsa.cpp)
