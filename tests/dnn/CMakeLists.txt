# The network runtime (fixture nets made by CppDNN, both kernels, strict loading), its
# allocation-free inference, and the dnn predictor plugin on scenarios.
add_executable(dnn_runtime_test network_test.cpp fixture_test.cpp load_errors_test.cpp)
target_link_libraries(dnn_runtime_test PRIVATE fullback_dnn fullback_warnings GTest::gtest_main)
target_compile_definitions(dnn_runtime_test PRIVATE FULLBACK_DNN_DATA="${FULLBACK_TEST_DATA_DIR}/dnn")
gtest_discover_tests(dnn_runtime_test)

# Replaces operator new with a counting one: its own binary.
add_executable(dnn_alloc_test alloc_test.cpp)
target_link_libraries(dnn_alloc_test PRIVATE fullback_dnn fullback-predictor-dnn-objects Fullback::testkit
  fullback_test_counting_new fullback_warnings GTest::gtest_main)
target_compile_definitions(dnn_alloc_test PRIVATE FULLBACK_DNN_DATA="${FULLBACK_TEST_DATA_DIR}/dnn")
gtest_discover_tests(dnn_alloc_test)

fullback_add_plugin_test(dnn_predictor_test SOURCES dnn_predictor_test.cpp PLUGINS predictor/dnn LINK fullback_dnn)
target_compile_definitions(dnn_predictor_test PRIVATE FULLBACK_DNN_DATA="${FULLBACK_TEST_DATA_DIR}/dnn")
