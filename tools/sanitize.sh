#!/usr/bin/env bash
# The whole test suite again, built with AddressSanitizer (LeakSanitizer on)
# and UndefinedBehaviorSanitizer into build-asan/. Any report fails its test:
# undefined behaviour aborts, a leak makes the program exit non-zero.
# Programs keep their shared libraries loaded (SHADETREE_SANITIZE), so leaks
# are named; tools/lsan.supp may list leaks of libraries outside the project
# that are not ours to fix (docs/robustness.md).
set -euo pipefail
cd "$(dirname "$0")/.."
shared="${SHADETREE_SHARED_DIR:-$PWD/../shared}"
# vptr checks need RTTI in every polymorphic class, and glslang is built without it.
sanitizers="-fsanitize=address,undefined -fno-sanitize=vptr"
# -O1 with line tables: reports with file and line, in a build that fits CI's time.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADETREE_SHARED_DIR="$shared" -DSHADETREE_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$sanitizers -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers" > /dev/null
cmake --build build-asan
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-asan --output-on-failure -j2 --timeout 900
