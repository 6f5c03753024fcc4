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

# fullback-plugin shows a weights file, and evaluates one on input rows (the training code's parity check).
add_test(NAME fullback_plugin_info_weights
  COMMAND fullback-plugin info ${FULLBACK_TEST_DATA_DIR}/dnn/receiver_6x16x13.v1.txt)
set_tests_properties(fullback_plugin_info_weights PROPERTIES PASS_REGULAR_EXPRESSION
  "format:     fullback-dnn 1\nschema:     none\nsorting:    none\nworld:      fullstate\ninputs:     6 \\(normalized\\)\nlayers:     2 \\(304 multiply-adds\\)\n  0: dense 6 -> 16 relu\n  1: dense 16 -> 13 linear\noutputs:    2 \\(13 values\\)\n  target_unum: softmax \\[0, 11\\) labels 1 2 3 4 5 6 7 8 9 10 11\n  target_pos: identity \\[11, 13\\) labels x y")
add_test(NAME fullback_plugin_eval_dnn
  COMMAND fullback-plugin eval-dnn ${FULLBACK_TEST_DATA_DIR}/dnn/cppdnn_simple_5x8x5x2.txt ${FULLBACK_TEST_DATA_DIR}/dnn/inputs_5.txt)
# CppDNN's first expected row: 0.807703861 0.192296139
set_tests_properties(fullback_plugin_eval_dnn PROPERTIES PASS_REGULAR_EXPRESSION "^0\\.80770[0-9]+ 0\\.19229[0-9]+\n")
add_test(NAME fullback_plugin_eval_dnn_bad_row
  COMMAND fullback-plugin eval-dnn ${FULLBACK_TEST_DATA_DIR}/dnn/cppdnn_simple_5x8x5x2.txt ${FULLBACK_TEST_DATA_DIR}/dnn/inputs_290.txt)
set_tests_properties(fullback_plugin_eval_dnn_bad_row PROPERTIES WILL_FAIL ON)
