# The live session: the web server in C++ (web_server_test.cpp) and the page in a
# real headless Chromium (the Live* tests, node scripts driving Debian's chromium
# through puppeteer-core from web/node_modules).
irl_add_test(live_server_tests SOURCES web_server_test.cpp)
target_link_libraries(live_server_tests PRIVATE irl_live_server)

# The session itself: the fusion step, the page's messages, the log and the bank.
irl_add_test(live_session_tests SOURCES live_session_test.cpp)
target_link_libraries(live_session_tests PRIVATE irl_live)

add_test(NAME Live.KilledAndResumedLearnsAsAnUninterruptedRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
set_tests_properties(Live.KilledAndResumedLearnsAsAnUninterruptedRun PROPERTIES TIMEOUT 180)
