add_executable(slview main.cpp parameters_panel.cpp)
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(slview PRIVATE shadetree_present shadetree_render shadetree_gltf shadetree_io CLI11::CLI11)
target_compile_definitions(slview PRIVATE SHADETREE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
