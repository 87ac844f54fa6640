# Pixel filter weights and their tables (pixel_filter_test.cpp): CPU only.
add_executable(pixel_filter_test pixel_filter_test.cpp)
target_link_libraries(pixel_filter_test PRIVATE shadetree_pixel_filter GTest::gtest_main)
gtest_discover_tests(pixel_filter_test DISCOVERY_TIMEOUT 60)

# A Python test of slrender (`script` run with --slrender and --shared), with `timeout` and any
# further test properties.
function(add_slrender_script_test name script timeout)
  add_test(NAME ${name}
    COMMAND ${SHADETREE_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
            --slrender $<TARGET_FILE:slrender> --shared ${SHADETREE_SHARED_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} ${ARGN})
endfunction()

# The renderer against Aqsis's reference images (refscenes_test.py), with
# FLIP from the project's .venv.
add_slrender_script_test(RefScenes refscenes_test.py 900 ENVIRONMENT "SHADETREE_VALIDATE=1")
add_slrender_script_test(SlrenderCli slrender_cli_test.py 600)

# Relighting over the kept G-buffer: frames lit again equal the same frames rendered alone.
add_slrender_script_test(Relight relight_test.py 600)
# Where methods stop holding (stability_test.py, docs/stability.md).
add_slrender_script_test(Stability stability_test.py 600)
# slrender's knobs of the speed/accuracy ladder (render_options_test.py): G-buffer precision,
# shadow-map size and samples, tessellation error and uniform dice, the presets.
add_slrender_script_test(RenderOptions render_options_test.py 600)
# bench/speed_accuracy on one scene (speed_accuracy_test.py): its outputs, no times checked.
add_slrender_script_test(SpeedAccuracyBench speed_accuracy_test.py 600)
# shaders/gltf_pbr.sl against glTF's metallic-roughness BRDF (gltf_pbr_test.py).
add_slrender_script_test(GltfPbr gltf_pbr_test.py 600 ENVIRONMENT "SHADETREE_VALIDATE=1")

# Bucket planning and shading cells: CPU only.
add_executable(buckets_test buckets_test.cpp)
target_link_libraries(buckets_test PRIVATE shadetree_render GTest::gtest_main)
gtest_discover_tests(buckets_test DISCOVERY_TIMEOUT 60)

# The mesh cache's meshes carried across camera moves: CPU only.
add_executable(mesh_cache_test mesh_cache_test.cpp)
target_link_libraries(mesh_cache_test PRIVATE shadetree_render GTest::gtest_main)
gtest_discover_tests(mesh_cache_test DISCOVERY_TIMEOUT 60)

# The disk cache's SPIR-V entries: CPU only.
add_executable(disk_cache_test disk_cache_test.cpp)
target_link_libraries(disk_cache_test PRIVATE shadetree_render GTest::gtest_main)
gtest_discover_tests(disk_cache_test DISCOVERY_TIMEOUT 60)

# The shader library's live-edit watch: CPU only.
add_executable(shader_library_test shader_library_test.cpp)
target_link_libraries(shader_library_test PRIVATE shadetree_render GTest::gtest_main)
gtest_discover_tests(shader_library_test DISCOVERY_TIMEOUT 60)

# Buckets against one bucket, shading sharing (docs/renderer.md).
add_slrender_script_test(BucketsAndSharing buckets_sharing_test.py 600)

# bench/render_bench: its parsing and one small run (times are not checked).
add_slrender_script_test(RenderBench render_bench_test.py 600)

# Every pixel filter through the resolve pass, against its formula in double precision.
add_test(NAME PixelFilterResolve
  COMMAND ${SHADETREE_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/filters_test.py --slrender $<TARGET_FILE:slrender>)
set_tests_properties(PixelFilterResolve PROPERTIES TIMEOUT 600)

# The renderer's stages compile for every shader we have (render_stages_test.cpp),
# and their SPIR-V agrees with the C++ side of the contract (stage_abi_test.cpp).
foreach(name render_stages_test stage_abi_test)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE shadetree_render GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SHADETREE_SHARED_DIR="${SHADETREE_SHARED_DIR}"
    SHADETREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

add_executable(shadow_sources_test shadow_sources_test.cpp)
target_link_libraries(shadow_sources_test PRIVATE shadetree_render GTest::gtest_main)
gtest_discover_tests(shadow_sources_test DISCOVERY_TIMEOUT 60)
