# The deferred renderer (shadetree_render): frames of the scene graph to images.
add_library(shadetree_render STATIC
  camera.cpp
  shader_library.cpp
  renderer.cpp
  image_output.cpp
  disk_cache.cpp
  texture_jobs.cpp
  texture_files.cpp
)
target_include_directories(shadetree_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_render PUBLIC shadetree_runtime shadetree_scene shadetree_geometry shadetree_compiler
                      PRIVATE shadetree_io)
target_compile_options(shadetree_render PRIVATE -Wno-missing-field-initializers)
