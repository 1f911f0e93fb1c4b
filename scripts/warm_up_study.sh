#!/bin/bash
# The data-driven warm-up (run.warm_up = "mser", no fixed turning revolutions) against a
# 15-revolution fixed warm-up, on the standard scene at 60 % and 90 % of critical speed,
# seeds 1-3, 10 revolutions each. Prints one row per run: power, its 95 % half-width, the
# revolutions counted, the simulated and the wall time.
# Usage: scripts/warm_up_study.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
millsim="${1:-build}/bin/millsim"
out="${2:-millsim-warm-up-study}"
mkdir -p "$out"
echo "rule,speed,seed,power_kw,ci95_kw,counted_revolutions,mser_revolutions,simulated_s,wall_s"
for speed in 0.6 0.9; do
  for seed in 1 2 3; do
    for rule in fixed mser; do
      dir="$out/${rule}_${speed}_${seed}"
      if [[ $rule == fixed ]]; then keys=(--set run.settle_revolutions=15)
      else keys=(--set run.settle_revolutions=0 --set run.warm_up=mser); fi
      "$millsim" run --set mill.critical_speed_fraction=$speed --set run.seed=$seed \
        --set run.revolutions=10 "${keys[@]}" -o "$dir" >"$dir.log" 2>&1
      python3 - "$dir/summary.json" "$rule" "$speed" "$seed" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
w = s["warm_up"]
print(",".join(sys.argv[2:5] + [f"{s['power_kw']:.4f}", f"{s['power_kw_ci95']:.4f}",
      str(w["counted_revolutions"]), str(w["mser_revolutions"]),
      f"{s['simulated_s']:.1f}", f"{s['wall_s']:.1f}"]))
PY
    done
  done
done
