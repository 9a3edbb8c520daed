"""Decay rates of the PR+G loop, every estimator in one place.

* from the roots: `achieved_decay_rate`, minus the rightmost root's real part of
  s^2 + c s + kP - kR e^{-sT} (the design (20) when c = 2 delta nu, the loop (17) on a
  frictionless arm when c = 0), by the verified root finder of `prr.quasipoly`;
* from the sampled loop: `sampled_decay_rate`, the eigenvalues of the exact
  discretization of the loop held over each sample (zero-order hold) with whole-sample
  or interpolated delays and an optional computation delay;
* from the delays the bench can realize: `delay_rounding`, T of (39) in whole samples;
* from a response: `peak_decay_rate` (a line through log|e| at its peaks) and
  `envelope_decay_rate` (a line through the log of the running maximum of the tail);
  `weighted_fit_residual` tells whether e(t) e^{st} is a polynomial in t (a multiple
  root at -s).

References
----------
Eqs (17)-(20), (22), (39) of "Proportional Retarded Control of Robot Manipulators".

Examples
--------
>>> [r.samples for r in delay_rounding()]
[26, 29]
"""
from dataclasses import dataclass
import math

import numpy as np
from scipy.linalg import expm

from . import params, tuning, validate
from .quasipoly import QuasiPolynomial

__all__ = ["DelayRounding", "delay_rounding", "achieved_decay_rate", "sampled_decay_rate",
           "peak_decay_rate", "envelope_decay_rate", "weighted_fit_residual"]


@dataclass(frozen=True)
class DelayRounding:
    """A delay T rounded to whole samples of Ts.

    Attributes
    ----------
    T : float
        The designed delay in s.
    samples : int
        round(T / Ts).
    T_rounded : float
        samples x Ts in s.
    error : float
        T_rounded - T in s.
    """

    T: float
    samples: int
    T_rounded: float
    error: float


def delay_rounding(T=None, sample_time=params.SAMPLE_TIME):
    """The delays of (39) rounded to whole samples, one `DelayRounding` per delay.

    Parameters
    ----------
    T : float or sequence of float, optional
        Delays in s (> 0); default the paper's T1, T2.
    sample_time : float
        Ts in s, > 0.

    Returns
    -------
    list of DelayRounding

    Examples
    --------
    >>> [round(1e3 * r.error, 3) for r in delay_rounding()]
    [-0.073, 0.472]
    """
    T = np.atleast_1d(validate.positive("T", tuning.paper_pr_gains().T if T is None else T))
    Ts = float(validate.positive("sample_time", sample_time))
    out = []
    for Ti in T:
        n = int(math.floor(Ti / Ts + 0.5))
        out.append(DelayRounding(float(Ti), n, n * Ts, n * Ts - float(Ti)))
    return out


def achieved_decay_rate(kP, kR, T, damping=0.0):
    """Decay rate of s^2 + c s + kP - kR e^{-sT}: minus its rightmost root's real part.

    With c = 2 delta nu this is the design (20) and gives sigma* of (22) for the gains
    of (23)-(25); with c = 0 it is the loop (17) as the controller closes it on a
    frictionless arm.

    Parameters
    ----------
    kP, kR : float
        Gains in 1/s^2.
    T : float
        Delay in s, >= 0.
    damping : float
        The plant's effective viscous damping c in 1/s.

    Returns
    -------
    float
        In 1/s; negative if the loop is unstable.

    Raises
    ------
    ValueError
        If a parameter is not finite or T < 0.

    Examples
    --------
    >>> g = tuning.pr_gains(50, 0.7, 196)
    >>> round(achieved_decay_rate(g.kP, g.kR, g.T, g.damping), 3)
    73.354
    """
    damping = float(validate.real("damping", damping))
    return -QuasiPolynomial.pr(kP, kR, T, damping).spectral_abscissa()


def sampled_decay_rate(kP, kR, T, damping=0.0, sample_time=params.SAMPLE_TIME,
                       delay_mode="round", computation_delay=0):
    """Decay rate of the loop e'' + c e' = w held over each sample (zero-order hold),
    w_k = -kP e_k + kR e(t_k - T) read from the stored samples.

    The exact discretization of the plant over one sample and the delay line form a
    linear recursion z_(k+1) = A z_k; the decay rate is -ln(max |eig A|) / Ts.

    Parameters
    ----------
    kP, kR : float
        Gains in 1/s^2.
    T : float
        Delay in s, >= 0.
    damping : float
        Effective viscous damping c in 1/s, >= 0.
    sample_time : float
        Ts in s, > 0.
    delay_mode : {"round", "linear"}
        Whole samples (nearest) or linear interpolation between the two around t_k - T.
    computation_delay : int
        0 or 1 sample between computing w_k and applying it.

    Returns
    -------
    float
        In 1/s (negative if unstable).

    Raises
    ------
    ValueError
        For a parameter out of range.

    Examples
    --------
    >>> g = tuning.pr_gains(50, 0.7, 196)
    >>> [round(sampled_decay_rate(g.kP, g.kR, g.T, g.damping, 1e-3, mode), 2)
    ...  for mode in ("linear", "round")]
    [69.95, 69.2]
    """
    kP, kR = float(validate.real("kP", kP)), float(validate.real("kR", kR))
    T = float(validate.nonnegative("T", T))
    c = float(validate.nonnegative("damping", damping))
    Ts = float(validate.positive("sample_time", sample_time))
    if delay_mode not in ("round", "linear"):
        raise ValueError(f"delay_mode must be 'round' or 'linear', got {delay_mode!r}")
    if computation_delay not in (0, 1):
        raise ValueError(f"computation_delay must be 0 or 1, got {computation_delay!r}")
    ratio = T / Ts
    if delay_mode == "round":
        n, a = int(math.floor(ratio + 0.5)), 0.0
    else:
        n = int(math.floor(ratio + 1e-9))
        a = max(ratio - n, 0.0)
    F = expm(np.array([[0.0, 1.0, 0.0], [0.0, -c, 1.0], [0.0, 0.0, 0.0]]) * Ts)
    Ad, Bd = F[:2, :2], F[:2, 2]
    m = n + 1                        # stored past errors e_(k-1) ... e_(k-m)
    size = 2 + m + computation_delay
    # w_k as a row over z_k = (e_k, de_k, e_(k-1), ..., e_(k-m)[, w_(k-1)])
    w = np.zeros(size)
    w[0] -= kP
    for lag, weight in ((n, 1.0 - a), (n + 1, a)):
        if weight:
            w[0 if lag == 0 else 1 + lag] += kR * weight
    A = np.zeros((size, size))
    u = w if not computation_delay else np.eye(size)[-1]
    A[:2, :] = np.outer(Bd, u)
    A[:2, :2] += Ad
    A[2, 0] = 1.0                    # e_k becomes e_(k-1)
    for j in range(3, 2 + m):
        A[j, j - 1] = 1.0
    if computation_delay:
        A[-1, :] = w
    rho = np.abs(np.linalg.eigvals(A)).max()
    return -math.log(rho) / Ts


def peak_decay_rate(t, e, t_min=0.0):
    """Exponential decay rate of a decaying oscillation, from the peaks of |e|.

    Fits log|e| at its local maxima after `t_min` by a straight line; minus its slope is
    the decay rate, the real part of the dominant root pair if that pair dominates.

    Parameters
    ----------
    t, e : array_like
        Times (increasing) and response.
    t_min : float
        Peaks before t_min are left out (the transient of the faster roots).

    Returns
    -------
    float
        The decay rate in 1/s.

    See Also
    --------
    envelope_decay_rate : the same from the running maximum of the tail.

    Raises
    ------
    ValueError
        If fewer than three peaks lie after t_min.

    Examples
    --------
    >>> t = np.linspace(0, 5, 5001)
    >>> round(peak_decay_rate(t, np.exp(-0.7 * t) * np.cos(20 * t)), 3)
    0.7
    """
    t, e = np.asarray(t, dtype=float), np.abs(np.asarray(e, dtype=float))
    inner = (e[1:-1] > e[:-2]) & (e[1:-1] >= e[2:]) & (t[1:-1] >= t_min)
    peaks = np.flatnonzero(inner) + 1
    if peaks.size < 3:
        raise ValueError(f"e must have at least 3 peaks after t_min = {t_min}, got {peaks.size}")
    slope = np.polyfit(t[peaks], np.log(e[peaks]), 1)[0]
    return float(-slope)


def envelope_decay_rate(t, e, lo=1e-2, hi=1e-6):
    """Exponential decay rate of a response from the running maximum of its tail.

    The envelope env(t) = max over t' >= t of |e(t')| is fitted by a straight line in
    log scale where it lies between `hi` and `lo` times its start; minus the slope is
    the rate. Unlike `peak_decay_rate` it needs no oscillation.

    Parameters
    ----------
    t, e : array_like
        Times (increasing) and response, of equal length.
    lo, hi : float
        The band of the fit as fractions of the envelope's start, 0 < hi < lo <= 1.

    Returns
    -------
    float
        The decay rate in 1/s.

    Raises
    ------
    ValueError
        If the band holds fewer than 3 samples, or lo, hi are out of range.

    See Also
    --------
    peak_decay_rate : the same from the peaks of |e|.

    Examples
    --------
    >>> t = np.linspace(0, 5, 5001)
    >>> round(envelope_decay_rate(t, np.exp(-3 * t)), 6)
    3.0
    """
    t, e = np.asarray(t, dtype=float), np.abs(np.asarray(e, dtype=float))
    if t.shape != e.shape or t.ndim != 1:
        raise ValueError(f"t and e must be 1-D arrays of equal length, got shapes {t.shape} and {e.shape}")
    lo, hi = float(validate.positive("lo", lo)), float(validate.positive("hi", hi))
    if not hi < lo <= 1:
        raise ValueError(f"need 0 < hi < lo <= 1, got lo = {lo}, hi = {hi}")
    env = np.maximum.accumulate(e[::-1])[::-1]
    band = (env < lo * env[0]) & (env > hi * env[0])
    if band.sum() < 3:
        raise ValueError(f"the envelope holds {band.sum()} samples between {hi:g} and {lo:g} "
                         "of its start; at least 3 are needed (a longer or faster-decaying response)")
    return float(-np.polyfit(t[band], np.log(env[band]), 1)[0])


def weighted_fit_residual(t, e, s, degree=2, t_min=0.1):
    """How far e(t) e^{st} is from a polynomial of `degree` in t, for t > t_min.

    A root of multiplicity m at -s, dominant, makes the weighted response a polynomial
    of degree m - 1 once the faster roots have died out: the triple root of the tuning
    rule leaves a quadratic.

    Parameters
    ----------
    t, e : array_like
        Times (increasing) and response, of equal length.
    s : float
        The weight's exponent in 1/s (the decay rate to test).
    degree : int
        Degree of the fitted polynomial, >= 0.
    t_min : float
        Start of the fit in s; at least degree + 2 samples must lie after it.

    Returns
    -------
    float
        max |fit - e e^{st}| / max |e e^{st}| over t > t_min (least-squares fit).

    See Also
    --------
    peak_decay_rate, envelope_decay_rate

    Examples
    --------
    >>> t = np.linspace(0, 1, 101)
    >>> bool(weighted_fit_residual(t, (1 + t + t**2) * np.exp(-50 * t), 50.0) < 1e-12)
    True
    """
    t, e = np.asarray(t, dtype=float), np.asarray(e, dtype=float)
    if t.shape != e.shape or t.ndim != 1:
        raise ValueError(f"t and e must be 1-D arrays of equal length, got shapes {t.shape} and {e.shape}")
    s = float(validate.finite("s", s))
    if not (isinstance(degree, (int, np.integer)) and degree >= 0):
        raise ValueError(f"degree must be an integer >= 0, got {degree!r}")
    late = t > float(validate.finite("t_min", t_min))
    if late.sum() < degree + 2:
        raise ValueError(f"t_min must leave at least degree + 2 = {degree + 2} samples, got {late.sum()}")
    weighted = e[late] * np.exp(s * t[late])
    fit = np.polyval(np.polyfit(t[late], weighted, degree), t[late])
    return float(np.max(np.abs(fit - weighted)) / np.max(np.abs(weighted)))
