#!/usr/bin/env python3
"""Contact laws written in Python (millsim.register_contact_law) against the C++ plugins.

usage: test_python_contact_law.py SOURCE_DIR   (PYTHONPATH=build/python)
"""
import math
import sys
import traceback
import unittest
from pathlib import Path

import numpy as np

import millsim

SOURCE = Path(sys.argv[1]).resolve()
sys.path.insert(0, str(SOURCE / "examples" / "python"))
import numpy_linear_law  # noqa: E402

STANDARD = SOURCE / "examples" / "scenes" / "standard.toml"
SMALL = SOURCE / "tests" / "scenes" / "small_mill.toml"
NUMPY_LAW = numpy_linear_law.register()
CPP_LAW = "linear_spring_dashpot"


def scene(law, path=STANDARD):
    return millsim.Scene.from_file(path).set("contact.law", law)


def linear_law_with(name, evaluate):
    """The NumPy linear law's specs and time scales with another evaluate()."""
    millsim.register_contact_law(name, numpy_linear_law.PARAMETERS, numpy_linear_law.HISTORY,
                                 evaluate=evaluate, prepare=numpy_linear_law.prepare,
                                 time_scales=numpy_linear_law.time_scales)
    return name


class SingleImpact(unittest.TestCase):
    """The single-contact calibration of the NumPy law against the C++ law's."""

    def test_restitution_within_1e_6_of_the_cpp_law(self):
        for pair in ("ball-ball", "ball-liner"):
            for e in (0.2, 0.5, 0.9):
                with self.subTest(pair=pair, e=e):
                    cpp = millsim.calibrate_contact(
                        scene(CPP_LAW).set("contact.restitution", e), pair)
                    py = millsim.calibrate_contact(
                        scene(NUMPY_LAW).set("contact.restitution", e), pair)
                    self.assertEqual(py["law"], NUMPY_LAW)
                    self.assertLessEqual(abs(py["restitution_realised"] -
                                             cpp["restitution_realised"]), 1e-6)
                    # both realise the requested value (the flagged restitution)
                    self.assertLessEqual(abs(py["restitution_realised"] - e), 1e-6)
                    # the engine's own integrator at the scene's time step
                    self.assertLessEqual(abs(py["restitution_explicit"] -
                                             cpp["restitution_explicit"]), 1e-6)
                    self.assertAlmostEqual(py["contact_time_s"], cpp["contact_time_s"],
                                           delta=1e-9 * cpp["contact_time_s"])
                    self.assertAlmostEqual(py["max_overlap_m"], cpp["max_overlap_m"],
                                           delta=1e-9 * cpp["max_overlap_m"])


class Conformance(unittest.TestCase):
    def test_numpy_law_passes_the_conformance_suite(self):
        results = millsim.plugin_test(NUMPY_LAW)
        failed = [r for r in results if r[1] == "fail"]
        self.assertEqual(failed, [])
        passed = {name for name, status, _ in results if status == "pass"}
        self.assertIn("restitution against the reference", passed)
        self.assertGreaterEqual(len(passed), 8)

    def test_a_law_breaking_the_coulomb_cap_fails_it(self):
        def uncapped(p, b):
            numpy_linear_law.evaluate(p, b)
            b.force_tangential[:] = -p["k_t"] * b.history[:, 0] * 10.0 - 1.0  # ignores mu F_n
        results = millsim.plugin_test(linear_law_with("numpy_uncapped", uncapped))
        self.assertIn("fail", [status for _, status, _ in results])


class MillPower(unittest.TestCase):
    """A run of the small test mill (0.254 m, 44 balls, 134 000 steps; about 15 s with the
    NumPy law) with each law. The standard scene's power, which takes about 90 s with the
    NumPy law, is checked the same way by examples/notebooks/numpy_contact_law.ipynb
    (python.notebook.numpy_contact_law)."""

    @classmethod
    def setUpClass(cls):
        cls.cpp = millsim.run(scene(CPP_LAW, SMALL))
        cls.py = millsim.run(scene(NUMPY_LAW, SMALL))

    def test_power_within_the_intervals_of_the_cpp_law(self):
        self.assertTrue(self.py.complete)
        self.assertEqual(self.py.steps, self.cpp.steps)
        self.assertLessEqual(abs(self.py.power_kw - self.cpp.power_kw), self.cpp.power_kw_ci95)
        self.assertLessEqual(abs(self.py.power_kw - self.cpp.power_kw), self.py.power_kw_ci95)

    def test_summary_names_the_python_law(self):
        self.assertEqual(self.py.summary["scene"]["contact"]["law"], NUMPY_LAW)


class Sweep(unittest.TestCase):
    def test_a_sweep_runs_the_law_on_threads(self):
        import tempfile
        with tempfile.TemporaryDirectory() as work:
            tables = {}
            for law in (CPP_LAW, NUMPY_LAW):
                study = Path(work) / f"{law}.toml"
                study.write_text(f'base = "{SMALL}"\nset = ["contact.law=\\"{law}\\""]\n'
                                 '[[axis]]\nkey = "charge.filling"\nvalues = [0.25, 0.3]\n')
                tables[law] = millsim.sweep(study, jobs=2)
        cpp, py = tables[CPP_LAW], tables[NUMPY_LAW]
        self.assertEqual(py["status"].tolist(), ["ok", "ok"])
        for case in range(2):
            self.assertLessEqual(abs(py["power_kw"][case] - cpp["power_kw"][case]),
                                 cpp["power_kw_ci95"][case])


class Failures(unittest.TestCase):
    def test_nan_is_reported_as_a_blow_up(self):
        def nan_law(p, b):
            numpy_linear_law.evaluate(p, b)
            if b.count > 1:  # in the mill, not in the start-up calibration's single contact
                b.force_normal[:] = np.nan
        name = linear_law_with("numpy_nan", nan_law)
        with self.assertRaises(millsim.InstabilityError) as caught:
            millsim.run(scene(name, SMALL))
        self.assertIn("numpy_nan", str(caught.exception))
        self.assertIn("non-finite", str(caught.exception))

    def test_an_exception_in_the_law_propagates_with_its_traceback(self):
        calls = []

        def failing_law(p, b):
            calls.append(b.count)
            if len(calls) == 50:
                raise ZeroDivisionError("the law gave up at call 50")
            numpy_linear_law.evaluate(p, b)
        name = linear_law_with("numpy_failing", failing_law)
        try:  # not assertRaises, which drops the traceback
            millsim.run(scene(name, SMALL))
            self.fail("no exception")
        except ZeroDivisionError as e:
            self.assertEqual(str(e), "the law gave up at call 50")
            text = "".join(traceback.format_exception(e))
        self.assertIn("in failing_law", text)
        self.assertIn('raise ZeroDivisionError("the law gave up at call 50")', text)
        self.assertEqual(len(calls), 50)  # no call after the exception
        # the next run with the law is not poisoned by the earlier error
        calls.clear()
        with self.assertRaises(ZeroDivisionError):
            millsim.calibrate_contact(scene(name, SMALL))  # fails in its 50th evaluation too

    def test_an_exception_in_prepare_propagates(self):
        def bad_prepare(values):
            raise KeyError("no_such_parameter")
        millsim.register_contact_law("numpy_bad_prepare", numpy_linear_law.PARAMETERS,
                                     numpy_linear_law.HISTORY, evaluate=numpy_linear_law.evaluate,
                                     prepare=bad_prepare,
                                     time_scales=numpy_linear_law.time_scales)
        with self.assertRaises(KeyError):
            millsim.run(scene("numpy_bad_prepare", SMALL))

    def test_a_3d_scene_is_refused(self):
        s = millsim.Scene.from_file(SOURCE / "examples" / "scenes" / "standard_slab_3d.toml")
        s.set("contact.law", NUMPY_LAW)
        with self.assertRaises(millsim.SceneError) as caught:
            s.check()
        self.assertIn("in-process laws run 2D scenes only", str(caught.exception))


class Registration(unittest.TestCase):
    def test_the_batch_is_views_without_copies(self):
        seen = {}

        def inspecting(p, b):
            if not seen:
                seen["inputs_writeable"] = b.overlap.flags.writeable
                seen["owns"] = [a.flags.owndata for a in (b.overlap, b.force_normal, b.history)]
                seen["history_shape"] = b.history.shape
                seen["count"] = b.count
            numpy_linear_law.evaluate(p, b)
        millsim.calibrate_contact(scene(linear_law_with("numpy_inspect", inspecting)))
        self.assertFalse(seen["inputs_writeable"])
        self.assertEqual(seen["owns"], [False, False, False])
        self.assertEqual(seen["history_shape"], (seen["count"], 1))

    def test_a_name_a_plugin_has_is_refused(self):
        with self.assertRaises(RuntimeError) as caught:
            linear_law_with(CPP_LAW, numpy_linear_law.evaluate)
        self.assertIn("choose another name", str(caught.exception))

    def test_a_default_outside_its_bounds_is_refused(self):
        bad = [millsim.Parameter("restitution", "1", "e", 1.5, min=0.0, max=1.0)]
        with self.assertRaises(RuntimeError) as caught:
            millsim.register_contact_law("numpy_bad_default", bad, [], numpy_linear_law.evaluate,
                                         numpy_linear_law.time_scales)
        self.assertIn("outside its own bounds", str(caught.exception))

    def test_a_scene_key_the_law_does_not_declare_is_refused(self):
        s = scene(NUMPY_LAW).set("contact.rolling_friction", 0.1)  # the C++ law has it
        with self.assertRaises(millsim.SceneError) as caught:
            s.check()
        self.assertEqual(caught.exception.key, "contact.rolling_friction")

    def test_unregister(self):
        name = linear_law_with("numpy_temporary", numpy_linear_law.evaluate)
        self.assertIn(name, millsim.contact_laws())
        self.assertTrue(millsim.unregister_contact_law(name))
        self.assertNotIn(name, millsim.contact_laws())
        with self.assertRaises(millsim.SceneError):
            scene(name).check()


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
