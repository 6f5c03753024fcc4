# What the match and experiment tests share: synthetic .rcg text (synthetic_rcg.h), a fake
# server and fake Slurm commands, and the task program a Slurm array runs.
add_library(fullback_match_test_fakes INTERFACE)
target_include_directories(fullback_match_test_fakes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fullback_match_test_fakes INTERFACE
                           FAKE_SERVER="${CMAKE_CURRENT_SOURCE_DIR}/fake_server.sh"
                           FAKE_SBATCH="${CMAKE_CURRENT_SOURCE_DIR}/fake_sbatch.sh"
                           FAKE_SQUEUE="${CMAKE_CURRENT_SOURCE_DIR}/fake_squeue.sh"
                           FAKE_SCANCEL="${CMAKE_CURRENT_SOURCE_DIR}/fake_scancel.sh"
                           FULLBACK_MATCH_TASK="$<TARGET_FILE:fullback-match-task>")

add_executable(match_test match_stats_test.cpp match_report_test.cpp match_runner_test.cpp rcg_reader_test.cpp
               shot_counter_test.cpp slurm_backend_test.cpp)
target_link_libraries(match_test PRIVATE fullback_match fullback_match_test_fakes fullback_warnings GTest::gtest_main)
target_compile_definitions(match_test PRIVATE FULLBACK_MATCH_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/match")
add_dependencies(match_test fullback-match-task)
gtest_discover_tests(match_test)

# Separate binary: it links the counting global operator new (tests/common).
add_executable(match_alloc_test rcg_alloc_test.cpp)
target_link_libraries(match_alloc_test PRIVATE fullback_match fullback_test_counting_new fullback_warnings GTest::gtest)
target_compile_definitions(match_alloc_test PRIVATE FULLBACK_MATCH_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/match")
gtest_discover_tests(match_alloc_test)

# A 4-match series through a one-node Slurm cluster started on this machine, and the same on
# the local backend (scripts/slurm-local.sh; skipped when Slurm is not installed). Label slurm:
# not in the default CI stages.
add_test(NAME slurm_series
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_series_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE_DIR:fullback-match> $<TARGET_FILE:fullback-sim>)
set_tests_properties(slurm_series PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 900
                     RESOURCE_LOCK fullback_match)
# Under the sanitizers it would only play the same matches slower: the backend's logic is in
# match_test (fake sbatch/squeue), which runs there.
if(FULLBACK_SANITIZE)
  set_tests_properties(slurm_series PROPERTIES DISABLED TRUE)
endif()

# A server that is not there is named before any match is planned (not N invalid matches).
add_test(NAME match_cli_missing_server
         COMMAND fullback-match --left true --right true --server no-such-server -n 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
set_tests_properties(match_cli_missing_server PROPERTIES
                     PASS_REGULAR_EXPRESSION "fullback-match: server 'no-such-server' not found"
                     FAIL_REGULAR_EXPRESSION "invalid")
