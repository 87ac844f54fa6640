# Presentation to a window (shadetree_present): the GLFW window, its input and
# the Vulkan swapchain. Only slview links it; slrender stays headless.
find_package(glfw3 REQUIRED)
add_library(shadetree_present STATIC window.cpp swapchain.cpp orbit.cpp)
target_include_directories(shadetree_present PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_present PUBLIC shadetree_runtime shadetree_scene PRIVATE glfw)
target_compile_options(shadetree_present PRIVATE -Wno-missing-field-initializers)
