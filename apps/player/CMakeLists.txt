add_executable(fullback-player main.cpp decision_maker_factory.cpp)
target_link_libraries(fullback-player PRIVATE fullback_agent fullback_plugin_host fullback_dataset fullback_warnings)
set_target_properties(fullback-player PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-player RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
