# Starter plugins: a minimal, readable base a team grows from.
fullback_add_plugin(starter_positioning KIND move SOURCES starter_positioning.cpp)
fullback_add_plugin(starter_kick KIND kick SOURCES starter_kick.cpp)
fullback_add_plugin(starter_view KIND view SOURCES starter_view.cpp)
