# Tactical view plugin: view width by ball distance, neck on the ball when it matters, otherwise
# on the least recently seen directions (72-sector staleness map); optionally guided by a pass
# predictor (look at the predicted receiver when he is stale).
fullback_add_plugin(tactical KIND view SOURCES tactical_view.cpp view_staleness.cpp receiver_guide.cpp)
target_include_directories(fullback-view-tactical-objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
