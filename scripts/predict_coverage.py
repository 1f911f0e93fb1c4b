#!/usr/bin/env python3
"""Coverage of millsim predict's 90 % band, on synthetic truths made by millsim itself.

usage: scripts/predict_coverage.py [BUILD_DIR] [--repetitions 40] [--samples 19] [--jobs 2]

Each repetition predicts the small test mill (tests/scenes/small_mill.toml) with friction,
restitution and filling uncertain, from a design seed of its own, then makes a "measured"
power: one run at hidden input values drawn from the same distributions, with a run.seed no
sample uses. It prints, per repetition, the band and the truth, and at the end the share of
truths inside their band with its 95 % (Wilson) interval. With 19 samples the band's ranks
are whole (0.05 x 20 = 1), so the expected coverage is exactly 90 %.
"""
import argparse
import json
import math
import random
import subprocess
import sys
import tempfile
from pathlib import Path

root = Path(__file__).resolve().parent.parent
parser = argparse.ArgumentParser()
parser.add_argument("build", nargs="?", default=str(root / "build"))
parser.add_argument("--repetitions", type=int, default=40)
parser.add_argument("--samples", type=int, default=19)
parser.add_argument("--jobs", type=int, default=2)
args = parser.parse_args()
millsim = str(Path(args.build) / "bin" / "millsim")

inputs = {"contact.friction": (0.2, 0.8), "contact.restitution": (0.3, 0.7),
          "charge.filling": (0.25, 0.40)}
work = Path(tempfile.mkdtemp(prefix="millsim_coverage_"))
scene = work / "scene.toml"
scene.write_text((root / "tests/scenes/small_mill.toml").read_text() + "\n[uncertain]\n" +
                 "".join(f'"{k}" = {{ uniform = [{lo}, {hi}] }}\n' for k, (lo, hi) in inputs.items()))

covered = 0
for r in range(1, args.repetitions + 1):
    out = work / f"predict{r}"
    subprocess.run([millsim, "predict", str(scene), "--samples", str(args.samples), "--jobs",
                    str(args.jobs), "--seed", str(1000 * r), "--output", str(out)],
                   check=True, capture_output=True)
    band = json.loads((out / "prediction.json").read_text())["band_kw"]
    hidden = random.Random(r)
    sets = [f"{k}={hidden.uniform(lo, hi)!r}" for k, (lo, hi) in inputs.items()]
    truth_dir = work / f"truth{r}"
    command = [millsim, "run", str(scene), "--output", str(truth_dir),
               "--set", f"run.seed={10**9 + r}"]
    for s in sets:
        command += ["--set", s]
    subprocess.run(command, check=True, capture_output=True)
    truth = json.loads((truth_dir / "summary.json").read_text())["power_kw"]
    inside = band[0] <= truth <= band[1]
    covered += inside
    print(f"{r:3d}  band [{band[0]:.5f}, {band[1]:.5f}] kW  truth {truth:.5f} kW  "
          f"{'inside' if inside else 'OUTSIDE'}", flush=True)

n, p, z = args.repetitions, covered / args.repetitions, 1.96
centre = (p + z * z / (2 * n)) / (1 + z * z / n)
half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
print(f"coverage {covered}/{n} = {p:.3f} (95 % interval {centre - half:.3f}-{centre + half:.3f}); "
      f"expected 0.900 at {args.samples} samples")
