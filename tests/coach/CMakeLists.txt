# Online coach: type profiles, the assignment policy, the server's substitution limits, the
# coach's message handling, its [coach] configuration and options, and a loopback run against
# the built-in simulator.
add_executable(coach_test
  type_profile_test.cpp
  type_choice_test.cpp
  substitution_ledger_test.cpp
  online_coach_test.cpp
  coach_config_test.cpp
)
target_link_libraries(coach_test PRIVATE fullback_coach fullback_warnings GTest::gtest_main)
target_compile_definitions(coach_test PRIVATE FULLBACK_COACH_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/coach")
gtest_discover_tests(coach_test DISCOVERY_TIMEOUT 30)

# The player's world model and (change_player_type ...).
add_executable(coach_world_test world_type_test.cpp)
target_link_libraries(coach_world_test PRIVATE fullback_world fullback_protocol fullback_warnings GTest::gtest_main)
gtest_discover_tests(coach_world_test DISCOVERY_TIMEOUT 30)

# Runs the fullback-coach binary against the simulator's server in this process.
add_executable(coach_loopback_test coach_loopback_test.cpp)
target_link_libraries(coach_loopback_test PRIVATE fullback_coach fullback_sim_server fullback_world fullback_warnings GTest::gtest_main)
target_compile_definitions(coach_loopback_test PRIVATE FULLBACK_COACH_BIN="$<TARGET_FILE:fullback-coach>")
add_dependencies(coach_loopback_test fullback-coach)
gtest_discover_tests(coach_loopback_test DISCOVERY_TIMEOUT 30)
