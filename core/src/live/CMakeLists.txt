# The live session (irl live, docs/live.md): the web server at the host's edge and
# the session that runs one agent in real time.
find_package(nlohmann_json 3 REQUIRED)

# The HTTP and WebSocket server (Boost.Beast, header-only in Boost 1.74).
add_library(irl_live_server STATIC web_server.cpp)
target_include_directories(irl_live_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(irl_live_server PUBLIC Boost::boost Threads::Threads)
set_target_properties(irl_live_server PROPERTIES POSITION_INDEPENDENT_CODE ON)
irl_set_warnings(irl_live_server)
