# fullback-wm-accuracy: compares the noisy WM with the fullstate truth over a transcript
# (core/wm_accuracy).
add_executable(fullback-wm-accuracy src/main.cpp)
target_link_libraries(fullback-wm-accuracy PRIVATE fullback_wm_replay fullback_warnings)
set_target_properties(fullback-wm-accuracy PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
