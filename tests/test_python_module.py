#!/usr/bin/env python3
"""The Python module millsim against the CLI of the same build.

usage: test_python_module.py MILLSIM_CLI SOURCE_DIR WORK_DIR   (PYTHONPATH=build/python)
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import tomllib
import unittest
from pathlib import Path

import numpy as np

import millsim

CLI, SOURCE, WORK = (Path(a).resolve() for a in sys.argv[1:4])
STANDARD = SOURCE / "examples" / "scenes" / "standard.toml"
SMALL = SOURCE / "tests" / "scenes" / "small_mill.toml"


def fresh(name):
    d = WORK / name
    shutil.rmtree(d, ignore_errors=True)
    return d


class StandardScene(unittest.TestCase):
    """One run of the standard scene (2 measured revolutions) from Python and from the CLI."""

    @classmethod
    def setUpClass(cls):
        cls.cli_dir, cls.py_dir = fresh("cli_standard"), fresh("py_standard")
        subprocess.run([CLI, "run", STANDARD, "--set", "run.revolutions=2", "--output",
                        cls.cli_dir], check=True, capture_output=True)
        cls.calls = []
        scene = millsim.Scene.from_file(STANDARD).set("run.revolutions", 2)
        cls.result = millsim.run(scene, output=cls.py_dir,
                                 progress=lambda **p: cls.calls.append(p))

    def test_power_csv_is_byte_identical_to_the_cli(self):
        self.assertEqual((self.py_dir / "power.csv").read_bytes(),
                         (self.cli_dir / "power.csv").read_bytes())

    def test_result_mirrors_summary_json(self):
        summary = json.loads((self.cli_dir / "summary.json").read_text())
        for key in ("power_kw", "power_kw_ci95", "power_torque_kw", "slice_power_w", "balls",
                    "steps", "simulated_s", "mill_diameter_m", "filling", "complete"):
            self.assertEqual(getattr(self.result, key), summary[key], key)

    def test_revolution_table_is_power_csv(self):
        csv = np.genfromtxt(self.cli_dir / "power.csv", delimiter=",", names=True)
        table = self.result.revolutions
        self.assertEqual(table.dtype.names, csv.dtype.names)
        self.assertEqual(len(table), 2 + 2)  # settle_revolutions + revolutions
        for name in table.dtype.names:  # the CSV holds 10 significant digits
            np.testing.assert_allclose(table[name].astype(float), csv[name], rtol=1e-9,
                                       err_msg=name)
        self.assertEqual(table["measured"].tolist(), [False, False, True, True])
        # Each row's split by pair class and by mode adds up to its dissipation.
        total = table["slice_dissipation_w"]
        for parts in (("ball_ball_w", "ball_shell_w", "ball_lifter_w"),
                      ("normal_damping_w", "tangential_damping_w", "friction_slip_w")):
            np.testing.assert_allclose(sum(table[c] for c in parts), total, rtol=1e-12)
        # The summary's power is the mean over the measured revolutions' eighths, which differs
        # from the mean of their rows only by the eighths' slightly unequal durations.
        kw = table["mill_power_kw"][table["measured"]]
        self.assertAlmostEqual(kw.mean(), self.result.power_kw, delta=1e-4 * kw.mean())

    def test_ball_arrays_have_shapes_and_units(self):
        b, n = self.result.state, self.result.balls
        self.assertEqual(b.position.shape, (n, 2))
        self.assertEqual(b.velocity.shape, (n, 2))
        self.assertEqual(b.spin.shape, (n,))
        # radii [m] are half the scene's diameters, each size present
        sizes = {d / 2 for d, _ in tomllib.loads(STANDARD.read_text())["charge"]["sizes"]}
        self.assertEqual(set(np.round(b.radius, 12)), {round(r, 12) for r in sizes})
        # every ball inside the shell (radius 0.381 m) with its whole disc
        reach = np.hypot(b.position[:, 0], b.position[:, 1]) + b.radius
        self.assertLessEqual(reach.max(), 0.381 * (1 + 1e-3))
        # mass [kg] of a steel sphere of that radius
        np.testing.assert_allclose(b.mass, 7850.0 * 4 / 3 * np.pi * b.radius ** 3, rtol=1e-12)

    def test_progress_is_called_with_growing_time(self):
        self.assertGreater(len(self.calls), 0)
        times = [c["time_s"] for c in self.calls]
        self.assertEqual(times, sorted(times))
        self.assertLessEqual(times[-1], self.calls[0]["end_time_s"])
        self.assertEqual({c["end_time_s"] for c in self.calls}, {self.calls[0]["end_time_s"]})


class Scenes(unittest.TestCase):
    def test_bad_key_names_file_line_and_key_as_the_cli_does(self):
        text = STANDARD.read_text().replace("filling = 0.35", "filing = 0.35")
        bad = fresh("bad_key")
        bad.mkdir(parents=True)
        path = bad / "bad.toml"
        path.write_text(text)
        line = 1 + text.splitlines().index(next(l for l in text.splitlines()
                                                if l.startswith("filing")))
        with self.assertRaises(millsim.SceneError) as caught:
            millsim.Scene.from_file(path).check()
        e = caught.exception
        self.assertIsInstance(e, ValueError)
        self.assertEqual((e.file, e.line, e.key), (str(path), line, "charge.filing"))
        self.assertIn(f"{path}:{line}:", str(e))
        self.assertIn("charge.filing", str(e))
        self.assertIn("did you mean 'filling'", str(e))
        cli = subprocess.run([CLI, "check", path], capture_output=True, text=True)
        self.assertEqual(cli.returncode, 2)
        self.assertIn(str(e), cli.stderr)

    def test_from_dict_and_set_resolve_as_the_file_and_set_do(self):
        tables = tomllib.loads(STANDARD.read_text())
        from_dict = millsim.Scene.from_dict(tables).set("charge.filling", 0.4).check()
        from_file = millsim.Scene.from_file(STANDARD).set("charge.filling", 0.4).check()
        self.assertEqual(from_dict, from_file)
        self.assertEqual(from_dict["charge"]["filling"], 0.4)
        # a later set replaces the earlier one
        s = millsim.Scene.from_file(STANDARD).set("charge.filling", 0.5).set("charge.filling", 0.3)
        self.assertEqual(s.check()["charge"]["filling"], 0.3)

    def test_a_scene_file_is_read_once(self):
        d = fresh("read_once")
        d.mkdir(parents=True)
        path = d / "scene.toml"
        shutil.copy(STANDARD, path)
        scene = millsim.Scene.from_file(path)
        path.unlink()
        self.assertEqual(scene.check(), millsim.Scene.from_file(STANDARD).check())

    def test_a_bad_value_set_names_the_key(self):
        with self.assertRaises(millsim.SceneError) as caught:
            millsim.Scene.from_file(STANDARD).set("charge.filling", 2.0).check()
        self.assertEqual(caught.exception.key, "charge.filling")
        with self.assertRaises(TypeError):
            millsim.Scene.from_dict({"mill": {"diameter": object()}})


class Sweep(unittest.TestCase):
    def test_sweep_table_is_the_cli_results_csv(self):
        work = fresh("sweep")
        work.mkdir(parents=True)
        study = work / "study.toml"
        study.write_text(f'base = "{SMALL}"\n[[axis]]\nkey = "charge.filling"\n'
                         'values = [0.25, 0.35]\n')
        subprocess.run([CLI, "sweep", study, "--output", work / "cli", "--jobs", "2"],
                       check=True, capture_output=True)
        table = millsim.sweep(study, output=work / "py", jobs=2)
        with open(work / "cli" / "results.csv", newline="") as f:
            header, *rows = list(csv.reader(f))
        self.assertEqual(list(table.dtype.names), header)
        self.assertEqual(len(table), len(rows))
        np.testing.assert_array_equal(table["charge.filling"], [0.25, 0.35])
        for j, name in enumerate(header):
            if "wall" in name:  # wall time differs between two runs of the same code
                continue
            cells = [r[j] for r in rows]
            expected = cells if table.dtype[name].kind == "U" else [float(c) for c in cells]
            self.assertEqual(table[name].tolist(), expected, name)
        # without an output directory: a temporary one, the same figures
        again = millsim.sweep(study, jobs=1)
        np.testing.assert_array_equal(again["power_kw"], table["power_kw"])


class Interrupt(unittest.TestCase):
    def test_ctrl_c_stops_cleanly_and_resume_completes_identically(self):
        whole, split = fresh("small_whole"), fresh("small_split")
        millsim.run(SMALL, output=whole)
        # SIGINT from another thread once the run is under way (the engine holds no GIL), as
        # Ctrl-C would send it
        started = threading.Event()

        def interrupt():
            started.wait()
            os.kill(os.getpid(), signal.SIGINT)

        thread = threading.Thread(target=interrupt)
        thread.start()
        with self.assertRaises(KeyboardInterrupt):
            millsim.run(SMALL, output=split, progress=lambda **p: started.set())
        thread.join()
        summary = json.loads((split / "summary.json").read_text())
        self.assertFalse(summary["complete"])
        self.assertTrue((split / "checkpoint.bin").exists())
        resumed = millsim.run(SMALL, output=split, resume=True)
        self.assertTrue(resumed.complete)
        self.assertEqual((split / "power.csv").read_bytes(), (whole / "power.csv").read_bytes())
        self.assertFalse((split / "checkpoint.bin").exists())


class StatesAndObservers(unittest.TestCase):
    """The charge at chosen times and the observers' files as arrays, on the small mill."""

    @classmethod
    def setUpClass(cls):
        cls.whole = millsim.run(SMALL)
        cls.dt = tomllib.loads(SMALL.read_text())["run"]["time_step"]
        scene = millsim.Scene.from_file(SMALL)
        for key in ("impact_spectra", "wear_map", "charge_profile"):
            scene.set(f"output.{key}", True)
        # the second time falls within the run's last step: the state there is the final one
        cls.times = [0.1, cls.whole.simulated_s - 0.5 * cls.dt, cls.whole.simulated_s + 1.0]
        cls.observed = millsim.run(scene, state_times=cls.times)

    def test_states_are_taken_at_the_first_step_at_or_after_each_time(self):
        states = self.observed.states
        self.assertEqual(len(states), 2)  # the last time lies after the run's end
        for state, t in zip(states, self.times):
            self.assertGreaterEqual(state.time_s, t)
            self.assertLess(state.time_s, t + self.dt * (1 + 1e-9))
        # the observers change nothing in the run: the state at the last step is the final one
        np.testing.assert_array_equal(states[1].position, self.whole.state.position)
        np.testing.assert_array_equal(states[1].spin, self.whole.state.spin)
        self.assertFalse(np.array_equal(states[0].position, states[1].position))

    def test_bad_state_times_are_refused(self):
        for times in ([0.2, 0.1], [-1.0], [float("nan")]):
            with self.assertRaises(ValueError):
                millsim.run(SMALL, state_times=times)

    def test_impact_spectra_sum_to_the_summary(self):
        spectra = self.observed.observers["impact_spectra"]
        summary = self.observed.summary["observers"]["impact_spectra"]
        for pair in ("ball_ball", "ball_shell", "ball_lifter"):
            rows = spectra[(spectra["pair_class"] == pair) & (spectra["spectrum"] == "energy_j")]
            self.assertGreater(len(rows), 0)
            self.assertAlmostEqual(rows["power_w"].sum(), summary[pair]["power_w"],
                                   delta=1e-8 * summary[pair]["power_w"])

    def test_wear_map_and_occupancy_have_their_csv_columns(self):
        wear = self.observed.observers["wear_map"]
        self.assertIn("intensity_w_per_m2", wear.dtype.names)
        self.assertTrue((wear["normal_w"] >= 0).all())
        occupancy = self.observed.observers["charge_profile"]["occupancy"]
        self.assertTrue(((occupancy >= 0) & (occupancy <= 1)).all())
        self.assertGreater(occupancy.max(), 0.5)  # the bed's core is densely packed

    def test_a_slab_refuses_state_times_before_running(self):
        slab = SOURCE / "examples" / "scenes" / "standard_slab_3d.toml"
        with self.assertRaisesRegex(ValueError, "slab_3d"):
            millsim.run(slab, state_times=[0.1])

    def test_a_run_without_observers_has_none(self):
        self.assertEqual(self.whole.observers, {})

    def test_a_2d_wear_map_has_no_end_walls(self):
        self.assertEqual(set(self.observed.observers),
                         {"impact_spectra", "wear_map", "charge_profile"})

    def test_revolutions_frame_is_the_table_or_says_what_is_missing(self):
        try:
            import pandas  # noqa: F401
        except ImportError:
            with self.assertRaisesRegex(ImportError, "pandas"):
                self.whole.revolutions_frame()
            return
        frame = self.whole.revolutions_frame()
        self.assertEqual(list(frame.columns), list(self.whole.revolutions.dtype.names))


class WholeMillEndWalls(unittest.TestCase):
    """A whole mill's wear map comes with its end walls' files, by radius and by angle, each
    loaded as an array (a 2D run's has neither: StatesAndObservers)."""

    def test_end_wall_wear_by_radius_and_by_angle_hold_the_same_power(self):
        scene = millsim.Scene.from_file(SOURCE / "tests" / "scenes" / "small_mill_3d.toml")
        for key, value in (("output.wear_map", True), ("mill.diameter", 0.15),
                           ("charge.filling", 0.2), ("run.settle_time", 0.15)):
            scene.set(key, value)
        out = fresh("py_mill_3d_end_walls")
        observers = millsim.run(scene, output=out).observers
        self.assertEqual(set(observers), {"wear_map", "end_wall_wear", "end_wall_wear_by_angle"})
        rings, sectors = observers["end_wall_wear"], observers["end_wall_wear_by_angle"]
        self.assertIn("r1_m", rings.dtype.names)
        self.assertIn("theta1_deg", sectors.dtype.names)
        self.assertAlmostEqual(sectors["theta1_deg"].max(), 360.0, delta=1e-9)
        for wall in (0, 1):
            radial = (rings["normal_w"] + rings["shear_w"])[rings["wall"] == wall].sum()
            angular = (sectors["normal_w"] + sectors["shear_w"])[sectors["wall"] == wall].sum()
            self.assertGreater(radial, 0.0)
            self.assertAlmostEqual(angular, radial, delta=1e-6 * radial)
        # the array is the file, read here independently
        with open(out / "end_wall_wear_by_angle.csv", newline="") as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        self.assertEqual(len(rows), len(sectors))
        self.assertEqual([float(r["normal_w"]) for r in rows], list(sectors["normal_w"]))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
