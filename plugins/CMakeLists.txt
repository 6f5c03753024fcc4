fullback_add_child_dirs(${CMAKE_CURRENT_SOURCE_DIR})
