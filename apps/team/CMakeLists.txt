add_executable(fullback-team main.cpp)
target_link_libraries(fullback-team PRIVATE fullback_plugin_host fullback_warnings)
install(TARGETS fullback-team RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
