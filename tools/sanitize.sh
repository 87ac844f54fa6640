#!/usr/bin/env bash
# The whole test suite again, built with clang, AddressSanitizer (LeakSanitizer
# on) and UndefinedBehaviorSanitizer into build-asan/ (tools/sanitizer_build.sh).
# Any report fails its test: undefined behaviour aborts, a leak makes the
# program exit non-zero.
# Programs keep their shared libraries loaded (SHADETREE_SANITIZE), so leaks
# are named; tools/lsan.supp may list leaks of libraries outside the project
# that are not ours to fix (docs/robustness.md).
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/sanitizer_build.sh
cmake --build build-asan
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-asan --output-on-failure -j2 --timeout 900 || { rc=$?; python3 tools/failure_digest.py build-asan; exit $rc; }
