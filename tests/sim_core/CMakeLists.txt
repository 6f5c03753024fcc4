add_library(fullback_sim_core_testutil STATIC json_reader.cpp sexp.cpp fixture_replay.cpp scripted_match.cpp)
target_include_directories(fullback_sim_core_testutil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fullback_sim_core_testutil PUBLIC fullback_sim_core fullback_param_wire PRIVATE fullback_warnings)

add_executable(sim_core_test
  fixture_replay_test.cpp
  referee_test.cpp
  determinism_test.cpp
  kick_prediction_test.cpp
  player_commands_test.cpp
  player_types_test.cpp
  full_match_test.cpp
  penalty_test.cpp
)
target_compile_definitions(sim_core_test PRIVATE FULLBACK_SIM_TEST_DATA="${FULLBACK_TEST_DATA_DIR}")
target_link_libraries(sim_core_test PRIVATE fullback_sim_core_testutil fullback_warnings GTest::gtest_main)
gtest_discover_tests(sim_core_test)
