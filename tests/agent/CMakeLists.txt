add_executable(agent_test
  command_legalizer_test.cpp
  command_tracker_test.cpp
  debug_log_test.cpp
  decision_timing_test.cpp
  latency_histogram_test.cpp
  loopback_test.cpp
  player_options_test.cpp
  run_summary_test.cpp
)
target_compile_definitions(agent_test PRIVATE FULLBACK_AGENT_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/agent")
target_link_libraries(agent_test PRIVATE fullback_agent fullback_warnings GTest::gtest_main)
gtest_discover_tests(agent_test DISCOVERY_TIMEOUT 30)

# Links the counting global operator new (tests/common): its own binary, so that the counting
# never touches other tests (and sanitizers keep their allocator there).
if(NOT FULLBACK_SANITIZE)
  add_executable(agent_alloc_test allocation_test.cpp)
  target_compile_definitions(agent_alloc_test PRIVATE FULLBACK_AGENT_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/agent")
  target_link_libraries(agent_alloc_test PRIVATE fullback_agent fullback_test_counting_new fullback_warnings GTest::gtest_main)
  gtest_discover_tests(agent_alloc_test DISCOVERY_TIMEOUT 30)
endif()
