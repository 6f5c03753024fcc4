add_executable(fullback-player main.cpp decision_maker_factory.cpp)
target_link_libraries(fullback-player PRIVATE fullback_agent fullback_plugin_host fullback_dataset fullback_warnings)
# Without --team-config a player plays the default team: the source tree's file, else the installed
# copy (share/fullback/teams; the config folder is installed whole, so its relative role,
# formation and model paths hold).
target_compile_definitions(fullback-player PRIVATE
  FULLBACK_SOURCE_TEAM_FILE="${PROJECT_SOURCE_DIR}/config/teams/default.toml"
  FULLBACK_INSTALLED_TEAM_FILE="${CMAKE_INSTALL_FULL_DATADIR}/fullback/teams/default.toml")
set_target_properties(fullback-player PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-player RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fullback)
