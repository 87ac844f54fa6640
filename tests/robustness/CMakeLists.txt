# The table of bad inputs (bad_inputs.tsv) through both tools: each case's
# exit status, message and what is left on disk (docs/robustness.md).
add_test(NAME BadInputs
  COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_test.py
          --sl2glsl $<TARGET_FILE:sl2glsl> --slrender $<TARGET_FILE:slrender> --shared ${SHADETREE_SHARED_DIR})
set_tests_properties(BadInputs PROPERTIES TIMEOUT 900)
