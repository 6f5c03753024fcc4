add_executable(bench_rcg bench_rcg.cpp)
target_link_libraries(bench_rcg PRIVATE fullback_match fullback_warnings benchmark::benchmark)
target_compile_definitions(bench_rcg PRIVATE FULLBACK_TEST_DATA_DIR="${FULLBACK_TEST_DATA_DIR}")
