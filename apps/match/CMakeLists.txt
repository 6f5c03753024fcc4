# fullback-match: the series runner's command line over core/match (and core/replay for --replay).
add_executable(fullback-match src/main.cpp)
target_compile_definitions(fullback-match PRIVATE FULLBACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fullback-match PRIVATE fullback_match fullback_replay fullback_warnings)
# What each task of a Slurm array job runs (--backend slurm); it lives next to fullback-match.
add_executable(fullback-match-task src/task_main.cpp)
target_link_libraries(fullback-match-task PRIVATE fullback_match fullback_warnings)
add_dependencies(fullback-match fullback-match-task)
set_target_properties(fullback-match fullback-match-task PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-match fullback-match-task RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
