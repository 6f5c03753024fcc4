add_executable(fullback-sim main.cpp)
target_link_libraries(fullback-sim PRIVATE fullback_sim_server fullback_warnings)
# Every program lives in build/bin; the old path keeps working for scripts that still use it.
set_target_properties(fullback-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_custom_command(TARGET fullback-sim POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:fullback-sim> ${CMAKE_CURRENT_BINARY_DIR}/fullback-sim)
