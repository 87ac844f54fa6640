# Tessellation of every RenderMan primitive into camera-space triangle meshes
# (mesh.h). Subdivision surfaces go through OpenSubdiv (libosd-dev).
find_package(glm CONFIG REQUIRED)
# Debian 12's OpenSubdivTargets.cmake lists the static libosdCPU.a/libosdGPU.a
# that libosd-dev does not ship, so find_package(OpenSubdiv CONFIG) stops with
# a FATAL_ERROR. Find the shared CPU library and its headers directly instead.
if(NOT TARGET OpenSubdiv::osdCPU)
  find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
  find_library(OPENSUBDIV_CPU_LIBRARY NAMES osdCPU REQUIRED)
  add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
  set_target_properties(OpenSubdiv::osdCPU PROPERTIES
    IMPORTED_LOCATION "${OPENSUBDIV_CPU_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OPENSUBDIV_INCLUDE_DIR}")
endif()
add_library(shadetree_geometry STATIC
  adaptive.cpp
  common.cpp
  dicing.cpp
  quadrics.cpp
  patches.cpp
  polygons.cpp
  subdivision.cpp
)
target_include_directories(shadetree_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_geometry PUBLIC glm::glm PRIVATE OpenSubdiv::osdCPU)
if(TARGET shadetree_scene)
  target_link_libraries(shadetree_geometry PUBLIC shadetree_scene)
endif()
