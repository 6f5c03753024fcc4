if(FULLBACK_BUILD_TESTS)
  add_executable(sim_step_bench step_bench.cpp)
  target_link_libraries(sim_step_bench PRIVATE fullback_sim_core_testutil fullback_warnings benchmark::benchmark)
endif()
