# fullback-replay: writes the replay page of a game log (core/replay).
add_executable(fullback-replay src/main.cpp)
target_link_libraries(fullback-replay PRIVATE fullback_replay fullback_warnings)
set_target_properties(fullback-replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fullback-replay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
