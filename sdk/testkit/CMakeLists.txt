# libfullback-testkit.so: builds WorldStates from compact scenarios and runs one plugin decision.
add_library(fullback_testkit SHARED
  src/scenario.cpp
  src/run_decision.cpp
)
add_library(Fullback::testkit ALIAS fullback_testkit)
set_target_properties(fullback_testkit PROPERTIES
  OUTPUT_NAME fullback-testkit
  EXPORT_NAME testkit
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(fullback_testkit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(fullback_testkit PRIVATE FULLBACK_TESTKIT_BUILDING)
target_link_libraries(fullback_testkit PUBLIC fullback_sdk PRIVATE fullback_warnings tomlplusplus::tomlplusplus)
