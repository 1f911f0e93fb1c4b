"""Contact laws written in Python (NumPy), run by the engine as if they were plugins.

A law is declared with the same parameter and history specs as a C++ plugin
(millsim/plugin_api.h) and three callables:

    prepare(values) -> prepared        once per material pair: `values` maps each parameter
                                       name to its value [SI]; returns any object (default:
                                       the dict itself)
    evaluate(prepared, batch)          every step, for all contacts of one pair class at once:
                                       `batch` (millsim.ContactBatch) holds NumPy views of the
                                       engine's arrays, count entries each; write every entry of
                                       the six outputs (batch.force_normal[:] = ...)
    time_scales(prepared, m_eff, m_eff_tangential, r_eff, impact_velocity)
        -> (contact_time_s, critical_time_step_s)

A scene names the law as it names a plugin ([contact] law = "NAME"); it runs 2D scenes
(model.kind = "slice_2d") only. See docs/python-contact-laws.md.
"""
import math as _math

from . import _millsim

__all__ = ["Parameter", "History", "register_contact_law", "unregister_contact_law",
           "contact_laws", "plugin_test", "calibrate_contact"]


class Parameter:
    """One scene key a law reads (millsim_param_spec): name, SI unit ("1" when dimensionless),
    one line of doc, default (None: the scene must give it), bounds min and max (open when
    infinite; min_exclusive/max_exclusive make them strict), integer (a whole number), and
    restitution (the restitution of a normal impact that the host realises by calibrating the
    value it passes to prepare; at most one parameter)."""

    def __init__(self, name, unit, doc="", default=None, min=-_math.inf, max=_math.inf,
                 min_exclusive=False, max_exclusive=False, integer=False, restitution=False):
        self.name, self.unit, self.doc, self.default = name, unit, doc, default
        self.min, self.max = min, max
        self.min_exclusive, self.max_exclusive = min_exclusive, max_exclusive
        self.integer, self.restitution = integer, restitution

    def _spec(self):
        f = _millsim._PARAM_FLAGS
        flags = ((f["required"] if self.default is None else 0) |
                 (f["min_exclusive"] if self.min_exclusive else 0) |
                 (f["max_exclusive"] if self.max_exclusive else 0) |
                 (f["integer"] if self.integer else 0) |
                 (f["restitution"] if self.restitution else 0))
        return _millsim._ParamSpec(self.name, self.unit, self.doc,
                                   0.0 if self.default is None else float(self.default),
                                   float(self.min), float(self.max), flags)


class History:
    """One double of per-contact memory (millsim_history_spec), zero when a contact is born:
    name, SI unit, parity +1 (unchanged when i and j swap) or -1 (changes sign). In
    evaluate(), batch.history[:, k] is entry k of every contact, written back in place."""

    def __init__(self, name, unit, parity=+1):
        if parity not in (+1, -1):
            raise ValueError(f"history '{name}': parity must be +1 or -1, not {parity!r}")
        self.name, self.unit, self.parity = name, unit, parity


def register_contact_law(name, parameters, history, evaluate, time_scales, prepare=None,
                         summary="", reference="", version="0"):
    """Registers a contact law written in Python under `name` (a plain identifier that no
    plugin on the search path has), replacing an earlier Python law of that name. Scenes
    name it as a plugin ([contact] law = "NAME"); millsim.run, millsim.sweep (its cases take
    turns at the GIL), calibrate_contact and plugin_test accept it.

    parameters: [Parameter, ...]; history: [History, ...]; the callables as in the module's
    doc. An exception raised by a callable stops the run (the law writes NaN, the engine's
    blow-up check stops it) and is raised again from the millsim call that ran it.
    The batch's arrays are views valid only during the call: copy what you keep.
    """
    for label, f in (("evaluate", evaluate), ("time_scales", time_scales)):
        if not callable(f):
            raise TypeError(f"register_contact_law: {label} must be callable")
    if prepare is not None and not callable(prepare):
        raise TypeError("register_contact_law: prepare must be callable or None")
    _millsim._register_contact_law(
        name, version, summary, reference, [p._spec() for p in parameters],
        [_millsim._HistorySpec(h.name, h.unit, h.parity) for h in history], evaluate, prepare,
        time_scales)


def unregister_contact_law(name):
    """Removes the Python law `name`; False when there was none."""
    return _millsim._unregister_contact_law(name)


def contact_laws():
    """The names of the registered Python contact laws."""
    return _millsim._contact_laws()


def plugin_test(name):
    """The conformance suite of `millsim plugin test NAME` on a Python law or a plugin on the
    search path: a list of (check, status, detail), status "pass", "fail" or "skip"."""
    return _millsim._plugin_test(name)


def calibrate_contact(scene, pair="ball-ball", impact_velocity=None):
    """One normal impact of the scene's law of `pair` ("ball-ball" or "ball-liner"), as
    `millsim calibrate contact SCENE --pair PAIR` integrates it (without its stiffness fit and
    files): the restitution calibrated when the law flags one, the single-contact reference
    and the engine's explicit integrator at the scene's time step. Returns contact.json's keys
    (restitution_realised, restitution_explicit, contact_time_s, max_overlap_m, ...).

    impact_velocity: relative normal velocity at first touch [m/s] (default sqrt(2 g D)).
    """
    from . import Scene
    import os
    if not isinstance(scene, Scene):
        scene = Scene.from_file(os.fspath(scene))
    return _millsim._calibrate_contact(scene, pair, impact_velocity)
