"""The linear spring-dashpot law of plugins/linear_spring_dashpot, written in NumPy as a
Python contact law (millsim.register_contact_law): normal spring and dashpot, shear spring
and dashpot with the Coulomb cap (the rules of millsim::sdk::coulomb_spring_dashpot), no
rolling resistance and no clamping of the normal force (the C++ law's defaults).

    import millsim, numpy_linear_law
    numpy_linear_law.register()                 # as "numpy_linear_spring_dashpot"
    scene = millsim.Scene.standard().set("contact.law", "numpy_linear_spring_dashpot")

The notebook examples/notebooks/numpy_contact_law.ipynb, the test
tests/test_python_contact_law.py and bench/python_contact_law.py use it.
"""
import math

import numpy as np

import millsim

NAME = "numpy_linear_spring_dashpot"

PARAMETERS = [
    millsim.Parameter("normal_stiffness", "N/m", "normal spring constant k_n", 4.0e5, min=0.0,
                      min_exclusive=True),
    millsim.Parameter("shear_stiffness", "N/m", "shear spring constant k_t", 3.0e5, min=0.0,
                      min_exclusive=True),
    millsim.Parameter("restitution", "1", "coefficient of restitution of a normal impact", 0.5,
                      min=0.0, max=1.0, min_exclusive=True, restitution=True),
    millsim.Parameter("friction", "1", "Coulomb friction coefficient mu", 0.6, min=0.0),
]
HISTORY = [millsim.History("shear_displacement", "m", +1)]


def prepare(v):
    """Damping ratio zeta of the closed form e = exp(-zeta pi / sqrt(1 - zeta^2))."""
    log_e = math.log(v["restitution"])
    return dict(k_n=v["normal_stiffness"], k_t=v["shear_stiffness"], mu=v["friction"],
                zeta=-log_e / math.sqrt(math.pi * math.pi + log_e * log_e))


def evaluate(p, b):
    k_n, k_t, zeta = p["k_n"], p["k_t"], p["zeta"]
    # normal: F_n = k_n delta + gamma_n d(delta)/dt, gamma_n = 2 zeta sqrt(k_n m_eff)
    damping_n = 2.0 * zeta * np.sqrt(k_n * b.m_eff) * b.overlap_rate
    f_n = k_n * b.overlap + damping_n
    b.force_normal[:] = f_n
    b.work_normal_damping[:] = damping_n * b.overlap_rate * b.dt
    # tangential: spring on the shear displacement xi (history) and dashpot, capped at mu F_n
    f_max = p["mu"] * np.maximum(f_n, 0.0)
    gamma_t = 2.0 * zeta * np.sqrt(k_t * b.m_eff)
    xi_old = b.history[:, 0].copy()
    xi_trial = xi_old + b.tangential_velocity * b.dt
    slides = k_t * np.abs(xi_trial) > f_max
    # sliding: the spring cut back to hold f_max, the work lost is friction slip
    xi_cut = np.copysign(f_max / k_t, xi_trial)
    a, c = np.abs(xi_cut), np.abs(xi_trial)
    slip = k_t * (a * (c - a) + 0.5 * (xi_old - xi_cut) ** 2)
    # sticking: the total capped at f_max by the dashpot part
    spring = -k_t * xi_trial
    damping_t = -gamma_t * b.tangential_velocity
    total = spring + damping_t
    damping_t = np.where(np.abs(total) > f_max, np.copysign(f_max, total) - spring, damping_t)
    b.force_tangential[:] = np.where(slides, -k_t * xi_cut, spring + damping_t)
    b.work_tangential_damping[:] = np.where(slides, 0.0,
                                            -damping_t * b.tangential_velocity * b.dt)
    b.work_friction_slip[:] = np.where(slides, slip, 0.0)
    b.history[:, 0] = np.where(slides, xi_cut, xi_trial)
    b.torque_rolling[:] = 0.0


def time_scales(p, m_eff, m_eff_tangential, r_eff, impact_velocity):
    """Half period of the damped normal oscillation, and velocity Verlet's stability limit."""
    omega_n = math.sqrt(p["k_n"] / m_eff)
    omega_t = math.sqrt(p["k_t"] / m_eff_tangential)
    zeta = p["zeta"]
    contact_time = math.pi / (omega_n * math.sqrt(1.0 - zeta * zeta))
    critical = 2.0 * (math.sqrt(1.0 + zeta * zeta) - zeta) / max(omega_n, omega_t)
    return contact_time, critical


def register(name=NAME):
    millsim.register_contact_law(
        name, PARAMETERS, HISTORY, evaluate=evaluate, prepare=prepare, time_scales=time_scales,
        summary="linear spring-dashpot with a Coulomb cap, in NumPy",
        reference="Datta, Mishra & Rajamani (1999); Cundall & Strack (1979)", version="1.0")
    return name
