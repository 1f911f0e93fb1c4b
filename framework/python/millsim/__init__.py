"""millsim from Python: scenes, runs and their results as NumPy arrays.

    import millsim
    scene = millsim.Scene.from_file("examples/scenes/standard.toml")
    scene.set("charge.filling", 0.4).set("run.revolutions", 2)
    result = millsim.run(scene, progress=lambda **p: print(p["time_s"]))
    result.power_kw, result.power_kw_ci95        # as in summary.json
    result.revolutions["mill_power_kw"]          # power.csv as a structured array
    result.state.position                        # (n, 2) [m], at the end of the run
    millsim.run(scene, state_times=[2.0, 3.0]).states   # the same at chosen times
    result.observers["wear_map"]                 # an observer's CSV as a structured array

Units are SI, as in the scene keys and power.csv (column names end in their unit).
Contact laws in NumPy: millsim.register_contact_law (millsim/contact_law.py).
"""
import os as _os

import numpy as _np

from . import _millsim, _paths
from ._millsim import (CheckpointError, ContactBatch, InstabilityError, Scene, SceneError,
                       plugin_search_path)
from .contact_law import (History, Parameter, calibrate_contact, contact_laws, plugin_test,
                          register_contact_law, unregister_contact_law)

_millsim._set_plugin_directory(
    _os.path.normpath(_os.path.join(_os.path.dirname(__file__), _paths.PLUGIN_DIR_FROM_PACKAGE)))

__all__ = ["Scene", "SceneError", "CheckpointError", "InstabilityError", "RunResult", "BallState",
           "run", "sweep", "plugin_search_path", "ContactBatch", "Parameter", "History",
           "register_contact_law", "unregister_contact_law", "contact_laws", "plugin_test",
           "calibrate_contact"]


class BallState:
    """The charge at one time of a run, one row per ball, in the lab frame with the origin on
    the mill axis: time_s the simulated time it was taken at [s], position (n, 2) [m],
    velocity (n, 2) [m/s], spin (n,) counter-clockwise [rad/s], radius (n,) [m], mass (n,) of
    the sphere each disc stands for [kg]."""

    def __init__(self, arrays):
        self.time_s = arrays["time_s"]
        self.position = arrays["position"]
        self.velocity = arrays["velocity"]
        self.spin = arrays["spin"]
        self.radius = arrays["radius"]
        self.mass = arrays["mass"]

    def __len__(self):
        return len(self.radius)

    def __repr__(self):
        return f"millsim.BallState({len(self)} balls at {self.time_s:.6g} s)"


# Columns of the per-revolution table that are not floats.
_INTEGER_COLUMNS = {"revolution": _np.int64, "measured": _np.bool_}


def _revolution_table(columns, table):
    dtype = [(name, _INTEGER_COLUMNS.get(name, _np.float64)) for name in columns]
    out = _np.zeros(len(table), dtype=dtype)
    for j, name in enumerate(columns):
        out[name] = table[:, j]
    return out


# The observers' files (README, Observers) by the name of the scene's output key.
_OBSERVER_FILES = {"impact_spectra": "impact_spectra.csv", "wear_map": "wear_map.csv",
                   "charge_profile": "charge_occupancy.csv"}
# Files an observer writes for some models only (the wear map a whole mill's end walls, by
# radius and by angle), under their own names, loaded when the run wrote them.
_OPTIONAL_FILES = {"wear_map": {"end_wall_wear": "end_wall_wear.csv",
                                "end_wall_wear_by_angle": "end_wall_wear_by_angle.csv"}}


class RunResult:
    """A run's figures: every key of summary.json as an attribute (power_kw, power_kw_ci95,
    power_torque_kw, slice_power_w, steps, simulated_s, wall_s, complete, ...; `summary` holds
    them as a dict), `revolutions` the rows of power.csv as a NumPy structured array (same
    column names and units; `revolutions_frame()` as a pandas DataFrame), `state` the charge
    at the end (BallState; None for a slab_3d run), `states` the charge at the state_times
    asked for, `observers` the files of the observers the scene switches on (impact_spectra,
    wear_map, charge_profile; for a mill_3d run's wear map also end_wall_wear and
    end_wall_wear_by_angle), each as a structured array with its CSV's columns; their
    figures are in summary["observers"]."""

    def __init__(self, raw, observers):
        self.summary = raw["summary"]
        self.revolutions = _revolution_table(raw["columns"], raw["table"])
        self.state = None if raw["balls"] is None else BallState(raw["balls"])
        self.states = [BallState(s) for s in raw["states"]]
        self.observers = observers

    def revolutions_frame(self):
        """The per-revolution table as a pandas DataFrame (pandas must be installed)."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("revolutions_frame() needs pandas (Debian: python3-pandas); "
                              "`revolutions` is the same table as a NumPy array") from e
        return pandas.DataFrame.from_records(self.revolutions)

    def __getattr__(self, name):
        summary = self.__dict__.get("summary", {})
        if name in summary:
            return summary[name]
        raise AttributeError(f"RunResult has no '{name}' (summary.json keys: "
                             f"{', '.join(sorted(summary))})")

    def __repr__(self):
        return (f"millsim.RunResult(power_kw={self.power_kw:.4g} +/- {self.power_kw_ci95:.2g}, "
                f"{len(self.revolutions)} revolutions, complete={self.complete})")


def run(scene, output=None, progress=None, resume=False, checkpoint_every=1, state_times=()):
    """Runs `scene` (a Scene, or a path to a scene file) as `millsim run` does.

    output: a directory to write as `millsim run --output DIR` does (power.csv, summary.json,
        the observers' files, checkpoints); None writes nothing (a scene that switches
        observers on then runs in a temporary directory, for their files).
    progress: called as progress(time_s=, end_time_s=, revolutions=, turning=) at most every
        0.2 s of wall time while the engine runs.
    resume: continue from output/checkpoint.bin (as --resume).
    state_times: simulated times [s], ascending, at which the charge is taken (`states`), each
        after the first step at or after it (2D scenes).
    Ctrl-C stops the run after the current step (with output: checkpoint and an incomplete
    summary.json written) and raises KeyboardInterrupt. The engine runs without the GIL.
    """
    import tempfile

    if not isinstance(scene, Scene):
        scene = Scene.from_file(_os.fspath(scene))
    observed = scene._observers()
    with tempfile.TemporaryDirectory(prefix="millsim-run-") as scratch:
        directory = _os.fspath(output) if output is not None else scratch if observed else None
        raw = _millsim._run(scene, directory, progress, resume, checkpoint_every,
                            [float(t) for t in state_times])
        observers = {name: _csv_table(_os.path.join(directory, _OBSERVER_FILES[name]))
                     for name in observed}
        for name in observed:
            for extra, file in _OPTIONAL_FILES.get(name, {}).items():
                if _os.path.exists(_os.path.join(directory, file)):
                    observers[extra] = _csv_table(_os.path.join(directory, file))
    return RunResult(raw, observers)


def sweep(study, output=None, jobs=None):
    """Runs a study file as `millsim sweep STUDY --output DIR --jobs N` does and returns its
    results.csv as a NumPy structured array (column names and units as in the file).

    output: the sweep's directory (cases already finished there are not run again); None: a
        temporary directory, removed afterwards.
    jobs: threads (default: the CPU count).
    A case that blew up numerically keeps its row (status 'unstable') and gives a
    RuntimeWarning.
    Ctrl-C is seen only when the sweep has finished.
    """
    import tempfile
    import warnings

    jobs = jobs or _os.cpu_count() or 1
    with tempfile.TemporaryDirectory(prefix="millsim-sweep-") as scratch:
        directory = scratch if output is None else _os.fspath(output)
        unstable = _millsim._sweep(_os.fspath(study), directory, jobs)
        table = _csv_table(_os.path.join(directory, "results.csv"))
    if unstable:
        warnings.warn(f"{unstable} case(s) of {study} blew up numerically (status 'unstable' "
                      f"in results.csv)", RuntimeWarning, stacklevel=2)
    return table


def _csv_table(path):
    """A CSV file as a structured array with the header's names as they are ('charge.filling'):
    a column whose every cell is a number is float64, any other str. Lines starting with '#'
    before the header (the observers' notes) are skipped."""
    import csv

    with open(path, newline="", encoding="utf-8") as f:
        lines = [line for line in f if not line.startswith("#")]
        header, *rows = list(csv.reader(lines))
    columns = list(zip(*rows)) if rows else [()] * len(header)
    dtype, values = [], []
    for name, cells in zip(header, columns):
        try:
            values.append([float(c) for c in cells])
            dtype.append((name, _np.float64))
        except ValueError:
            values.append(list(cells))
            dtype.append((name, f"U{max([len(c) for c in cells] + [1])}"))
    out = _np.zeros(len(rows), dtype=dtype)
    for (name, _), v in zip(dtype, values):
        out[name] = v
    return out
