cmake_minimum_required(VERSION 3.25)
project(Shadetree LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SHADETREE_BUILD_TESTS "Build the test suite" ON)
# libFuzzer programs (clang; tools/fuzz.sh): configure with -fsanitize=fuzzer-no-link,address,undefined.
option(SHADETREE_FUZZ "Build the libFuzzer targets" OFF)

find_package(Boost 1.74 REQUIRED COMPONENTS wave)

add_compile_options(-Wall -Wextra)

# A sanitizer build (tools/sanitize.sh gives the flags): every program keeps
# its shared libraries loaded (tests/support/keep_libraries_loaded.cpp).
option(SHADETREE_SANITIZE "This is a sanitizer build" OFF)
if(SHADETREE_SANITIZE)
  add_library(shadetree_keep_libraries_loaded OBJECT tests/support/keep_libraries_loaded.cpp)
  link_libraries(shadetree_keep_libraries_loaded)
endif()

# The folder beside the project with the reference scenes (tests and benchmarks).
set(SHADETREE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared folder with refscenes/")

add_subdirectory(glsl_prelude)
add_subdirectory(compiler)
add_subdirectory(runtime)
add_subdirectory(tools/sl2glsl)
add_subdirectory(tools/slrender)
add_subdirectory(tools/slview)
add_subdirectory(bench)

if(SHADETREE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
