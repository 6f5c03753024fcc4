# libfullback-sdk.so: the public face for plugin authors. Links nothing but the C++ runtime
# (toml++ is a private dependency of the Params implementation).
add_library(fullback_sdk SHARED
  src/types.cpp
  src/world_view.cpp
  src/actions.cpp
  src/behaviours.cpp
  src/predictor.cpp
  src/kick_decision.cpp
  src/json_text.cpp
  src/features/schema.cpp
  src/features/extractor.cpp
  src/features/sorting.cpp
  src/plugin_params.cpp
)
add_library(Fullback::sdk ALIAS fullback_sdk)
set_target_properties(fullback_sdk PROPERTIES
  OUTPUT_NAME fullback-sdk
  EXPORT_NAME sdk
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(fullback_sdk PRIVATE FULLBACK_SDK_BUILDING)
target_include_directories(fullback_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fullback_sdk PRIVATE fullback_warnings tomlplusplus::tomlplusplus)
target_compile_features(fullback_sdk PUBLIC cxx_std_20)

# Plugin build helpers (fullback_add_plugin), shared by the tree and the installed package.
include(FullbackPluginHelpers)

# Fullback::testkit: scenarios and one-decision runs for plugin tests.
add_subdirectory(testkit)

# ---- installed package: headers, libraries, CMake config (find_package(Fullback)) ----------
include(CMakePackageConfigHelpers)
set(FULLBACK_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Fullback)
install(TARGETS fullback_sdk fullback_testkit EXPORT FullbackTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ testkit/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT FullbackTargets NAMESPACE Fullback:: DESTINATION ${FULLBACK_CMAKE_INSTALL_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/FullbackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/FullbackConfig.cmake
  INSTALL_DESTINATION ${FULLBACK_CMAKE_INSTALL_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_LIBDIR)
# Before 1.0 a minor release may break the ABI, as the plugin loader judges it.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(fullback_compat SameMinorVersion)
else()
  set(fullback_compat SameMajorVersion)
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/FullbackConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${fullback_compat})
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/FullbackConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/FullbackConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/FullbackPluginHelpers.cmake
  DESTINATION ${FULLBACK_CMAKE_INSTALL_DIR})

# Skills: physics helpers and body skills over a WorldState.
target_sources(fullback_sdk PRIVATE
  src/skills/physics.cpp
  src/skills/turn_to.cpp
  src/skills/go_to_point.cpp
  src/skills/smart_kick.cpp
  src/skills/hold_ball.cpp
  src/skills/dribble.cpp
  src/skills/self_intercept.cpp
  src/skills/intercept_table.cpp
  src/skills/tackle.cpp
  src/skills/goalie_catch.cpp
  src/skills/actions_bridge.cpp
)
