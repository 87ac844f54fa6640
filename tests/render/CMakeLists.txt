# The renderer against Aqsis's reference images (refscenes_test.py), with
# FLIP from the project's .venv (tools/install_deps.sh makes it).
set(SHADETREE_VENV_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python")
add_test(NAME RefScenes
  COMMAND ${SHADETREE_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/refscenes_test.py
          --slrender $<TARGET_FILE:slrender> --shared ${SHADETREE_SHARED_DIR})
set_tests_properties(RefScenes PROPERTIES TIMEOUT 900 ENVIRONMENT "SHADETREE_VALIDATE=1")
add_test(NAME SlrenderCli
  COMMAND ${SHADETREE_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/slrender_cli_test.py
          --slrender $<TARGET_FILE:slrender> --shared ${SHADETREE_SHARED_DIR})
set_tests_properties(SlrenderCli PROPERTIES TIMEOUT 600)
# bench/render_bench: its parsing and one small run (times are not checked).
add_test(NAME RenderBench
  COMMAND ${SHADETREE_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/render_bench_test.py
          --slrender $<TARGET_FILE:slrender> --shared ${SHADETREE_SHARED_DIR})
set_tests_properties(RenderBench PROPERTIES TIMEOUT 600)
