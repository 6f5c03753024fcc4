# core/: protocol, world models, agent loop, plugin host, and the libraries behind the tools
# (match series and their analysis, replay pages, experiments, WM accuracy). Each module is a child directory.
fullback_add_child_dirs(${CMAKE_CURRENT_SOURCE_DIR})
