irl_add_plugin(speech_docks SOURCES speech_docks.cpp LIBRARIES irl_speech)
