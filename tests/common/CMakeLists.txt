# Helpers shared by test binaries of several modules.

# fullback_test_counting_new: replaces the global operator new/delete with counting versions.
# An OBJECT library, so the replacement is always linked in (a static library's member would
# only be pulled in for a symbol the test happens to use). Only for "allocates nothing" tests.
add_library(fullback_test_counting_new OBJECT counting_new.cpp)
target_include_directories(fullback_test_counting_new PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_test_counting_new PRIVATE fullback_warnings)

add_executable(counting_new_test counting_new_test.cpp)
target_link_libraries(counting_new_test PRIVATE fullback_test_counting_new fullback_warnings GTest::gtest_main
                      Threads::Threads)
gtest_discover_tests(counting_new_test)
