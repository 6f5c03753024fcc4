# core/: protocol, world models, agent loop, plugin host. Each module is a child directory.
fullback_add_child_dirs(${CMAKE_CURRENT_SOURCE_DIR})
