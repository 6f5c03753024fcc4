add_library(fullback_match STATIC src/match_stats.cpp src/match_report.cpp src/match_runner.cpp src/rcg_reader.cpp
            src/shot_counter.cpp src/backend_options.cpp src/local_backend.cpp src/slurm_backend.cpp
            src/series_spec.cpp src/free_ports.cpp)
target_include_directories(fullback_match PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_match PUBLIC Threads::Threads PRIVATE fullback_warnings tomlplusplus::tomlplusplus)

add_executable(fullback-match src/main.cpp)
target_compile_definitions(fullback-match PRIVATE FULLBACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fullback-match PRIVATE fullback_match fullback_analysis fullback_replay fullback_warnings)
# What each task of a Slurm array job runs (--backend slurm); it lives next to fullback-match.
add_executable(fullback-match-task src/task_main.cpp)
target_link_libraries(fullback-match-task PRIVATE fullback_match fullback_warnings)
add_dependencies(fullback-match fullback-match-task)
set_target_properties(fullback-match fullback-match-task PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-match fullback-match-task RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
