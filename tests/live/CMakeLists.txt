# The live session: the web server in C++ (web_server_test.cpp) and the page in a
# real headless Chromium (the Live* tests, node scripts driving Debian's chromium
# through puppeteer-core from web/node_modules).
irl_add_test(live_server_tests SOURCES web_server_test.cpp)
target_link_libraries(live_server_tests PRIVATE irl_live_server)
