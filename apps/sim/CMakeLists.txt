add_executable(fullback-sim main.cpp)
target_link_libraries(fullback-sim PRIVATE fullback_sim_server fullback_warnings)
