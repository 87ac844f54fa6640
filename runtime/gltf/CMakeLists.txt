# glTF 2.0 models into the scene (tinygltf, Debian's shared build), and the
# scene files the tools open: RIBs with their Geometry "gltf" requests placed.
find_package(TinyGLTF REQUIRED)
add_library(shadetree_gltf STATIC
  gltf_model.cpp
  tangents.cpp
  scene_files.cpp
)
target_include_directories(shadetree_gltf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_gltf PUBLIC shadetree_scene PRIVATE TinyGLTF::TinyGLTF)
