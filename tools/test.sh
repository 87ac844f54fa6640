#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite: the plain
# suite, then the fuzzers for a bounded time, then the suite again under the
# address, leak and undefined-behaviour sanitizers (docs/robustness.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
# A failing suite ends its log with what failed (tools/failure_digest.py).
ctest --test-dir build --output-on-failure -j2 --timeout 300 || { rc=$?; python3 tools/failure_digest.py build; exit $rc; }
bash tools/fuzz.sh
bash tools/sanitize.sh
