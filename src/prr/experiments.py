"""Experiments on the simulated test bench: the controller settings of Section V's
comparison, run on a `prr.hardware.Bench`.

`run` simulates one controller or a batch on a bench (its effects plugged into
`prr.simulate`); `comparison` runs the four settings of Section V (PD+G with
omega_c = 300, 100 and no filter; PR+G) over the paper's 25 s scenario.

References
----------
Section V and Figures 7-18 of "Proportional Retarded Control of Robot Manipulators".

Examples
--------
>>> from prr.hardware import Bench
>>> bench = Bench.paper()
>>> out = run(bench, bench.pr(), t_end=1.0)
>>> bool(np.all(np.abs(out.tau) <= np.array([4.412, 0.294])))
True
"""
import numpy as np

from . import validate
from .arm import TwoLinkArm
from .control import PDG, PRG
from .hardware import Bench
from .simulate import simulate, simulate_batch, simulate_dde

__all__ = ["SETTINGS", "run", "comparison", "free_swing", "ideal_runs", "model_mismatch",
           "sampling_study"]

SETTINGS = (("PD+G, wc = 300", "pd", 300.0), ("PD+G, wc = 100", "pd", 100.0),
            ("PD+G, no filter", "pd", None), ("PR+G", "pr", None))
"""The four controller settings of Section V's comparison: (label, controller, omega_c)."""


def run(bench, controller, t_end=25.0, **kwargs):
    """Simulate one controller, or a list of them, on a bench.

    Parameters
    ----------
    bench : prr.hardware.Bench
        The effects plugged into the simulation (`Bench.seams`).
    controller : prr.control.Controller or list of them
        One controller gives one run; a list gives a batch (`prr.simulate.simulate_batch`).
    t_end : float
        Length of each run in s.
    **kwargs
        Passed to `prr.simulate.simulate` or `simulate_batch` (e.g. ``plant=``, ``q0=``).

    Returns
    -------
    prr.simulate.SimulationResult or list of them
        ``settings["bench"]`` of each run records the bench.

    See Also
    --------
    comparison : the four settings of Section V on a bench.
    """
    if not isinstance(bench, Bench):
        raise TypeError(f"bench must be a prr.hardware.Bench, got {bench!r}")
    seams = bench.seams()
    batch = isinstance(controller, (list, tuple))
    if batch:
        runs = simulate_batch(list(controller), t_end, **seams, **kwargs)
    else:
        runs = [simulate(controller, t_end, **seams, **kwargs)]
    for one in runs:
        one.settings["bench"] = bench
    return runs if batch else runs[0]


def comparison(bench=None, t_end=25.0, settings=SETTINGS, **kwargs):
    """Run the controller settings of Section V's comparison on a bench.

    Parameters
    ----------
    bench : Bench, optional
        Default `Bench.paper()` (every effect on).
    t_end : float
        Length of each run in s (25 s is the paper's scenario).
    settings : sequence of (label, kind, omega_c)
        kind "pd" or "pr"; default `SETTINGS` (PD+G with omega_c = 300, 100, no filter;
        PR+G).
    **kwargs
        Passed to the controllers (e.g. ``model=arm.scaled(1.2)``).

    Returns
    -------
    dict of str to prr.simulate.SimulationResult
        One run per label, in order.

    Examples
    --------
    >>> runs = comparison(t_end=0.5)
    >>> list(runs)
    ['PD+G, wc = 300', 'PD+G, wc = 100', 'PD+G, no filter', 'PR+G']
    """
    bench = Bench.paper() if bench is None else bench
    controllers = []
    for label, kind, omega_c in settings:
        if kind == "pd":
            controllers.append(bench.pd(omega_c, **kwargs))
        elif kind == "pr":
            controllers.append(bench.pr(**kwargs))
        else:
            raise ValueError(f"controller kind must be 'pd' or 'pr', got {kind!r}")
    runs = run(bench, controllers, t_end)
    return dict(zip([s[0] for s in settings], runs))


# --- runs of the ideal scenario (arm and tracking chapters) ---
def _no_torque(t, tau1, tau2):
    return 0.0, 0.0


def free_swing(q0, dq0, t_end=10.0, plant=None):
    """The arm swinging with no torque, integrated as every closed-loop run is: one RK4
    step per 1 ms sample.

    Parameters
    ----------
    q0, dq0 : sequence of 2 float
        Initial angles (rad) and rates (rad/s).
    t_end : float
        Length in s, a whole number of milliseconds.
    plant : prr.arm.TwoLinkArm, optional
        Default Table 1 with D = 0.

    Returns
    -------
    prr.simulate.SimulationResult
        Its torque is zero throughout.

    See Also
    --------
    prr.arm_checks.free_swing : the same swing by a tight DOP853 solution.
    prr.arm_checks.energy_drift : the check it serves.

    Examples
    --------
    >>> swing = free_swing((0.5, 0.0), (0.0, 0.0), t_end=0.5)
    >>> swing.q.shape, float(np.abs(swing.tau).max())
    ((501, 2), 0.0)
    """
    return simulate(PRG(), t_end, plant=plant, q0=q0, dq0=dq0, actuate=_no_torque)


def ideal_runs(t_end=25.0, **kwargs):
    """PD+G and PR+G with the paper's gains on the ideal bench, over the paper's scenario.

    Parameters
    ----------
    t_end : float
        Length of each run in s.
    **kwargs
        Passed to both controllers (e.g. ``model=arm.scaled(1.2)``, ``sample_time=``).

    Returns
    -------
    dict
        ``{"PD+G": run, "PR+G": run}`` of `prr.simulate.SimulationResult`.

    See Also
    --------
    model_mismatch : the same runs with a wrong controller model.

    Examples
    --------
    >>> runs = ideal_runs(t_end=0.5)
    >>> list(runs), float(runs["PR+G"].t[-1])
    (['PD+G', 'PR+G'], 0.5)
    """
    return {"PD+G": simulate(PDG(**kwargs), t_end), "PR+G": simulate(PRG(**kwargs), t_end)}


def model_mismatch(factors=(0.8, 1.0, 1.2), t_end=25.0, arm=None):
    """PD+G and PR+G whose model of the arm has every mass and inertia times a factor.

    Parameters
    ----------
    factors : sequence of float
        Mass factors of the controllers' model, > 0 (1 is the exact model).
    t_end : float
        Length of each run in s.
    arm : prr.arm.TwoLinkArm, optional
        The plant, whose `TwoLinkArm.scaled` copies are the models; default Table 1.

    Returns
    -------
    dict
        ``{(controller, factor): run}``, PD+G first, factors in the given order.

    See Also
    --------
    ideal_runs

    Examples
    --------
    >>> runs = model_mismatch((1.2,), t_end=0.5)
    >>> list(runs)
    [('PD+G', 1.2), ('PR+G', 1.2)]
    """
    factors = validate.positive("factors", factors)
    arm = TwoLinkArm() if arm is None else arm
    if not isinstance(arm, TwoLinkArm):
        raise ValueError(f"arm must be a prr.arm.TwoLinkArm, got {arm!r}")
    runs = {}
    for make in (PDG, PRG):
        for f in np.atleast_1d(factors):
            runs[make.name, float(f)] = simulate(make(model=arm.scaled(f)), t_end, plant=arm)
    return runs


def sampling_study(steps=(1e-3, 0.5e-3, 0.25e-3), t_end=25.0):
    """The continuous-time PR+G loop (a delay differential equation) and the sampled loop
    at several sample times.

    Parameters
    ----------
    steps : sequence of float
        Sample times in s, > 0, each a whole fraction of 1 ms (the grid of the
        continuous run).
    t_end : float
        Length of each run in s.

    Returns
    -------
    ideal : prr.simulate.SimulationResult
        `prr.simulate.simulate_dde`, on the 1 ms grid.
    sampled : dict
        ``{step: run}`` of the sampled PR+G loop.

    See Also
    --------
    prr.metrics.joint_gap : how far a sampled run is from the continuous one.

    Examples
    --------
    >>> ideal, sampled = sampling_study((1e-3,), t_end=0.5)
    >>> list(sampled), ideal.t.shape
    ([0.001], (501,))
    """
    steps = validate.positive("steps", steps)
    ideal = simulate_dde(t_end=t_end)
    return ideal, {float(h): simulate(PRG(sample_time=float(h)), t_end) for h in np.atleast_1d(steps)}
