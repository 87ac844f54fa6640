# libshadetree_oiio.so: every use of OpenImageIO, opened with dlopen
# (runtime/io/oiio_module.h); built into build/lib, ../lib from build/bin.
find_package(OpenImageIO CONFIG REQUIRED)
# Debian's OpenImageIO target lists /usr/include/opencv4, which exists only
# with OpenCV's headers installed; CMake's generate step fails on it.
get_target_property(oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(oiio_includes)
  list(FILTER oiio_includes EXCLUDE REGEX "opencv4")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${oiio_includes}")
endif()
add_library(shadetree_oiio MODULE oiio_module.cpp)
target_include_directories(shadetree_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(shadetree_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
