add_executable(bench_parse bench_parse.cpp)
target_link_libraries(bench_parse PRIVATE fullback_protocol fullback_warnings benchmark::benchmark)
target_compile_definitions(bench_parse PRIVATE FULLBACK_TEST_DATA_DIR="${FULLBACK_TEST_DATA_DIR}")
