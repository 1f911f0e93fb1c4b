#!/usr/bin/env bash
# Builds the libFuzzer target of the scene reader with clang in build-fuzz/ and fuzzes it for
# SECONDS (default 60) from the seed corpus in tests/fuzz/seeds. Fails on any crash, leak or
# undefined behaviour; the reproducer is left in build-fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
scripts/install-deps.sh clang libclang-rt-14-dev
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMILLSIM_FUZZ=ON \
  -DMILLSIM_BUILD_TESTS=OFF -DMILLSIM_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzz_scene_reader
corpus=build-fuzz/corpus
mkdir -p "$corpus"
cd build-fuzz
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  bin/fuzz_scene_reader -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=4096 \
  -print_final_stats=1 corpus ../tests/fuzz/seeds
