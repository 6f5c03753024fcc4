add_executable(world_bench world_bench.cpp belief_bench.cpp)
target_link_libraries(world_bench PRIVATE fullback_world fullback_wm_replay fullback_warnings benchmark::benchmark)
target_compile_definitions(world_bench PRIVATE FULLBACK_WORLD_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/world")
