# Python tests of train/ (label python: Debian's /usr/bin/python3 with python3-torch and
# python3-sklearn; the sanitizer stage skips them).
find_program(FULLBACK_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FULLBACK_PYTHON3)
  message(STATUS "train tests: no /usr/bin/python3, skipped")
  return()
endif()
set(train_dir ${PROJECT_SOURCE_DIR}/train)

add_test(NAME train_unit
  COMMAND ${FULLBACK_PYTHON3} -m unittest discover -s fullback_train/tests -t .
  WORKING_DIRECTORY ${train_dir})
set_tests_properties(train_unit PROPERTIES LABELS python ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 300)
