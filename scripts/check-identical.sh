#!/usr/bin/env bash
# Byte-for-byte check that a change left the results alone: runs the standard scene, the Hertz
# scene, one scene per lifter shape and the worn liner (2 measured revolutions each) and a
# 2-case sweep, and compares each power.csv, and the sweep's results.csv without its wall-time
# column, with REF_DIR (laid out as /work/ref: NAME/power.csv, sweep2/out/results.csv).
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
        lifters_semicircular worn_liner)
for s in "${scenes[@]}"; do
  "$millsim" run "$root/examples/scenes/$s.toml" --set run.revolutions=2 --output "$work/$s" \
    >"$work/log" 2>&1 || { cat "$work/log" >&2; exit 2; }
done
mkdir -p "$work/sweep2"
cat >"$work/sweep2/study.toml" <<TOML
# Two-case sweep used as a byte-identity reference.
base = "$root/examples/scenes/standard.toml"
set = ["run.settle_revolutions=1", "run.revolutions=2"]

[[axis]]
key = "charge.filling"
values = [0.3, 0.4]
TOML
"$millsim" sweep "$work/sweep2/study.toml" --output "$work/sweep2/out" --jobs 1 >"$work/log" 2>&1 ||
  { cat "$work/log" >&2; exit 2; }

# results.csv without the columns that differ between two runs of the same code (wall time).
without_wall() {
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
keep = [i for i, name in enumerate(rows[0]) if "wall" not in name]
w = csv.writer(sys.stdout, lineterminator="\n")
for r in rows:
    w.writerow([r[i] for i in keep])
PY
}

files=()
for s in "${scenes[@]}"; do files+=("$s/power.csv"); done
files+=(sweep2/out/results.csv)
if (( make_ref )); then
  for f in "${files[@]}" sweep2/study.toml; do
    mkdir -p "$ref/$(dirname "$f")" && cp "$work/$f" "$ref/$f"
  done
  echo "reference written to $ref"
  exit 0
fi
status=0
for f in "${files[@]}"; do
  if [[ "$f" == *results.csv ]]; then
    same=0; cmp -s <(without_wall "$work/$f") <(without_wall "$ref/$f") && same=1
  else
    same=0; cmp -s "$work/$f" "$ref/$f" && same=1
  fi
  if (( same )); then echo "identical  $f"; else echo "DIFFERENT  $f"; status=1; fi
done
exit $status
