irl_add_plugin(cleaning_table SOURCES cleaning_table.cpp)
