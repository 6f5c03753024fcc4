# fullback_analysis: what happened in a match, read from its .rcg log: possession, how each goal
# was made (where the ball was won, the passes, the finish), shots by distance band, passes cut
# out. fullback-analyse prints it; fullback-match writes it beside every series.
add_library(fullback_analysis STATIC src/match_analysis.cpp src/analysis_report.cpp)
target_include_directories(fullback_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_analysis PUBLIC fullback_match PRIVATE fullback_sdk fullback_warnings)
