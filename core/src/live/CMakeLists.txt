# The live session (irl live, docs/live.md): the web server at the host's edge and
# the session that runs one agent in real time.
find_package(nlohmann_json 3 REQUIRED)

# The HTTP and WebSocket server (Boost.Beast, header-only in Boost 1.74).
# HTTPS for a page reached from another machine (tls_certificate.h): Debian's OpenSSL.
find_package(OpenSSL 3 REQUIRED)
add_library(irl_live_server STATIC web_server.cpp tls_certificate.cpp)
target_include_directories(irl_live_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(irl_live_server PUBLIC Boost::boost Threads::Threads OpenSSL::SSL OpenSSL::Crypto)
# UNITY_BUILD OFF: two files, and inside a unity source GCC reports its Impl's fields of
# anonymous-namespace types (-Wsubobject-linkage).
set_target_properties(irl_live_server PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD OFF)
irl_set_warnings(irl_live_server)
# The server at -O1 in every optimised build: Beast's composed operations, instantiated
# for plain and TLS streams, made web_server.cpp the build's slowest file (94 s at -O3,
# 70 s at -O1 on one idle core); the server moves a few frames a second, not the agent's
# steps.
set_source_files_properties(web_server.cpp PROPERTIES COMPILE_OPTIONS $<$<NOT:$<CONFIG:Debug>>:-O1>)

# The depth camera (depth_camera.h) through OpenNI2, when pkg-config finds Debian's
# libopenni2-dev (tools/install-deps.sh installs it); without it irl says so when asked
# for a depth camera. IRL_WITH_OPENNI2=OFF builds without it on purpose.
option(IRL_WITH_OPENNI2 "irl live's depth camera through OpenNI2, if found" ON)
set(irl_depth_camera no_openni_camera.cpp)
if(IRL_WITH_OPENNI2)
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(OPENNI2 IMPORTED_TARGET libopenni2)
  endif()
  if(OPENNI2_FOUND)
    set(irl_depth_camera openni_camera.cpp)
  else()
    message(STATUS "OpenNI2 (libopenni2-dev) not found: irl live has no depth camera")
  endif()
endif()

# The session: the live delivery, the page's messages, the log, the session's bank,
# the agent's real-time run and the stop on a signal. Linked into the irl executable and
# the tests.
add_library(irl_live STATIC
  depth_camera.cpp
  ${irl_depth_camera}
  live_delivery.cpp
  live_gestures.cpp
  live_session.cpp
  live_session_gestures.cpp
  live_session_page.cpp
  live_session_speech.cpp
  live_session_enrol.cpp
  page_message.cpp
  session_bank.cpp
  session_log.cpp
  signal_watch.cpp)
target_include_directories(irl_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Nothing of a modality: the camera's gestures are the recogniser's stream's
# (irl/stream.h). OpenCV's core for the depth camera's images.
find_package(OpenCV REQUIRED core)
target_link_libraries(irl_live PUBLIC irl_host nlohmann_json::nlohmann_json opencv_core)
if(OPENNI2_FOUND)
  target_link_libraries(irl_live PRIVATE PkgConfig::OPENNI2)
  # OpenNI2's headers define TRUE and FALSE: kept out of the unity sources of the others.
  set_source_files_properties(openni_camera.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  # What the tests ask to know whether the Dummy device can be opened.
  target_compile_definitions(irl_live INTERFACE IRL_HAVE_OPENNI2)
endif()
set_property(GLOBAL PROPERTY IRL_HAVE_OPENNI2 "${OPENNI2_FOUND}")
irl_set_warnings(irl_live)
