# The live session (irl live, docs/live.md): the web server at the host's edge and
# the session that runs one agent in real time.
find_package(nlohmann_json 3 REQUIRED)

# The HTTP and WebSocket server (Boost.Beast, header-only in Boost 1.74).
add_library(irl_live_server STATIC web_server.cpp)
target_include_directories(irl_live_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(irl_live_server PUBLIC Boost::boost Threads::Threads)
# UNITY_BUILD OFF: one file, and inside a unity source GCC reports its Impl's fields of
# anonymous-namespace types (-Wsubobject-linkage).
set_target_properties(irl_live_server PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD OFF)
irl_set_warnings(irl_live_server)

# The session: the live delivery, the page's messages, the log, the session's bank and
# the agent's real-time run. Linked into the irl executable and the tests.
add_library(irl_live STATIC
  gesture_segmenter.cpp
  live_delivery.cpp
  live_gestures.cpp
  live_session.cpp
  live_session_gestures.cpp
  live_session_page.cpp
  page_message.cpp
  session_bank.cpp
  session_log.cpp)
target_include_directories(irl_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# irl_gesture for the skeleton format: the camera's gestures are saved as skeleton CSVs.
target_link_libraries(irl_live PUBLIC irl_host irl_gesture nlohmann_json::nlohmann_json)
irl_set_warnings(irl_live)
