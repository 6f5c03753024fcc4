# sdk/features: schema, extractor (hand-computed scenes), the ten sortings, labels; the dataset
# writer and reader (core/dataset); zero allocations per extracted row.
add_executable(features_test schema_test.cpp extractor_test.cpp sorting_test.cpp)
target_link_libraries(features_test PRIVATE fullback_sdk fullback_testkit fullback_warnings GTest::gtest_main)
gtest_discover_tests(features_test)

add_executable(features_alloc_test features_alloc_test.cpp)
target_link_libraries(features_alloc_test PRIVATE fullback_sdk fullback_testkit fullback_test_counting_new fullback_warnings
                      GTest::gtest_main)
gtest_discover_tests(features_alloc_test)

add_executable(dataset_test dataset_test.cpp)
target_link_libraries(dataset_test PRIVATE fullback_dataset fullback_testkit fullback_warnings GTest::gtest_main)
gtest_discover_tests(dataset_test)
