#!/usr/bin/env bash
# Installs what is missing, builds millsim warning-free (the build run.sh makes, so after it
# nothing is rebuilt) and runs every test through ctest.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh python3-vtk9 # VTK's Python reader, for the VTK output test
scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 900
