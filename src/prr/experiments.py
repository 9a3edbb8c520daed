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

from .hardware import Bench
from .simulate import simulate, simulate_batch

__all__ = ["SETTINGS", "run", "comparison"]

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
