add_executable(fullback-coach main.cpp)
target_link_libraries(fullback-coach PRIVATE fullback_coach fullback_agent fullback_team_config fullback_warnings)
# Next to fullback-player and fullback-team, which starts it.
set_target_properties(fullback-coach PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-coach RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
