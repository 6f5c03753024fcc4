# Online coach: type profiles, the assignment policy, the server's substitution limits, the
# coach's message handling, its [coach] configuration and options, and a loopback run against
# the built-in simulator.
add_executable(coach_test
  type_profile_test.cpp
  type_choice_test.cpp
)
target_link_libraries(coach_test PRIVATE fullback_coach fullback_warnings GTest::gtest_main)
target_compile_definitions(coach_test PRIVATE FULLBACK_COACH_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/coach")
gtest_discover_tests(coach_test DISCOVERY_TIMEOUT 30)
