# The deferred renderer (shadetree_render): frames of the scene graph to images.
# Pixel filters and their weight tables: CPU only, a library of their own so
# that their tests build without the renderer.
add_library(shadetree_pixel_filter STATIC pixel_filter.cpp)
target_include_directories(shadetree_pixel_filter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_pixel_filter PUBLIC shadetree_scene)

add_library(shadetree_render STATIC
  camera.cpp
  shader_library.cpp
  renderer.cpp
  frame_binding.cpp
  frame_geometry.cpp
  frame_passes.cpp
  image_output.cpp
  disk_cache.cpp
  texture_jobs.cpp
  texture_files.cpp
  buckets.cpp
  sample_passes.cpp
  pipeline_store.cpp
  mesh_cache.cpp
  buffer_pool.cpp
  render_stages.cpp
  scene_steps.cpp
  shadow_sources.cpp
)
target_include_directories(shadetree_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_render PUBLIC shadetree_pixel_filter shadetree_runtime shadetree_scene shadetree_geometry shadetree_compiler
                      PRIVATE shadetree_io)
target_compile_options(shadetree_render PRIVATE -Wno-missing-field-initializers)
