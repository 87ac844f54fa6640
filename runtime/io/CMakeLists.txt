# Image files (shadetree_io): TIFF, OpenEXR and PNG through their own
# libraries, and the loader of the OpenImageIO module (oiio/), which nothing
# links: it is opened on first use (oiio_module.h says why).
find_package(TIFF REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
add_subdirectory(oiio)
add_library(shadetree_io STATIC
  tiff_files.cpp
  exr_files.cpp
  png_files.cpp
  oiio_module_loader.cpp
)
target_include_directories(shadetree_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadetree_io PRIVATE TIFF::TIFF PNG::PNG OpenEXR::OpenEXR ${CMAKE_DL_LIBS})
# The build's own module, where no ../lib beside the program has one.
target_compile_definitions(shadetree_io PRIVATE SHADETREE_OIIO_MODULE_PATH="$<TARGET_FILE:shadetree_oiio>")
add_dependencies(shadetree_io shadetree_oiio)
