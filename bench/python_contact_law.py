#!/usr/bin/env python3
"""The cost of a contact law written in NumPy against the same law in C++: one scene run with
plugins/linear_spring_dashpot and with examples/python/numpy_linear_law.py, alternately,
`--repeats` times each; prints the medians of wall time, time per step and particle-steps
per second, then the cost per contact-batch call (the engine calls a law twice per step: its
ball-ball batch and its ball-liner batch) split into the law's NumPy body and the host's
side (the GIL, the views, the call).

usage: PYTHONPATH=build/python bench/python_contact_law.py [--scene FILE] [--repeats N]
           [--settle-time S] [--revolutions N]
(defaults: tests/scenes/small_mill.toml, 3 repeats, its own settle time, 2 revolutions; the
standard scene, examples/scenes/standard.toml, takes about a minute per NumPy run)
"""
import argparse
import statistics
import sys
import time
from pathlib import Path

import millsim

SOURCE = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(SOURCE / "examples" / "python"))
import numpy_linear_law  # noqa: E402


def run(scene_file, law, args):
    scene = millsim.Scene.from_file(scene_file).set("contact.law", law)
    scene.set("run.settle_revolutions", 0).set("run.revolutions", args.revolutions)
    if args.settle_time is not None:
        scene.set("run.settle_time", args.settle_time)
    start = time.perf_counter()
    result = millsim.run(scene)
    return time.perf_counter() - start, result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=str(SOURCE / "tests" / "scenes" / "small_mill.toml"))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--settle-time", type=float, default=None)
    parser.add_argument("--revolutions", type=int, default=2)
    args = parser.parse_args()

    numpy_law = numpy_linear_law.register()
    laws = {"C++ linear_spring_dashpot": "linear_spring_dashpot", "NumPy " + numpy_law: numpy_law}
    walls = {label: [] for label in laws}
    results = {}
    for _ in range(args.repeats):
        for label, law in laws.items():
            wall, results[label] = run(args.scene, law, args)
            walls[label].append(wall)

    # One more NumPy run that times the law's own body and counts its calls.
    body = {"calls": 0, "seconds": 0.0}

    def timed(p, b):
        start = time.perf_counter()
        numpy_linear_law.evaluate(p, b)
        body["seconds"] += time.perf_counter() - start
        body["calls"] += 1
    millsim.register_contact_law("numpy_timed", numpy_linear_law.PARAMETERS,
                                 numpy_linear_law.HISTORY, evaluate=timed,
                                 prepare=numpy_linear_law.prepare,
                                 time_scales=numpy_linear_law.time_scales)
    timed_wall, _ = run(args.scene, "numpy_timed", args)

    print(f"scene {args.scene}: {args.repeats} runs per law, alternately; medians")
    per_step = {}
    for label in laws:
        r = results[label]
        wall = statistics.median(walls[label])
        per_step[label] = wall / r.steps
        print(f"  {label:36s} wall {wall:8.2f} s, {r.steps} steps, {r.balls} balls: "
              f"{1e3 * per_step[label]:.4f} ms per step, "
              f"{r.balls * r.steps / wall:.4g} particle-steps/s, power {r.power_kw:.4f} "
              f"+/- {r.power_kw_ci95:.4f} kW")
    cpp, npy = per_step.values()
    steps = results["NumPy " + numpy_law].steps
    calls = body["calls"]
    extra = (npy - cpp) * steps / calls  # wall time the Python law adds per batch call
    # From the timed run alone: its wall less the law's body less the C++ run's is the host's.
    inside = body["seconds"] / calls
    host = (timed_wall - body["seconds"] - cpp * steps) / calls
    print(f"  NumPy / C++ time per step: {npy / cpp:.1f}x")
    print(f"  per contact-batch call ({calls} calls, {calls / steps:.2f} per step): "
          f"{1e6 * extra:.1f} us added over C++ (medians); in one timed run: "
          f"{1e6 * inside:.1f} us in the NumPy body of evaluate(), {1e6 * host:.1f} us in the "
          f"host's side (GIL, 13 views, the call into Python)")


if __name__ == "__main__":
    main()
