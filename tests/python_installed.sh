#!/usr/bin/env bash
# Installs millsim from a build tree into a scratch prefix and checks that the installed
# Python package imports from there and finds the installed plugins (and no others).
#   python_installed.sh PYTHON BUILD_DIR PACKAGE_DIR_IN_PREFIX
set -euo pipefail
python=$1
build_dir=$2
package_dir=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/millsim_python.XXXXXX")
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cd "$work" # not the build tree
env -u MILLSIM_PLUGIN_PATH PYTHONPATH="$work/prefix/$package_dir" "$python" - "$work/prefix" <<'PY'
import os, sys
import millsim
prefix = os.path.realpath(sys.argv[1])
assert os.path.realpath(millsim.__file__).startswith(prefix), millsim.__file__
plugins = os.path.join(prefix, "lib", "millsim", "plugins")
assert millsim.plugin_search_path() == [plugins], millsim.plugin_search_path()
resolved = millsim.Scene.standard().check()  # loads the law and the liner from there
print(f"installed millsim imports from {prefix}, finds its plugins in {plugins}; "
      f"standard scene: {resolved['contact']['law']}, {resolved['liner']['geometry']}")
PY
