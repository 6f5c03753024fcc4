add_executable(sdk_test types_test.cpp geom_test.cpp json_text_test.cpp)
target_link_libraries(sdk_test PRIVATE fullback_sdk fullback_warnings GTest::gtest_main)
gtest_discover_tests(sdk_test)
