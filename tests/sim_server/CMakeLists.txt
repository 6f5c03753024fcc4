find_package(ZLIB REQUIRED)  # the compression test decodes server datagrams
add_executable(sim_server_test
  command_parser_test.cpp
  datagram_batch_test.cpp
  game_log_test.cpp
  init_parser_test.cpp
  param_messages_test.cpp
  see_replay_test.cpp
  sensors_test.cpp
  server_loopback_test.cpp
)
target_link_libraries(sim_server_test PRIVATE fullback_sim_server fullback_warnings GTest::gtest_main ZLIB::ZLIB)
target_compile_definitions(sim_server_test PRIVATE
  FULLBACK_SIM_SERVER_DATA_DIR="${FULLBACK_TEST_DATA_DIR}/sim_server")
gtest_discover_tests(sim_server_test DISCOVERY_TIMEOUT 30)

# Links the counting global operator new (tests/common), so it is its own executable.
add_executable(sim_server_alloc_test alloc_test.cpp)
target_link_libraries(sim_server_alloc_test PRIVATE fullback_sim_server fullback_test_counting_new fullback_warnings GTest::gtest_main)
if(NOT FULLBACK_SANITIZE)
  gtest_discover_tests(sim_server_alloc_test DISCOVERY_TIMEOUT 30)
endif()
