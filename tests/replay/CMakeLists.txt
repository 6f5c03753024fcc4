add_executable(replay_test frame_log_test.cpp belief_log_test.cpp replay_page_test.cpp)
target_link_libraries(replay_test PRIVATE fullback_replay fullback_world fullback_warnings GTest::gtest_main)
target_compile_definitions(replay_test PRIVATE FULLBACK_REPLAY_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/replay"
                           FULLBACK_MATCH_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/match")
gtest_discover_tests(replay_test)

# Renders replays in headless Chromium (Debian's chromium; skipped when it is missing).
add_executable(replay_browser_test browser_test.cpp png_image.cpp)
target_link_libraries(replay_browser_test PRIVATE fullback_replay fullback_warnings GTest::gtest_main)
target_compile_definitions(replay_browser_test PRIVATE FULLBACK_REPLAY_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/replay")
gtest_discover_tests(replay_browser_test PROPERTIES LABELS browser TIMEOUT 180)
