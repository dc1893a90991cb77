# The live session: the web server in C++ (web_server_test.cpp) and the page in a
# real headless Chromium (the Live* tests, node scripts driving Debian's chromium
# through puppeteer-core from web/node_modules).
irl_add_test(live_server_tests SOURCES web_server_test.cpp web_client.cpp tls_certificate_test.cpp)
target_link_libraries(live_server_tests PRIVATE irl_live_server)

# The session itself: the fusion step, the page's messages, the log, the bank and the
# stop on a signal.
irl_add_test(live_session_tests SOURCES live_session_test.cpp signal_watch_test.cpp)
target_link_libraries(live_session_tests PRIVATE irl_live)

add_test(NAME Live.KilledAndResumedLearnsAsAnUninterruptedRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
set_tests_properties(Live.KilledAndResumedLearnsAsAnUninterruptedRun PROPERTIES TIMEOUT 180
                     RESOURCE_LOCK chromium COST 20)

# The page in a real browser: node scripts (tests/live/*.mjs, helper.mjs shared) start
# `irl live --port 0`, drive Debian's headless chromium through puppeteer-core from
# web/node_modules (tools/install-deps.sh runs npm ci there) and kill both at the end.
# One chromium at a time (RESOURCE_LOCK); each script's watchdog stops it before
# TIMEOUT. Screenshots go to $IRL_LIVE_SCREENSHOTS if set.
# Browser tests in release builds only: under the sanitizers the host is several times
# slower and the C++ tests above already run the server and the session.
if(NOT IRL_SANITIZE)
  # The tests start irl live in the build folder; its affordance network is trained
  # once, here, into the build folder's cache/ (a busy machine takes tens of seconds).
  add_test(NAME Live.Setup.AffordanceNetwork
           COMMAND $<TARGET_FILE:irl> affordance train ${PROJECT_SOURCE_DIR}/experiments/live.yaml
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(Live.Setup.AffordanceNetwork PROPERTIES TIMEOUT 300 FIXTURES_SETUP live_network)
  # irl live --bind: localhost, IPv6 bare and in brackets; the printed URL answers. In
  # the build folder, whose affordance network the set-up trained.
  add_test(NAME Live.BindTakesLocalhostAndIPv6
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bind_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(Live.BindTakesLocalhostAndIPv6 PROPERTIES TIMEOUT 60 FIXTURES_REQUIRED live_network)
  add_test(NAME Live.Keyboard COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/keyboard.mjs $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
  add_test(NAME Live.KeyboardOnCliffWalking COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/keyboard.mjs $<TARGET_FILE:irl>
                                               ${PROJECT_SOURCE_DIR} experiments/live_cliff.yaml)
  add_test(NAME Live.Speech COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/speech.mjs $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
  add_test(NAME Live.Refusals COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/refusals.mjs $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
  add_test(NAME Live.TwoPages COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/twopages.mjs $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
  add_test(NAME Live.Enrolment COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/enrol.mjs $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
  add_test(NAME Live.OtherLocalPagesAreRefused
           COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/origin.mjs $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
  add_test(NAME Live.Frames COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/frames.mjs $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
  # The accessibility audit (axe-core, Lighthouse's engine) and the keyboard's reach.
  add_test(NAME Live.Accessibility COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/accessibility.mjs $<TARGET_FILE:irl>
                                           ${PROJECT_SOURCE_DIR} $<TARGET_FILE:irl_make_gesture_bank>)
  # HTTPS on the machine's own non-loopback address (skipped, 77, where it has none).
  add_test(NAME Live.HttpsOverTheNetwork COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/https.mjs $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR})
  add_test(NAME Live.Gestures COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/gestures.mjs $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR}
                                         $<TARGET_FILE:irl_make_gesture_bank>)
  # Live.Gestures alone (RUN_SERIAL): MediaPipe on software WebGL takes 1.4 of the 2
  # cores by itself.
  set_tests_properties(Live.Gestures PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE RESOURCE_LOCK chromium FIXTURES_REQUIRED live_network)
  # The others one at a time (the chromium lock) beside the suite's short tests, never
  # beside its CPU-heavy ones, which take the same lock (the depth bank's, the resume
  # tests, the reduced paper run; Slurm's runs alone): beside those headless Chromium's
  # renderer was starved for over 30 s in fresh-clone CI runs (puppeteer's
  # "Runtime.callFunctionOn timed out" while Live.Keyboard waited for the ask prompt).
  # COST: on a fresh clone, with no measured times yet, ctest starts the tests of
  # highest cost first, so the browser tests start early, while short tests remain to
  # fill the other core (after a run, ctest's measured times take over).
  set_tests_properties(Live.HttpsOverTheNetwork PROPERTIES SKIP_RETURN_CODE 77)
  set_tests_properties(Live.Keyboard Live.KeyboardOnCliffWalking Live.Speech Live.Refusals Live.TwoPages Live.Frames
                       Live.OtherLocalPagesAreRefused Live.HttpsOverTheNetwork Live.Accessibility Live.Enrolment
                       PROPERTIES TIMEOUT 90 RESOURCE_LOCK chromium COST 10 FIXTURES_REQUIRED live_network)
endif()

# The camera modality: skeleton frames, the segmenter, bank recordings played as the camera.
irl_add_test(live_gesture_tests SOURCES live_gestures_test.cpp)
target_link_libraries(live_gesture_tests PRIVATE irl_live irl_gesture irl_gesture_synth)
target_compile_definitions(live_gesture_tests PRIVATE IRL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The depth camera: depth recordings through the streaming tracker, OpenNI2's Dummy device.
irl_add_test(live_depth_tests SOURCES live_depth_test.cpp LOCK chromium)  # CPU-heavy: never beside a browser
target_link_libraries(live_depth_tests PRIVATE irl_live irl_gesture irl_gesture_synth)
target_compile_definitions(live_depth_tests PRIVATE IRL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
get_property(have_openni2 GLOBAL PROPERTY IRL_HAVE_OPENNI2)
if(have_openni2)
  add_test(NAME Live.DepthCameraDummyDeviceStopsCleanly
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/depth_camera_test.sh $<TARGET_FILE:irl> ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:irl_make_gesture_bank>)
  # In the build folder, with the Live tests' affordance network (no training here), and
  # never beside a browser test: a loaded machine starves headless Chromium.
  set_tests_properties(Live.DepthCameraDummyDeviceStopsCleanly PROPERTIES TIMEOUT 300
                       WORKING_DIRECTORY ${CMAKE_BINARY_DIR} RESOURCE_LOCK chromium)
  if(NOT IRL_SANITIZE)
    set_tests_properties(Live.DepthCameraDummyDeviceStopsCleanly PROPERTIES FIXTURES_REQUIRED live_network)
  endif()
endif()
add_test(NAME Live.PoseSkeletonMapping
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/pose_skeleton_test.mjs ${PROJECT_SOURCE_DIR}/web/pose_skeleton.js)

irl_isolate_tests()
