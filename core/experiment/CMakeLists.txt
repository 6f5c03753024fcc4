# fullback_experiment: experiment files (arms against one opponent) played through the match
# library's series runner, resumable, with a Table 1-style report and the goal-distribution plots.
add_library(fullback_experiment STATIC src/experiment_config.cpp src/kick_contests.cpp src/match_record.cpp
            src/arm_statistics.cpp src/experiment_runner.cpp src/experiment_report.cpp)
target_include_directories(fullback_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_experiment PUBLIC fullback_match PRIVATE tomlplusplus::tomlplusplus fullback_warnings)
