# Plugin host tests: loader errors from broken-on-purpose plugins, TOML configuration errors,
# the role-running DecisionMaker (faults, overruns, missing fullstate) and the predictor swap.
set(FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
set(fixture_targets)

# fixture(<target> <file name> <source> [definitions...]): a MODULE built like a plugin
# (hidden visibility) but by hand, so it can lie.
function(fullback_host_fixture target file src)
  add_library(${target} MODULE fixtures/${src})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ${file}
    LIBRARY_OUTPUT_DIRECTORY ${FIXTURE_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${target} PRIVATE fullback_sdk fullback_warnings)
  if(ARGN)
    target_compile_definitions(${target} PRIVATE ${ARGN})
  endif()
  set(fixture_targets ${fixture_targets} ${target} PARENT_SCOPE)
endfunction()

math(EXPR old_minor "${PROJECT_VERSION_MINOR} - 1")
math(EXPR new_minor "${PROJECT_VERSION_MINOR} + 1")
if(old_minor LESS 0)
  set(old_major_def FIX_MAJOR=0 FIX_MINOR=0 FIX_PATCH=9)
else()
  set(old_major_def FIX_MINOR=${old_minor})
endif()
fullback_host_fixture(fixture_no_symbol fullback-kick-no_symbol no_symbol.cpp)
fullback_host_fixture(fixture_bad_size fullback-kick-bad_size lying_descriptor.cpp FIX_SIZE=12 FIX_NAME="bad_size")
fullback_host_fixture(fixture_old_sdk fullback-kick-old_sdk lying_descriptor.cpp ${old_major_def} FIX_NAME="old_sdk")
fullback_host_fixture(fixture_new_sdk fullback-kick-new_sdk lying_descriptor.cpp FIX_MINOR=${new_minor} FIX_NAME="new_sdk")
fullback_host_fixture(fixture_bad_tag fullback-kick-bad_tag lying_descriptor.cpp "FIX_TAG=\"clang-99 cxx11abi=0 rtti exceptions sse\"" FIX_NAME="bad_tag")
fullback_host_fixture(fixture_null fullback-kick-null_descriptor lying_descriptor.cpp FIX_NULL FIX_NAME="null_descriptor")
fullback_host_fixture(fixture_misnamed fullback-kick-misnamed lying_descriptor.cpp FIX_NAME="other_name")
fullback_host_fixture(fixture_view fullback-view-fixture_view fixture_view.cpp)
fullback_host_fixture(fixture_throwing_create fullback-kick-throwing_create throwing_create.cpp)
fullback_host_fixture(fixture_strict_params fullback-kick-strict_params strict_params.cpp)
fullback_host_fixture(fixture_throwing_decide fullback-kick-throwing_decide throwing_decide.cpp)
fullback_host_fixture(fixture_slow fullback-move-slow slow_decide.cpp)
fullback_host_fixture(fixture_undefined fullback-move-undefined_symbol undefined_symbol.cpp)

add_executable(plugin_host_test
  load_errors_test.cpp
  config_test.cpp
  decision_maker_test.cpp
  predictor_swap_test.cpp
  shipped_config_test.cpp
  team_decision_maker_test.cpp)
target_link_libraries(plugin_host_test PRIVATE fullback_plugin_host fullback_testkit fullback_warnings GTest::gtest_main)
target_compile_definitions(plugin_host_test PRIVATE
  FIXTURE_DIR="${FIXTURE_DIR}"
  FULLBACK_PLUGIN_DIR="${FULLBACK_PLUGIN_OUTPUT_DIR}"
  FULLBACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FULLBACK_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/plugins")
add_dependencies(plugin_host_test ${fixture_targets}
  fullback-move-starter_positioning fullback-kick-starter_kick fullback-view-starter_view fullback-predictor-linear
  fullback-predictor-dnn
  fullback-move-formation fullback-kick-chain fullback-view-tactical)
gtest_discover_tests(plugin_host_test)

# The production path (player session + plugin decision maker + the default team's plugins)
# allocates nothing once warm: its own binary for the counting operator new (not under sanitizers).
if(NOT FULLBACK_SANITIZE)
  add_executable(production_alloc_test production_alloc_test.cpp)
  target_link_libraries(production_alloc_test PRIVATE fullback_agent fullback_plugin_host fullback_test_counting_new
                        fullback_warnings GTest::gtest_main)
  target_compile_definitions(production_alloc_test PRIVATE
    FULLBACK_AGENT_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/agent"
    FULLBACK_PLUGIN_DIR="${FULLBACK_PLUGIN_OUTPUT_DIR}"
    FULLBACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(production_alloc_test fullback-move-formation fullback-kick-chain fullback-view-tactical)
  gtest_discover_tests(production_alloc_test DISCOVERY_TIMEOUT 30)
endif()

# The team launcher, with a fake player that records its arguments.
add_test(NAME fullback_team_launcher
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/launcher_test.sh $<TARGET_FILE:fullback-team> ${PROJECT_SOURCE_DIR}/config/teams/starter.toml)

# Install the SDK to a temporary prefix, build the student template against it, run its test.
# Not under sanitizers: the installed libraries would need the sanitizer runtime preloaded.
if(NOT FULLBACK_SANITIZE)
  add_test(NAME plugin_template_out_of_tree
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-template.sh ${CMAKE_BINARY_DIR} ${CMAKE_GENERATOR})
  set_tests_properties(plugin_template_out_of_tree PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
endif()

# fullback-plugin info prints the descriptor, and names the stage of a load error.
add_test(NAME fullback_plugin_info
  COMMAND fullback-plugin info starter_kick --plugin-path ${FULLBACK_PLUGIN_OUTPUT_DIR})
set_tests_properties(fullback_plugin_info PROPERTIES
  PASS_REGULAR_EXPRESSION "name:       starter_kick\nkind:       kick\nsdk:        [0-9]+\\.[0-9]+\\.[0-9]+.*shoot_dist \\(double, default 25\\)")
add_test(NAME fullback_plugin_info_error
  COMMAND fullback-plugin info ${FIXTURE_DIR}/fullback-kick-bad_size.so)
set_tests_properties(fullback_plugin_info_error PROPERTIES
  PASS_REGULAR_EXPRESSION "fullback-kick-bad_size.so: descriptor is 12 bytes.*\\[descriptor_size\\]")
