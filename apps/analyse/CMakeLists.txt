add_executable(fullback-analyse src/main.cpp)
target_link_libraries(fullback-analyse PRIVATE fullback_analysis fullback_warnings)
set_target_properties(fullback-analyse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-analyse RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
