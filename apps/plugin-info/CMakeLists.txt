add_executable(fullback-plugin main.cpp)
target_link_libraries(fullback-plugin PRIVATE fullback_plugin_host fullback_dnn fullback_warnings)
set_target_properties(fullback-plugin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-plugin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
