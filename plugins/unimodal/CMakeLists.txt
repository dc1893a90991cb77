irl_add_plugin(unimodal SOURCES unimodal.cpp)
