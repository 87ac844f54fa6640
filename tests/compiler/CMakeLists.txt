# One GoogleTest program per compiler phase (tests/compiler mirrors compiler/).
# The prelude test compiles GLSL with it (glslang-tools, from tools/install_deps.sh).
find_program(GLSLANG_VALIDATOR glslangValidator)
# The cases test checks each case's output with LLVM's FileCheck (llvm-14-tools).
find_program(SHADETREE_FILECHECK NAMES FileCheck FileCheck-15 FileCheck-14
             HINTS /usr/lib/llvm-15/bin /usr/lib/llvm-14/bin)
if(NOT SHADETREE_FILECHECK)
  message(FATAL_ERROR "LLVM's FileCheck was not found: tests/compiler/cases_test needs it. "
                      "Install Debian's llvm-14-tools (tools/install_deps.sh does), or pass "
                      "-DSHADETREE_FILECHECK=/path/to/FileCheck.")
endif()
file(GLOB COMPILER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${COMPILER_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE shadetree_compiler shadetree_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SHADETREE_SHARED_DIR="${SHADETREE_SHARED_DIR}"
    SHADETREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADETREE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
    SHADETREE_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endforeach()
target_compile_definitions(cases_test PRIVATE SHADETREE_FILECHECK="${SHADETREE_FILECHECK}")
