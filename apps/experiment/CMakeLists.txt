# fullback-experiment: runs an experiment file and writes its report (core/experiment).
add_executable(fullback-experiment src/main.cpp)
target_compile_definitions(fullback-experiment PRIVATE FULLBACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fullback-experiment PRIVATE fullback_experiment fullback_warnings)
set_target_properties(fullback-experiment PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-experiment RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
