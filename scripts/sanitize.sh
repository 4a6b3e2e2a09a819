#!/usr/bin/env bash
# Builds the twin with AddressSanitizer and UndefinedBehaviorSanitizer into build-asan/ and runs
# the test suite there (every label but the full catalog). Memory errors that the normal build
# survives by luck (a read of freed memory that still holds the right bytes) stop the test that
# hits them, with the stack of the access, the free and the allocation.
# About 20 min to build and 22 min to test on 2 cores, so CI does not run it: run it before a
# change to memory handling lands. Extra arguments go to ctest (e.g. -L sensors).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup_debian.sh  # the sanitizer runtimes come with gcc (build-essential)
# _GLIBCXX_ASSERTIONS checks the bounds of std::vector::operator[] and friends, which ASan misses
# where an index runs past size() but stays inside capacity().
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -D_GLIBCXX_ASSERTIONS"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build-asan -j"$(nproc)"
# Leaks are not checked: Mesa's llvmpipe keeps its JIT and driver state until exit.
export ASAN_OPTIONS="detect_leaks=0:halt_on_error=1:detect_stack_use_after_return=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
cd build-asan && ctest --output-on-failure -j"$(nproc)" -LE "^catalog$" --timeout 1500 "$@"
