add_executable(fullback-team main.cpp)
target_link_libraries(fullback-team PRIVATE fullback_team_config fullback_warnings)
# Next to fullback-player, which it starts.
set_target_properties(fullback-team PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-team RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
