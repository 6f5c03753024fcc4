add_executable(dnn_bench dnn_bench.cpp)
target_link_libraries(dnn_bench PRIVATE fullback_dnn fullback_warnings benchmark::benchmark_main)
target_compile_definitions(dnn_bench PRIVATE FULLBACK_DNN_DATA="${FULLBACK_TEST_DATA_DIR}/dnn")
