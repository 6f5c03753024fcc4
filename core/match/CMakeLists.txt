# fullback_match: playing matches and series as processes (server + two team scripts, local or
# as a Slurm array), reading their .rcg logs, and the series statistics and reports. Used by
# fullback-match, fullback-experiment, fullback-dataset, the replay library, tests and bench/.
add_library(fullback_match STATIC src/match_stats.cpp src/match_report.cpp src/match_runner.cpp src/rcg_reader.cpp
            src/shot_counter.cpp src/backend_options.cpp src/local_backend.cpp src/slurm_backend.cpp
            src/series_spec.cpp src/free_ports.cpp)
target_include_directories(fullback_match PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_match PUBLIC Threads::Threads PRIVATE fullback_sdk fullback_warnings tomlplusplus::tomlplusplus)
