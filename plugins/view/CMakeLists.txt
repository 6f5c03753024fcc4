# Tactical view plugin: view width by ball distance, neck on the ball when it matters, otherwise
# on the least recently seen directions (72-sector staleness map).
fullback_add_plugin(tactical KIND view SOURCES tactical_view.cpp view_staleness.cpp)
target_include_directories(fullback-view-tactical-objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
