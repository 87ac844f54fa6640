add_executable(slrender main.cpp)
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(slrender PRIVATE shadetree_render shadetree_gltf CLI11::CLI11)
# The project's own shaders: searched after the scene's shader path.
target_compile_definitions(slrender PRIVATE SHADETREE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
