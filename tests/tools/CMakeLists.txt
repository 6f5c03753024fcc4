# tools/*.py on synthetic game logs (label python: Debian's /usr/bin/python3, no packages needed).
find_program(FULLBACK_TOOLS_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FULLBACK_TOOLS_PYTHON3)
  message(STATUS "tools tests: no /usr/bin/python3, skipped")
  return()
endif()
add_test(NAME tools_pass_losses
         COMMAND ${FULLBACK_TOOLS_PYTHON3} -m unittest -v pass_losses_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools_pass_losses PROPERTIES LABELS python ENVIRONMENT "FULLBACK_TOOLS=${PROJECT_SOURCE_DIR}/tools")
add_test(NAME tools_restart_faults
         COMMAND ${FULLBACK_TOOLS_PYTHON3} -m unittest -v restart_faults_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools_restart_faults PROPERTIES LABELS python ENVIRONMENT "FULLBACK_TOOLS=${PROJECT_SOURCE_DIR}/tools")
