#!/usr/bin/env python3
"""Time to the standard scene's power within 2 % (95 % half-width), at the scene's own time
step and at twice it, run alternately seed by seed. Usage:

    bench/power_to_two_percent.py [--millsim build/bin/millsim] [--seeds 6] [--quick-step 2e-5]

Both variants stop with run.target_ci = 0.02. The quick one also takes the step given and
the data-driven warm-up (run.warm_up = "mser", no discarded turning revolutions). Prints,
per run, wall and CPU seconds, the revolutions counted and the power, then the medians and
the mean power difference of the two variants with its standard error: the step's effect on
the answer, measured rather than assumed. Wall times need an otherwise idle machine; CPU
times are the process's own and less sensitive to other load.
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "examples", "scenes", "standard.toml")


def run(millsim, seed, extra, out):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    cmd = [millsim, "run", SCENE, "--set", "run.target_ci=0.02", "--set", f"run.seed={seed}",
           "--output", out] + extra
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    counted = summary.get("warm_up", {}).get("counted_revolutions", summary.get("revolutions"))
    return {"wall": wall, "cpu": cpu, "kw": summary["power_kw"],
            "ci": summary["power_kw_ci95"], "counted": counted}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--millsim", default=os.path.join(ROOT, "build", "bin", "millsim"))
    parser.add_argument("--seeds", type=int, default=6)
    parser.add_argument("--quick-step", default="2e-5", help="the quick variant's step [s]")
    args = parser.parse_args()
    variants = {
        "scene's step": [],
        f"step {args.quick_step} s, mser": ["--set", f"run.time_step={args.quick_step}",
                                            "--set", "run.warm_up=mser",
                                            "--set", "run.settle_revolutions=0"],
    }
    results = {name: [] for name in variants}
    print(f"load average at the start: {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(1, args.seeds + 1):
            for name, extra in variants.items():
                r = run(args.millsim, seed, extra, os.path.join(tmp, f"{len(results[name])}{seed}"))
                results[name].append(r)
                print(f"seed {seed}  {name:<22} wall {r['wall']:6.2f} s  cpu {r['cpu']:6.2f} s  "
                      f"revolutions counted {r['counted']}  {r['kw']:.4f} +- {r['ci']:.4f} kW",
                      flush=True)
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")
    for name, rs in results.items():
        print(f"{name:<22} median wall {statistics.median(r['wall'] for r in rs):.2f} s, "
              f"median cpu {statistics.median(r['cpu'] for r in rs):.2f} s, "
              f"mean power {statistics.mean(r['kw'] for r in rs):.4f} kW")
    base, quick = results.values()
    diffs = [q["kw"] - b["kw"] for b, q in zip(base, quick)]
    if len(diffs) > 1:
        se = statistics.stdev(diffs) / len(diffs) ** 0.5
        mean_base = statistics.mean(r["kw"] for r in base)
        print(f"quick - scene's step: {statistics.mean(diffs):+.4f} +- {se:.4f} kW "
              f"({100 * statistics.mean(diffs) / mean_base:+.2f} +- {100 * se / mean_base:.2f} %, "
              f"mean +- standard error over {len(diffs)} seeds)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
