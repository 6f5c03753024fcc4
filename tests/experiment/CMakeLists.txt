# fullback-experiment's library: the experiment file, statistics, kick contests, stored match
# records and a resumable run against a fake server.
add_executable(experiment_test experiment_config_test.cpp arm_statistics_test.cpp kick_contests_test.cpp
               match_record_test.cpp experiment_runner_test.cpp)
target_link_libraries(experiment_test PRIVATE fullback_experiment fullback_match_test_fakes fullback_warnings GTest::gtest_main)
target_compile_definitions(experiment_test PRIVATE FULLBACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(experiment_test fullback-match-task)
gtest_discover_tests(experiment_test)
# GCC 12 reports a false -Wrestrict inside std::string's replace when building the test configs at -O2
# (GCC bug 105329); the library itself builds clean.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(experiment_test PRIVATE -Wno-restrict)
endif()
