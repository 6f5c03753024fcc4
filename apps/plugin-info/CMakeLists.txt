add_executable(fullback-plugin main.cpp)
target_link_libraries(fullback-plugin PRIVATE fullback_plugin_host fullback_warnings)
install(TARGETS fullback-plugin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
