# The renderer's library. vk/ is the Vulkan layer: device, resources,
# pipelines, and a compute helper that the prelude's tests use. Of the compiler
# it needs only the SPIR-V wrapper (compiler/spirv.h).
find_package(Vulkan REQUIRED)
add_library(shadetree_runtime STATIC
  vk/device.cpp
  vk/resources.cpp
  vk/pipelines.cpp
  vk/compute.cpp
)
target_include_directories(shadetree_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shadetree_runtime PUBLIC Vulkan::Vulkan shadetree_spirv)
# Vulkan structs are written `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`,
# the rest zeroed on purpose.
target_compile_options(shadetree_runtime PRIVATE -Wno-missing-field-initializers)

# The scene graph and the RIB reader (shadetree_scene).
add_subdirectory(rib)

# glTF models into the scene, and the scene files the tools open (shadetree_gltf).
add_subdirectory(gltf)

# Tessellation of the scene's primitives (shadetree_geometry).
add_subdirectory(geometry)

# Image files: the display drivers, texture reading, the OpenImageIO module (shadetree_io).
add_subdirectory(io)

# The deferred renderer (shadetree_render).
add_subdirectory(render)

# Presentation to a window for the viewer (shadetree_present).
add_subdirectory(present)
