# Benchmarks: run by hand (bench/README.md), not by ctest.
add_executable(translate_bench translate_bench.cpp)
target_link_libraries(translate_bench PRIVATE shadetree_compiler)
target_compile_definitions(translate_bench PRIVATE
  SHADETREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHADETREE_SHARED_DIR="${SHADETREE_SHARED_DIR}")

# The light loop: a hand-written GLSL plastic-under-point-lights kernel against
# slrender's lighting pass (run by hand: build/bin/lightloop_bench).
add_executable(lightloop_bench lightloop_bench.cpp)
target_link_libraries(lightloop_bench PRIVATE shadetree_runtime)
target_compile_options(lightloop_bench PRIVATE -Wno-missing-field-initializers)
target_compile_definitions(lightloop_bench PRIVATE
  SHADETREE_SLRENDER="$<TARGET_FILE:slrender>"
  SHADETREE_SHARED_DIR="${SHADETREE_SHARED_DIR}")
add_dependencies(lightloop_bench slrender)
