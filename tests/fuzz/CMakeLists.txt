# The fuzz targets' bodies, replayed over their seeds and the inputs they
# found (fuzz_regression_test); with SHADETREE_FUZZ (clang), the libFuzzer
# programs themselves (tools/fuzz.sh builds and runs them).
add_library(shadetree_fuzz_targets STATIC fuzz_targets.cpp)
target_include_directories(shadetree_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_fuzz_targets PUBLIC shadetree_compiler shadetree_scene shadetree_geometry shadetree_gltf)

add_executable(fuzz_regression_test fuzz_regression_test.cpp)
target_link_libraries(fuzz_regression_test PRIVATE shadetree_fuzz_targets GTest::gtest_main)
target_compile_definitions(fuzz_regression_test PRIVATE
  SHADETREE_SHARED_DIR="${SHADETREE_SHARED_DIR}"
  SHADETREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fuzz_regression_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

if(SHADETREE_FUZZ)
  foreach(target compiler rib gltf)
    add_executable(fuzz_${target} fuzz_${target}_main.cpp)
    target_link_libraries(fuzz_${target} PRIVATE shadetree_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
