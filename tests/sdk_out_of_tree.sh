#!/usr/bin/env bash
# Installs millsim from a build tree into a scratch prefix, builds examples/plugin-template
# against the installed CMake package, and runs the template's scene with the resulting
# plugin through the millsim of the build tree (which is not rebuilt).
#   sdk_out_of_tree.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1
build_dir=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/millsim_sdk.XXXXXX")
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
for header in plugin_api.h sdk.hpp sdk_vec3.hpp sdk_liner.hpp sdk_contact.hpp; do
  test -f "$work/prefix/include/millsim/$header" || { echo "not installed: $header"; exit 1; }
done

cmake -S "$source_dir/examples/plugin-template" -B "$work/build" \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
# Without a build type the package makes it Release.
grep -q "^CMAKE_BUILD_TYPE:STRING=Release" "$work/build/CMakeCache.txt" ||
  { echo "the template does not build Release by default"; exit 1; }
cmake --build "$work/build" >/dev/null
plugin_dir="$work/build/plugins"
test -f "$plugin_dir/linear_cohesion.so" || { echo "no plugin built"; exit 1; }

# The conformance suite passes the template, given as a file and by name.
"$work/prefix/bin/millsim" plugin test "$plugin_dir/linear_cohesion.so"
MILLSIM_PLUGIN_PATH="$plugin_dir" "$build_dir/bin/millsim" plugin test linear_cohesion >/dev/null

# Found through MILLSIM_PLUGIN_PATH: a full (short) run.
MILLSIM_PLUGIN_PATH="$plugin_dir" "$build_dir/bin/millsim" run \
  "$source_dir/examples/plugin-template/scene.toml" --output "$work/out"
grep -q '"power_kw"' "$work/out/summary.json"
grep -q 'linear_cohesion' "$work/out/summary.json"

# Found through [plugins] paths.
checked=$("$build_dir/bin/millsim" check "$source_dir/examples/plugin-template/scene.toml" \
  --set "plugins.paths=[\"$plugin_dir\"]")
grep -q "ball-ball law: linear_cohesion (.*/linear_cohesion.so)" <<<"$checked"
echo "out-of-tree plugin built and run"
