#!/usr/bin/env bash
# Installs what is missing, builds millsim warning-free (the build run.sh makes, so after it
# nothing is rebuilt) and runs every test through ctest.
set -euo pipefail
cd "$(dirname "$0")"
# VTK's Python reader, for the VTK output test; pybind11 and NumPy for the Python module;
# matplotlib and nbconvert (with its kernel) to execute the notebooks
scripts/install-deps.sh python3-vtk9 pybind11-dev python3-dev python3-numpy \
  python3-matplotlib python3-nbconvert python3-ipykernel jupyter-notebook
scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 900
