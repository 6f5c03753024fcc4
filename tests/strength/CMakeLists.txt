# Playing strength: the default team must beat the starter team in a short series, 4 matches
# of 2 x 1000 cycles with sides alternating (label strength: 141 s on the shared 2-core
# machine, not part of the quick suites). Measured: 4 wins of 4, 2.75 goals a match for and
# none against, so a series the default team does not win is a regression, not bad luck.
# Not under sanitizers: slowed players measure the sanitizer, not the team.
if(FULLBACK_SANITIZE)
  return()
endif()
add_test(NAME strength_default_vs_starter
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/strength_series.sh $<TARGET_FILE_DIR:fullback-team> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/series 4 100)
set_tests_properties(strength_default_vs_starter PROPERTIES
  LABELS strength RESOURCE_LOCK fullback_match TIMEOUT 1200)
