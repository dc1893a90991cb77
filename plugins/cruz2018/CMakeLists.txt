irl_add_plugin(cruz2018 SOURCES cruz2018.cpp)
