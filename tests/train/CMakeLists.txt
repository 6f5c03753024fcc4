# Python tests of train/ (label python: Debian's /usr/bin/python3 with python3-torch and
# python3-sklearn; the sanitizer stage skips them).
find_program(FULLBACK_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FULLBACK_PYTHON3)
  message(STATUS "train tests: no /usr/bin/python3, skipped")
  return()
endif()
set(train_dir ${PROJECT_SOURCE_DIR}/train)

# Unit tests on small synthetic arrays.
add_test(NAME train_unit
  COMMAND ${FULLBACK_PYTHON3} -m unittest discover -s fullback_train/tests -t .
  WORKING_DIRECTORY ${train_dir})
set_tests_properties(train_unit PROPERTIES LABELS python ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 300)

# The CI smoke run: a short collection made here (4 matches of 2 x 400 cycles on fullback-sim),
# then scripts/train.sh --quick on it (every sorting, WM and FWM), then the outputs checked.
set(quick ${CMAKE_CURRENT_BINARY_DIR}/quick)
add_test(NAME train_quick_collect
  COMMAND sh -c "rm -rf '${quick}/data' && '$<TARGET_FILE:fullback-dataset>' collect --out '${quick}/data' --matches 4 --jobs 2 --half-time 40 --base-port 23400")
set_tests_properties(train_quick_collect PROPERTIES LABELS python FIXTURES_SETUP train_quick_data TIMEOUT 300)
add_test(NAME train_quick
  COMMAND sh -c "rm -rf '${quick}/out' && OMP_NUM_THREADS=2 '${PROJECT_SOURCE_DIR}/scripts/train.sh' '${quick}/data' '${quick}/out' --quick && PYTHONPATH='${train_dir}' '${FULLBACK_PYTHON3}' -m fullback_train.check '${quick}/out'")
set_tests_properties(train_quick PROPERTIES LABELS python FIXTURES_REQUIRED train_quick_data FIXTURES_SETUP train_quick_out TIMEOUT 600)

# Parity: the C++ predictor's runtime (fullback-plugin eval-dnn) on the quick run's exported
# Unum_FK net against PyTorch (float64), 1,000 rows: probabilities 1e-5, regressions 2e-5 relative;
# the C++ tool reads the same schema, sorting, world.
add_test(NAME train_parity
  COMMAND ${FULLBACK_PYTHON3} -m fullback_train.parity ${quick}/out/runs/wm-unum_fk ${quick}/data
          --plugin-tool $<TARGET_FILE:fullback-plugin> --rows 1000 --tol 1e-5
  WORKING_DIRECTORY ${train_dir})
set_tests_properties(train_parity PROPERTIES LABELS python FIXTURES_REQUIRED "train_quick_data;train_quick_out" TIMEOUT 120)
