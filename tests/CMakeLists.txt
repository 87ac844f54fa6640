include(GoogleTest)

# The Python tests run in the project's .venv (tools/install_deps.sh makes it: FLIP, numpy).
set(SHADETREE_VENV_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python")

# Tests that need ../shared (the reference scenes) find it here.

add_subdirectory(support)
add_subdirectory(compiler)
add_subdirectory(geometry)
add_subdirectory(runtime)
add_subdirectory(scene)
add_subdirectory(shaders)
add_subdirectory(tools)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(gltf)
add_subdirectory(present)
add_subdirectory(fuzz)
add_subdirectory(robustness)
