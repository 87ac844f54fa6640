#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (address and undefined-behaviour
# sanitizers on) into build-asan/ (tools/sanitizer_build.sh) and runs each for
# FUZZ_SECONDS (60) from seeds: the project's shaders and scenes and the
# inputs found before. An input that crashes, hangs (over 10 s) or breaks a
# property is written to tests/fuzz/regressions/<target>/ and fails the run;
# committed there, it is a regression test of the plain suite
# (fuzz_regression_test).
# docs/robustness.md.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-60}"
source tools/sanitizer_build.sh
cmake --build build-asan --target fuzz_compiler fuzz_rib fuzz_gltf

seed() {  # seed TARGET FOLDER... : the corpus starts from these files and what was found
  local target="$1"; shift
  local corpus="build-asan/corpus/$target"
  mkdir -p "$corpus"
  for dir in "$@" "tests/fuzz/regressions/$target"; do
    [ -d "$dir" ] && find "$dir" -maxdepth 1 -type f -exec cp {} "$corpus/" \;
  done
  echo "$corpus"
}
status=0
mkdir -p tests/fuzz/regressions/compiler tests/fuzz/regressions/rib tests/fuzz/regressions/gltf  # where found inputs go
run() {  # run TARGET CORPUS
  local target="$1" corpus="$2"
  echo "fuzz: $target for $seconds s from $(ls "$corpus" | wc -l) seeds"
  if ! ASAN_OPTIONS=detect_leaks=1 "build-asan/bin/fuzz_$target" "$corpus" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 -artifact_prefix="tests/fuzz/regressions/$target/" \
      > "build-asan/fuzz_$target.log" 2>&1; then
    tail -n 60 "build-asan/fuzz_$target.log"
    echo "fuzz: $target found an input that fails; it is in tests/fuzz/regressions/$target/"
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::new_units_added" "build-asan/fuzz_$target.log" | sed "s/^/fuzz: $target: /"
  fi
}
run compiler "$(seed compiler shaders "$shared/refscenes/shaders" tests/compiler/corpus)"
run rib "$(seed rib assets tests/render/data "$shared/refscenes/scenes")"
run gltf "$(seed gltf assets)"
exit $status
