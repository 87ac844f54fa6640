# Presentation to a window (shadetree_present): the GLFW window, its input and
# the Vulkan swapchain. Only slview links it; slrender stays headless.
# The panel is Dear ImGui (Debian's libimgui-dev, with its GLFW and Vulkan backends).
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(shadetree_present STATIC window.cpp swapchain.cpp orbit.cpp panel.cpp)
target_include_directories(shadetree_present PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_present PUBLIC shadetree_runtime shadetree_scene PkgConfig::IMGUI PRIVATE glfw)
target_compile_options(shadetree_present PRIVATE -Wno-missing-field-initializers)
