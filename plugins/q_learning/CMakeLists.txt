irl_add_plugin(q_learning SOURCES q_learning.cpp)
