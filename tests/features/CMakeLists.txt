# sdk/features: schema, extractor (hand-computed scenes), the ten sortings, labels; the dataset
# writer and reader (core/dataset); zero allocations per extracted row.
add_executable(features_test schema_test.cpp extractor_test.cpp sorting_test.cpp)
target_link_libraries(features_test PRIVATE fullback_sdk fullback_testkit fullback_warnings GTest::gtest_main)
gtest_discover_tests(features_test)

add_executable(features_alloc_test features_alloc_test.cpp)
target_link_libraries(features_alloc_test PRIVATE fullback_dataset fullback_sdk fullback_testkit fullback_test_counting_new fullback_warnings
                      GTest::gtest_main)
gtest_discover_tests(features_alloc_test)

add_executable(dataset_test dataset_test.cpp)
target_link_libraries(dataset_test PRIVATE fullback_dataset fullback_testkit fullback_warnings GTest::gtest_main)
gtest_discover_tests(dataset_test)

# C++ and Python agree: the dump tool writes random scenes, their C++ sort orders and a
# dataset written by DatasetWriter; train/fullback_data's tests compare (Debian's python3).
add_executable(features_dump features_dump.cpp)
target_link_libraries(features_dump PRIVATE fullback_dataset fullback_testkit fullback_warnings)
add_test(NAME fullback_data_python
         COMMAND sh -c "'$<TARGET_FILE:features_dump>' '${CMAKE_CURRENT_BINARY_DIR}/dump' 10000 7 && FULLBACK_FEATURES_DUMP='${CMAKE_CURRENT_BINARY_DIR}/dump' FULLBACK_DATASET_BIN='$<TARGET_FILE:fullback-dataset>' /usr/bin/python3 -m unittest discover -s '${PROJECT_SOURCE_DIR}/train/fullback_data/tests' -t '${PROJECT_SOURCE_DIR}/train' -v")
set_tests_properties(fullback_data_python PROPERTIES LABELS python)
add_dependencies(features_dump fullback-dataset)  # the Python test also runs its info and export-csv
