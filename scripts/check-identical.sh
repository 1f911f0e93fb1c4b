#!/usr/bin/env bash
# Byte-for-byte check that a change left the results alone: runs the standard scene, the Hertz
# scene, one scene per lifter shape (2 revolutions each, none discarded) and a 2-case sweep,
# and compares each power.csv (and the sweep's results.csv, without its wall-time column)
# with REF_DIR.
#
#   scripts/check-identical.sh REF_DIR [BUILD_DIR]           compare (exit 1 on a difference)
#   scripts/check-identical.sh --make REF_DIR [BUILD_DIR]    write REF_DIR from BUILD_DIR
#
# BUILD_DIR (default build/) holds bin/millsim and lib/millsim/plugins.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
make_ref=0
if [[ "${1:-}" == "--make" ]]; then make_ref=1; shift; fi
[[ $# -ge 1 ]] || { echo "usage: $0 [--make] REF_DIR [BUILD_DIR]" >&2; exit 2; }
ref="$(mkdir -p "$1" && cd "$1" && pwd)"
millsim="$(cd "${2:-$root/build}" && pwd)/bin/millsim"
[[ -x "$millsim" ]] || { echo "$0: no $millsim" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

scenes=(standard standard_hertz lifters_rectangular lifters_trapezoidal lifters_triangular
        lifters_semicircular)
short=(--set run.settle_revolutions=0 --set run.revolutions=2)
for s in "${scenes[@]}"; do
  "$millsim" run "$root/examples/scenes/$s.toml" "${short[@]}" --output "$work/$s" >"$work/log" 2>&1 ||
    { cat "$work/log" >&2; exit 2; }
done
cat >"$work/sweep.toml" <<TOML
base = "$root/examples/scenes/standard.toml"
set = ["run.settle_revolutions=0", "run.revolutions=2"]
[[axis]]
key = "contact.friction"
values = [0.3, 0.5]
TOML
"$millsim" sweep "$work/sweep.toml" --output "$work/sweep" --jobs 1 >"$work/log" 2>&1 ||
  { cat "$work/log" >&2; exit 2; }
# wall_s is the only column that may differ between two runs of the same code.
python3 - "$work/sweep/results.csv" >"$work/sweep/results_no_wall.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
keep = [i for i, name in enumerate(rows[0]) if "wall" not in name]
w = csv.writer(sys.stdout, lineterminator="\n")
for r in rows:
    w.writerow([r[i] for i in keep])
PY

files=()
for s in "${scenes[@]}"; do files+=("$s/power.csv"); done
files+=(sweep/results_no_wall.csv)
status=0
for f in "${files[@]}"; do
  if (( make_ref )); then
    mkdir -p "$ref/$(dirname "$f")" && cp "$work/$f" "$ref/$f"
  elif cmp -s "$work/$f" "$ref/$f"; then
    echo "identical  $f"
  else
    echo "DIFFERENT  $f"; status=1
  fi
done
(( make_ref )) && echo "reference written to $ref"
exit $status
