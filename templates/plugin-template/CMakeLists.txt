# An out-of-tree Fullback plugin. Copy this folder, rename the plugin, and build against an
# installed Fullback SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<fullback prefix> && cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.25)
project(my_fullback_plugin LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Fullback 0.1 REQUIRED)

# Builds fullback-kick-my_kick.so (in build/plugins) and an object library for the test.
fullback_add_plugin(my_kick KIND kick SOURCES src/my_kick.cpp)

enable_testing()
fullback_add_plugin_test(my_kick_test SOURCES tests/my_kick_test.cpp PLUGINS kick/my_kick)
