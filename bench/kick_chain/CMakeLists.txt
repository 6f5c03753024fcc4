add_executable(kick_chain_bench chain_bench.cpp)
target_link_libraries(kick_chain_bench PRIVATE fullback-kick-chain-objects Fullback::testkit fullback_warnings
  benchmark::benchmark_main)
