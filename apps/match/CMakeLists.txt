add_library(fullback_match STATIC src/match_stats.cpp src/match_report.cpp src/match_runner.cpp src/rcg_reader.cpp
            src/shot_counter.cpp)
target_include_directories(fullback_match PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_match PUBLIC Threads::Threads PRIVATE fullback_warnings)

add_executable(fullback-match src/main.cpp)
target_compile_definitions(fullback-match PRIVATE FULLBACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fullback-match PRIVATE fullback_match fullback_replay fullback_warnings)
set_target_properties(fullback-match PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-match RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
