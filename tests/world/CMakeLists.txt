add_executable(world_test
  distance_interval_test.cpp
  self_localizer_test.cpp
  self_motion_test.cpp
  world_model_test.cpp
  fullstate_world_model_test.cpp
  accuracy_test.cpp
  belief_recorder_test.cpp
  replay_test.cpp
  team_talk_test.cpp
)
target_link_libraries(world_test PRIVATE fullback_world fullback_wm_replay fullback_warnings GTest::gtest_main)
target_compile_definitions(world_test PRIVATE FULLBACK_WORLD_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/world")
gtest_discover_tests(world_test)

# Separate binary: it links the counting global operator new (tests/common).
add_executable(world_alloc_test alloc_test.cpp)
target_link_libraries(world_alloc_test PRIVATE fullback_world fullback_wm_replay fullback_test_counting_new fullback_warnings GTest::gtest)
target_compile_definitions(world_alloc_test PRIVATE FULLBACK_WORLD_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/world")
gtest_discover_tests(world_alloc_test)

# The accuracy tool end to end: replay + CSV, then summarise the CSV; a missing file must fail.
add_test(NAME wm_accuracy_tool_replay
  COMMAND fullback-wm-accuracy ${FULLBACK_TEST_DATA_DIR}/world/synch_fullstate_l10_t0-399.txt
          --csv ${CMAKE_CURRENT_BINARY_DIR}/wm_accuracy.csv --play-on)
set_tests_properties(wm_accuracy_tool_replay PROPERTIES PASS_REGULAR_EXPRESSION "self position \\(m\\) +all +[0-9]+")
add_test(NAME wm_accuracy_tool_summarize
  COMMAND fullback-wm-accuracy --summarize ${CMAKE_CURRENT_BINARY_DIR}/wm_accuracy.csv)
set_tests_properties(wm_accuracy_tool_summarize PROPERTIES DEPENDS wm_accuracy_tool_replay
  PASS_REGULAR_EXPRESSION "players seen now \\(m\\) +0-10")
add_test(NAME wm_accuracy_tool_missing_file COMMAND fullback-wm-accuracy /nonexistent/transcript.txt)
set_tests_properties(wm_accuracy_tool_missing_file PROPERTIES WILL_FAIL TRUE)
