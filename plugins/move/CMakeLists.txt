# Formation move plugin: home positions interpolated from ball-position samples (Delaunay).
fullback_add_plugin(formation KIND move SOURCES formation_move.cpp formation.cpp delaunay.cpp restart_taker.cpp last_toucher.cpp)
target_include_directories(fullback-move-formation-objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
