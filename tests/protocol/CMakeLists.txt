add_executable(protocol_test
  tokenizer_test.cpp
  decoder_transcript_test.cpp
  decoder_values_test.cpp
  decoder_edge_test.cpp
  encoder_test.cpp
  landmarks_test.cpp
  team_message_test.cpp
  param_table_test.cpp
  param_docs_test.cpp
)
target_link_libraries(protocol_test PRIVATE fullback_protocol fullback_param_wire fullback_warnings GTest::gtest_main)
target_compile_definitions(protocol_test PRIVATE FULLBACK_TEST_DATA_DIR="${FULLBACK_TEST_DATA_DIR}"
  FULLBACK_PROTOCOL_MD="${PROJECT_SOURCE_DIR}/docs/protocol.md")
gtest_discover_tests(protocol_test)

# Separate binary: it links the counting global operator new (tests/common).
add_executable(protocol_alloc_test alloc_test.cpp)
target_link_libraries(protocol_alloc_test PRIVATE fullback_protocol fullback_test_counting_new fullback_warnings GTest::gtest)
target_compile_definitions(protocol_alloc_test PRIVATE FULLBACK_TEST_DATA_DIR="${FULLBACK_TEST_DATA_DIR}")
gtest_discover_tests(protocol_alloc_test)
