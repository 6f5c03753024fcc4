# Integration tests: short matches on fullback-sim with the real fullback-team / fullback-player
# programs and plugins (label "integration": ctest -L integration, or -LE integration to skip),
# and the readers they judge by (match_outputs_test, plain unit tests).
add_library(fullback_integration_outputs STATIC match_outputs.cpp)
target_include_directories(fullback_integration_outputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fullback_integration_outputs PRIVATE fullback_sim_core_testutil fullback_warnings)

add_executable(integration_outputs_test match_outputs_test.cpp)
target_link_libraries(integration_outputs_test PRIVATE fullback_integration_outputs fullback_warnings GTest::gtest_main)
gtest_discover_tests(integration_outputs_test)

# Every plugin module of plugins/, so building the test builds what the team files load.
function(fullback_collect_modules dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  set(found)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "MODULE_LIBRARY")
      list(APPEND found ${t})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    fullback_collect_modules(${sub} sub_found)
    list(APPEND found ${sub_found})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()
fullback_collect_modules(${PROJECT_SOURCE_DIR}/plugins plugin_modules)

# Adding or removing a team file re-runs CMake, so the per-profile tests are discovered anew.
file(GLOB team_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/teams/*.toml)
set(team_names)
foreach(f IN LISTS team_files)
  get_filename_component(n ${f} NAME_WE)
  list(APPEND team_names ${n})
endforeach()
list(SORT team_names)
string(JOIN "," team_names ${team_names})

add_executable(integration_match_test match_test.cpp match_harness.cpp)
target_link_libraries(integration_match_test PRIVATE fullback_integration_outputs fullback_plugin_host fullback_warnings
                      GTest::gtest_main)
target_compile_definitions(integration_match_test PRIVATE
  FULLBACK_SIM="$<TARGET_FILE:fullback-sim>"
  FULLBACK_TEAM="$<TARGET_FILE:fullback-team>"
  FULLBACK_PLAYER="$<TARGET_FILE:fullback-player>"
  FULLBACK_PLUGIN_DIR="${FULLBACK_PLUGIN_OUTPUT_DIR}"
  FULLBACK_TEAMS_DIR="${PROJECT_SOURCE_DIR}/config/teams"
  FULLBACK_INTEGRATION_RUNS_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs"
  FULLBACK_SHIPPED_TEAMS="${team_names}")
# fullback-team starts fullback-coach next to the players.
add_dependencies(integration_match_test fullback-sim fullback-team fullback-player fullback-coach ${plugin_modules})
# One match at a time (22 players each on 2 cores), whatever ctest -j says; each is well under
# a minute, the timeout is for the sanitizer build on a busy machine.
gtest_discover_tests(integration_match_test
  PROPERTIES LABELS integration RESOURCE_LOCK fullback_match TIMEOUT 300
  DISCOVERY_TIMEOUT 60)

# The dataset on in a short fullstate match: rows = kick decisions, labels = the chain's trace.
add_executable(integration_dataset_test dataset_match_test.cpp match_harness.cpp)
target_link_libraries(integration_dataset_test PRIVATE fullback_integration_outputs fullback_dataset fullback_warnings
                      GTest::gtest_main)
target_compile_definitions(integration_dataset_test PRIVATE
  FULLBACK_SIM="$<TARGET_FILE:fullback-sim>"
  FULLBACK_TEAM="$<TARGET_FILE:fullback-team>"
  FULLBACK_PLAYER="$<TARGET_FILE:fullback-player>"
  FULLBACK_PLUGIN_DIR="${FULLBACK_PLUGIN_OUTPUT_DIR}"
  FULLBACK_TEAMS_DIR="${PROJECT_SOURCE_DIR}/config/teams"
  FULLBACK_INTEGRATION_RUNS_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(integration_dataset_test fullback-sim fullback-team fullback-player fullback-coach ${plugin_modules})
gtest_discover_tests(integration_dataset_test
  PROPERTIES LABELS integration RESOURCE_LOCK fullback_match TIMEOUT 300
  DISCOVERY_TIMEOUT 60)
