cmake_minimum_required(VERSION 3.25)
project(Fullback VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FULLBACK_WERROR "Treat warnings as errors (on in CI)" OFF)
option(FULLBACK_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FULLBACK_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FULLBACK_BUILD_TESTS "Build the test suite" ON)
option(FULLBACK_BUILD_BENCH "Build the benchmarks" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Warnings for our own targets (never for third-party code).
add_library(fullback_warnings INTERFACE)
# GCC 12's -Wrestrict misfires on `"literal" + std::string(...)` at -O3 (GCC bug 105329): it
# stays a warning, not an error.
target_compile_options(fullback_warnings INTERFACE -Wall -Wextra -Wimplicit-fallthrough
  $<$<BOOL:${FULLBACK_WERROR}>:-Werror>
  $<$<AND:$<BOOL:${FULLBACK_WERROR}>,$<CXX_COMPILER_ID:GNU>>:-Wno-error=restrict>)

if(FULLBACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
if(FULLBACK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()
if(FULLBACK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Adds every direct child directory of DIR that has a CMakeLists.txt, in name order,
# so modules, plugins, apps, tests and benchmarks can be added without editing this file.
function(fullback_add_child_dirs dir)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${dir} ${dir}/*)
  list(SORT children)
  foreach(child IN LISTS children)
    if(IS_DIRECTORY ${dir}/${child} AND EXISTS ${dir}/${child}/CMakeLists.txt)
      add_subdirectory(${dir}/${child})
    endif()
  endforeach()
endfunction()

set(FULLBACK_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
set(FULLBACK_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/tests/data)

add_subdirectory(sdk)
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(plugins)
add_subdirectory(apps)
if(FULLBACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FULLBACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
