#!/usr/bin/env bash
# Configures and builds millsim in build/ (Release, tests, warnings as errors). run.sh and
# test.sh both call it, with the same flags, so that the second of them finds everything built.
# Extra arguments go to CMake.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMILLSIM_BUILD_TESTS=ON \
  -DMILLSIM_WARNINGS_AS_ERRORS=ON "$@" >/dev/null
cmake --build build -j "$(nproc)"
