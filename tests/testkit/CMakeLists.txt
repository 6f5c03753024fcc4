# The SDK's plugin face (geometry, WorldView, Actions, Params) and the testkit itself.
add_executable(plugin_sdk_test geometry_test.cpp world_view_test.cpp actions_test.cpp params_test.cpp scenario_test.cpp)
target_link_libraries(plugin_sdk_test PRIVATE fullback_testkit fullback_warnings GTest::gtest_main)
gtest_discover_tests(plugin_sdk_test)
