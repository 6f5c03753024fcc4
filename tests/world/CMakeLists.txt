add_executable(world_test
  distance_interval_test.cpp
  self_localizer_test.cpp
  self_motion_test.cpp
  world_model_test.cpp
  fullstate_world_model_test.cpp
  accuracy_test.cpp
  replay_test.cpp
)
target_link_libraries(world_test PRIVATE fullback_world fullback_wm_replay fullback_warnings GTest::gtest_main)
target_compile_definitions(world_test PRIVATE FULLBACK_WORLD_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/world")
gtest_discover_tests(world_test)

# Separate binary: it replaces the global operator new to count allocations.
add_executable(world_alloc_test alloc_test.cpp)
target_link_libraries(world_alloc_test PRIVATE fullback_world fullback_wm_replay fullback_warnings GTest::gtest)
target_compile_definitions(world_alloc_test PRIVATE FULLBACK_WORLD_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/world")
gtest_discover_tests(world_alloc_test)
