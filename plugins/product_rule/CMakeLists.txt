irl_add_plugin(product_rule SOURCES product_rule.cpp)
