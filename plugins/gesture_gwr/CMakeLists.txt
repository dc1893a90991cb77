irl_add_plugin(gesture_gwr SOURCES gesture_gwr.cpp LIBRARIES irl_gesture)
