#!/usr/bin/env bash
# Builds millsim with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ and runs
# the test suite there. Excluded, both covered by ./test.sh: the long paper-mill test, and the
# MPI test (OpenMPI's own start-up allocations, in its unloaded components, are reported as
# leaks that no suppression can name). The Python module is not built (an instrumented
# extension cannot load into the uninstrumented python3), so its tests report as skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMILLSIM_SANITIZE=ON \
  -DMILLSIM_BUILD_TESTS=ON -DMILLSIM_BUILD_BENCH=OFF -DMILLSIM_WARNINGS_AS_ERRORS=ON \
  -DMILLSIM_WITH_PYTHON=OFF >/dev/null
cmake --build build-asan -j "$(nproc)"
cd build-asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$PWD/../tests/lsan.supp \
  ctest --output-on-failure -j "$(nproc)" -E "PaperMill|MpiRanks" --timeout 900
