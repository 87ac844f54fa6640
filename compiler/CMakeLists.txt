# The RSL compiler library: preprocess -> lex -> parse -> check (-> emit, step 2).
add_library(shadetree_compiler STATIC
  source.cpp
  diagnostics.cpp
  types.cpp
  ast.cpp
  globals.cpp
  builtins.cpp
  preprocess.cpp
  lexer.cpp
  parser.cpp
  sema.cpp
  typecheck.cpp
  shader_rules.cpp
  compiler.cpp
  info.cpp
  reflect.cpp
  prelude.cpp
  glsl_abi.cpp
  light_fusion.cpp
  emit_glsl.cpp
  stages.cpp
  backend.cpp
  bindtime.cpp
  dot.cpp
)
target_include_directories(shadetree_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(shadetree_compiler PUBLIC Boost::wave nlohmann_json::nlohmann_json)
# The GLSL prelude, embedded at build time (prelude.cpp).
target_link_libraries(shadetree_compiler PRIVATE shadetree_prelude)

# GLSL -> SPIR-V through glslang and SPIRV-Tools (spirv.h): a small library of
# its own, which the Vulkan layer (runtime/vk) uses without the rest of the
# compiler. glslang's exported targets use Threads::Threads without finding it,
# so Threads comes first.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
add_library(shadetree_spirv STATIC spirv.cpp)
target_include_directories(shadetree_spirv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shadetree_spirv PRIVATE
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  SPIRV-Tools-opt SPIRV-Tools-static)
target_link_libraries(shadetree_compiler PUBLIC shadetree_spirv)
