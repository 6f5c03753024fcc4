add_executable(skills_test
  physics_test.cpp
  go_to_point_test.cpp
  smart_kick_test.cpp
  self_intercept_test.cpp
  intercept_table_test.cpp
  ball_skills_test.cpp
  recorded_physics_test.cpp
  actions_bridge_test.cpp
)
target_compile_definitions(skills_test PRIVATE FULLBACK_SKILLS_DATA="${FULLBACK_TEST_DATA_DIR}/skills")
target_link_libraries(skills_test PRIVATE fullback_sdk fullback_warnings GTest::gtest_main)
gtest_discover_tests(skills_test)

# Separate binary: it links the counting global operator new (tests/common).
add_executable(skills_alloc_test alloc_test.cpp)
target_link_libraries(skills_alloc_test PRIVATE fullback_sdk fullback_test_counting_new fullback_warnings GTest::gtest_main)
gtest_discover_tests(skills_alloc_test)
