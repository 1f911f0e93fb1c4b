#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build-fuzz/ and fuzzes them for SECONDS in all
# (default 60): half on the scene reader (seeds in tests/fuzz/seeds), a quarter each on the
# liner profile reader (tests/fuzz/seeds_liner) and the checkpoint reader
# (tests/fuzz/seeds_checkpoint). Fails on any crash, leak or undefined behaviour; the
# reproducer is left in build-fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
scripts/install-deps.sh clang libclang-rt-14-dev
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMILLSIM_FUZZ=ON \
  -DMILLSIM_BUILD_TESTS=OFF -DMILLSIM_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzz_scene_reader fuzz_liner_profile fuzz_checkpoint
cd build-fuzz
fuzz() { # TARGET SECONDS SEEDS MAX_LEN
  mkdir -p "corpus/$1"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "bin/$1" -max_total_time="$2" -rss_limit_mb=2048 -max_len="$4" -print_final_stats=1 \
    "corpus/$1" "../tests/fuzz/$3"
}
fuzz fuzz_scene_reader $((seconds / 2)) seeds 4096
fuzz fuzz_liner_profile $((seconds / 4)) seeds_liner 4096
fuzz fuzz_checkpoint $((seconds - seconds / 2 - seconds / 4)) seeds_checkpoint 512
