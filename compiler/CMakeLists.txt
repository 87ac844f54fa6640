# The RSL compiler library: preprocess -> lex -> parse -> check -> emit -> stages (-> SPIR-V).
#
# Layout. The headers at the top of compiler/ are the public API, what the
# tools, the renderer (runtime/) and the benchmarks include: compiler.h (the
# front end in one call), backend.h (the back end in one call), emit_glsl.h,
# stages.h, glsl_abi.h, bindtime.h, spirv.h, info.h, dot.h and parallel.h (work
# over every core, which the renderer uses too). Everything in
# the folders below is the implementation, one folder per phase, each using
# only the ones above it in this list:
#   basic/     source files and locations, diagnostics, RSL's types
#   frontend/  preprocess, lexer, parser, the tree (ast), the checker (sema,
#              typecheck, shader_rules), the tables of built-in functions and
#              predefined globals, and the front end's driver (compiler.cpp)
#   backend/   the GLSL emitter, light fusion, the prelude, the ABI constants,
#              stage assembly, reflection, --info and --dot, the back end's
#              driver (backend.cpp) and the SPIR-V wrapper (spirv.cpp)
#   bindtime/  the evaluator of string calls when the renderer binds a shader
# builtins and globals sit in frontend/ although the back end reads them too:
# they are the language's own definitions that the checker resolves against,
# the back end reads them as it reads the checked tree (frontend/ast.h), and
# globals.h needs ast.h's ShaderType, so a folder of their own would depend on
# frontend/ while frontend/ depends on it. Tests may include any header.
add_library(shadetree_compiler STATIC
  basic/source.cpp
  basic/diagnostics.cpp
  basic/types.cpp
  frontend/ast.cpp
  frontend/globals.cpp
  frontend/builtins.cpp
  frontend/preprocess.cpp
  frontend/lexer.cpp
  frontend/parser.cpp
  frontend/sema.cpp
  frontend/typecheck.cpp
  frontend/shader_rules.cpp
  frontend/compiler.cpp
  backend/info.cpp
  backend/reflect.cpp
  backend/prelude.cpp
  backend/glsl_abi.cpp
  backend/light_fusion.cpp
  backend/emit_glsl.cpp
  backend/stages.cpp
  backend/backend.cpp
  backend/dot.cpp
  bindtime/bindtime.cpp
  parallel.cpp
)
target_include_directories(shadetree_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(shadetree_compiler PUBLIC Boost::wave nlohmann_json::nlohmann_json Threads::Threads)
# The GLSL prelude, embedded at build time (backend/prelude.cpp).
target_link_libraries(shadetree_compiler PRIVATE shadetree_prelude)

# GLSL -> SPIR-V through glslang and SPIRV-Tools (spirv.h, backend/spirv.cpp):
# a small library of its own, which the Vulkan layer (runtime/vk) uses without
# the rest of the compiler. glslang's exported targets use Threads::Threads
# without finding it, so Threads comes first.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
add_library(shadetree_spirv STATIC backend/spirv.cpp)
target_include_directories(shadetree_spirv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shadetree_spirv PRIVATE
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  SPIRV-Tools-opt SPIRV-Tools-static)
target_link_libraries(shadetree_compiler PUBLIC shadetree_spirv)
