add_library(fullback_analysis STATIC src/match_analysis.cpp src/analysis_report.cpp)
target_include_directories(fullback_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_analysis PUBLIC fullback_match PRIVATE fullback_sdk fullback_warnings)

add_executable(fullback-analyse src/main.cpp)
target_link_libraries(fullback-analyse PRIVATE fullback_analysis fullback_warnings)
set_target_properties(fullback-analyse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-analyse RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
