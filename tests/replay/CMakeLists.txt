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

# The tool end to end: a page from a log (and beliefs), a clear error for what is not a log.
add_test(NAME replay_tool_writes_page
  COMMAND fullback-replay ${FULLBACK_TEST_DATA_DIR}/replay/match.rcg --beliefs ${FULLBACK_TEST_DATA_DIR}/replay/beliefs
          -o ${CMAKE_CURRENT_BINARY_DIR}/replay_tool.html)
set_tests_properties(replay_tool_writes_page PROPERTIES
  PASS_REGULAR_EXPRESSION "Replay: .*replay_tool.html \\(31 frames, cycles 70\\.\\.100, 2 belief logs")
add_test(NAME replay_tool_rejects_a_non_log
  COMMAND fullback-replay ${FULLBACK_TEST_DATA_DIR}/replay/README.md -o ${CMAKE_CURRENT_BINARY_DIR}/not_a_log.html)
set_tests_properties(replay_tool_rejects_a_non_log PROPERTIES PASS_REGULAR_EXPRESSION "README.md: not a text game log")
