# The scene graph (runtime/scene) and the RIB reader that fills it.
find_package(glm CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
add_library(shadetree_scene STATIC
  ../scene/scene.cpp
  ../scene/files.cpp
  ../scene/parameter_edit.cpp
  rib_lexer.cpp
  rib_reader.cpp
  rib_requests.cpp
  rib_geometry.cpp
)
target_include_directories(shadetree_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_scene PUBLIC glm::glm PRIVATE ZLIB::ZLIB)
