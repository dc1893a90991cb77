# The contextual-affordance model: the perceptron of plugins/lib/mlp, trained on the
# environment's transitions.
irl_add_plugin(affordance_mlp SOURCES affordance_mlp.cpp LIBRARIES irl_mlp)
