add_library(fullback_match STATIC src/match_stats.cpp src/match_report.cpp src/match_runner.cpp src/rcg_reader.cpp
            src/shot_counter.cpp)
target_include_directories(fullback_match PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_match PUBLIC Threads::Threads PRIVATE fullback_warnings)

add_executable(fullback-match src/main.cpp)
target_compile_definitions(fullback-match PRIVATE FULLBACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fullback-match PRIVATE fullback_match fullback_warnings)
set_target_properties(fullback-match PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-match RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Series backends (series_backend.h): this machine, or a Slurm array job whose tasks each run
# fullback-match-task, which lives next to fullback-match.
target_sources(fullback_match PRIVATE src/backend_options.cpp src/local_backend.cpp src/slurm_backend.cpp
               src/series_spec.cpp src/free_ports.cpp)
target_link_libraries(fullback_match PRIVATE tomlplusplus::tomlplusplus)
add_executable(fullback-match-task src/task_main.cpp)
target_link_libraries(fullback-match-task PRIVATE fullback_match fullback_warnings)
add_dependencies(fullback-match fullback-match-task)
set_target_properties(fullback-match-task PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-match-task RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
