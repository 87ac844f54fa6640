# glTF models through slrender (gltf_test.py), the models written by assets/make_gltf.py.
add_test(NAME Gltf
  COMMAND ${SHADETREE_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/gltf_test.py
          --slrender $<TARGET_FILE:slrender> --shared ${SHADETREE_SHARED_DIR})
set_tests_properties(Gltf PROPERTIES TIMEOUT 600)

# Tangents made where a mesh has none: CPU only.
add_executable(tangents_test tangents_test.cpp)
target_link_libraries(tangents_test PRIVATE shadetree_gltf GTest::gtest_main)
gtest_discover_tests(tangents_test DISCOVERY_TIMEOUT 60)
