# The viewer's camera navigation (orbit_test.cpp): CPU only.
add_executable(orbit_test orbit_test.cpp)
target_link_libraries(orbit_test PRIVATE shadetree_present GTest::gtest_main)
gtest_discover_tests(orbit_test DISCOVERY_TIMEOUT 60)

# slview in a virtual X server (Xvfb, one for the test module), on lavapipe with the validation layer.
add_test(NAME Slview
  COMMAND ${SHADETREE_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/slview_test.py
          --slview $<TARGET_FILE:slview> --slrender $<TARGET_FILE:slrender> --shared ${SHADETREE_SHARED_DIR})
set_tests_properties(Slview PROPERTIES TIMEOUT 600 ENVIRONMENT "SHADETREE_VALIDATE=1")

# bench/viewer_bench: its relighting run and its reading of slview's lines.
add_test(NAME ViewerBench
  COMMAND ${SHADETREE_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_bench_test.py
          --slview $<TARGET_FILE:slview> --shared ${SHADETREE_SHARED_DIR})
set_tests_properties(ViewerBench PROPERTIES TIMEOUT 600)
