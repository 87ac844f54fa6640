# Sourced by tools/fuzz.sh and tools/sanitize.sh: configures build-asan/, the
# one clang build that serves both the libFuzzer targets and the whole suite
# under AddressSanitizer (LeakSanitizer on) and UndefinedBehaviorSanitizer.
# One build instead of two saves CI a second compile of the project.
# docs/robustness.md.
shared="${SHADETREE_SHARED_DIR:-$PWD/../shared}"
# fuzzer-no-link adds the coverage counters libFuzzer reads; programs that are
# not fuzzers find weak stand-ins for them in the sanitizer runtime.
# vptr checks need RTTI in every polymorphic class, and glslang is built without it.
sanitizers="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr"
# A folder made by another compiler is made anew: CMake would reset it and drop these flags.
if [ -f build-asan/CMakeCache.txt ] && ! grep -q '^CMAKE_CXX_COMPILER:.*clang++' build-asan/CMakeCache.txt; then
  rm -rf build-asan
fi
# -O1 with line tables: reports with file and line, in a build that fits CI's time.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSHADETREE_SHARED_DIR="$shared" -DSHADETREE_SANITIZE=ON -DSHADETREE_FUZZ=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$sanitizers -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
