"""Statistics over noise seeds for Section V's comparison: every figure of merit as a
median with a 90 % interval, and the verdict on each of the paper's claims.

A bench run depends on its noise (`prr.hardware.EncoderReading`, seeded). `seed_spread`
runs the comparison's settings on the bench once per seed k = 0, 1, ..., n - 1
(`Bench.paper(seed=k)`, the runs of one seed in one `prr.simulate.simulate_batch`) and
keeps, per seed, the figures of merit of `prr.metrics.summary` and the claim quantities
of `prr.experiments.comparison_claims`. The runs are deterministic and do not depend on
the number of workers; within a seed every setting meets the same noise (common random
numbers).

`interval` is the median and the central 90 % interval of the values over seeds: the
5th and 95th percentiles by numpy's default ("linear", Hyndman and Fan's definition 7),
the p-quantile of n sorted values x_0 <= ... <= x_(n-1) being x_i + f (x_(i+1) - x_i)
with i + f = (n - 1) p. With 20 seeds the 5 % point lies 0.95 of the way from the
smallest value to the next. The interval is the spread of single runs, not an error bar
on the median: it says what one run on the bench (the paper shows one per setting) can
give.

`verdict` reads a claim "A < B" (or "A > B", "A ~ B") from the per-seed values of A and B:

* "confirmed" when the two 90 % intervals separate in the claim's favour (A's 95th
  percentile below B's 5th), "contradicted" when they separate against it, "not decided
  by this bench" otherwise (the default, ``paired=False``, which the book uses);
* with ``paired=True``, from the 90 % interval of the per-seed difference A - B (common
  random numbers): confirmed when it lies below 0, contradicted when above;
* "A ~ B" (similar, Figure 17's "similar behavior"): contradicted when the intervals
  separate, confirmed when each median lies inside the other's interval, not decided
  otherwise.

`CLAIMS` lists the paper's claims of Section V as such comparisons, one per joint, and
`check` gives each its intervals and verdict.

References
----------
Section V and Figures 7, 13-18 of "Proportional Retarded Control of Robot Manipulators".
Hyndman, R. J. and Fan, Y. (1996), Sample quantiles in statistical packages, The
American Statistician 50 (4), 361-365.

Examples
--------
>>> a, b = np.arange(20.0), np.arange(20.0) + 30
>>> verdict(a, b), verdict(b, a), verdict(a, a + 1)
('confirmed', 'contradicted', 'not decided by this bench')
"""
from dataclasses import dataclass, replace

import numpy as np

from . import experiments, metrics, validate
from .experiments import SETTINGS
from .hardware import Bench

__all__ = ["SEEDS", "SENSITIVITY_SEEDS", "LEVEL", "MAX_RUNS", "VERDICTS", "MEASURES", "UNITS",
           "SYMBOLS", "Interval", "formatted",
           "interval", "verdict", "SeedSpread", "seed_spread", "Claim", "CLAIMS", "ClaimCheck",
           "check"]

SEEDS = 20
"""Noise seeds (0, 1, ..., SEEDS - 1) behind each statistic of the comparison chapter."""
SENSITIVITY_SEEDS = 8
"""Noise seeds behind each verdict of the sensitivity study (`prr.sensitivity`)."""
LEVEL = 0.90
"""Coverage of the central interval: from the 5th to the 95th percentile."""
MAX_RUNS = 4000
"""Most simulations one `seed_spread` call may start (seeds x settings)."""
VERDICTS = ("confirmed", "contradicted", "not decided by this bench")
"""The verdict words, in the order: claim holds, claim fails, the spread cannot tell."""
MEASURES = ("isi", "peak_error", "tau_rms", "power_above", "peak_hz", "saturation",
            "low_share", "plateau", "ripple", "power_ratio")
"""The per-seed quantities of a `SeedSpread`: those of `prr.metrics.summary`, then those
of `prr.experiments.comparison_claims` (``power_ratio`` for the PD+G settings only)."""
RELATIONS = ("less", "greater", "similar")
UNITS = {"isi": (1e6, "10⁻⁶ rad² s", "f", 2), "peak_error": (1e3, "mrad", "f", 2),
         "tau_rms": (1.0, "N m", "f", 3), "power_above": (1.0, "N² m²", "e", 2),
         "peak_hz": (1.0, "Hz", "f", 0), "saturation": (100.0, "% of time", "f", 1),
         "low_share": (100.0, "% below 10 Hz", "f", 1), "plateau": (1.0, "N² m²/Hz", "e", 2),
         "ripple": (1e3, "mrad", "f", 4), "power_ratio": (1.0, "", "f", 0)}
"""How the book shows each measure: (scale, unit after scaling, style, digits) for
`Interval.text`."""
SYMBOLS = {"less": "<", "greater": ">", "similar": "≈"}
"""The sign of each relation of a `Claim`."""


@dataclass(frozen=True)
class Interval:
    """A median and a central interval over seeds.

    Attributes
    ----------
    median, low, high : float or ndarray
        The median and the (1 - level)/2 and (1 + level)/2 quantiles.
    level : float
        The coverage, 0 < level < 1.
    n : int
        The number of values (seeds).

    Examples
    --------
    >>> interval([1.0, 2.0, 3.0, 4.0, 5.0]).text()
    '3.00 [1.20, 4.80]'
    """

    median: object
    low: object
    high: object
    level: float
    n: int

    def text(self, scale=1.0, digits=2, style="f"):
        """The interval as ``median [low, high]``, each times `scale`.

        Parameters
        ----------
        scale : float
            Factor applied to the three numbers (e.g. 1e3 for mrad).
        digits : int
            Digits after the decimal point ("f", "e") or significant digits ("g"), >= 0.
        style : {"f", "e", "g"}
            Python's fixed, exponent or general format.

        Returns
        -------
        str
            One entry; for per-joint values use one joint's `Interval`.

        Raises
        ------
        ValueError
            If the interval holds more than one value per end, `digits` is negative or
            `style` unknown.
        """
        digits = validate.integer("digits", digits, low=0)
        style = validate.choice("style", style, ("f", "e", "g"))
        if np.ndim(self.median):
            raise ValueError("text needs an interval of one quantity; select a joint first")
        m, lo, hi = (scale * float(v) for v in (self.median, self.low, self.high))
        return f"{m:.{digits}{style}} [{lo:.{digits}{style}}, {hi:.{digits}{style}}]"


def interval(values, level=LEVEL):
    """The median and central interval of values over seeds (axis 0).

    Parameters
    ----------
    values : array_like, shape (n, ...)
        One row per seed, n >= 2, finite.
    level : float
        Coverage of the interval, 0 < level < 1; default 0.90 (5th to 95th percentile).

    Returns
    -------
    Interval
        Quantiles by numpy's "linear" method (see the module notes), of the shape of a row.

    Raises
    ------
    ValueError
        If `values` has fewer than 2 rows or a value is not finite, or `level` is out of range.

    Examples
    --------
    >>> i = interval(np.arange(21.0))
    >>> float(i.median), float(i.low), float(i.high)
    (10.0, 1.0, 19.0)
    """
    level = float(validate.real("level", level))
    if not 0 < level < 1:
        raise ValueError(f"level must lie in (0, 1), got {level!r}")
    v = np.asarray(validate.finite("values", values), dtype=float)
    if v.ndim == 0 or v.shape[0] < 2:
        raise ValueError(f"values must hold at least 2 rows (seeds), got shape {v.shape}")
    m, lo, hi = np.quantile(v, [0.5, (1 - level) / 2, (1 + level) / 2], axis=0)
    if v.ndim == 1:
        m, lo, hi = float(m), float(lo), float(hi)
    return Interval(m, lo, hi, level, v.shape[0])


def formatted(one, measure):
    """An interval of a measure as the book shows it (`UNITS`), e.g. ``21.15 [20.27, 21.62]``.

    Parameters
    ----------
    one : Interval
        Of one quantity (one joint).
    measure : str
        A key of `UNITS`.

    Returns
    -------
    str
        ``median [5 %, 95 %]`` in the unit of `UNITS`.

    Raises
    ------
    ValueError
        If `measure` is unknown, or as `Interval.text` raises.

    Examples
    --------
    >>> formatted(interval([1e-3, 2e-3, 3e-3]), "peak_error")
    '2.00 [1.10, 2.90]'
    """
    measure = validate.choice("measure", measure, tuple(UNITS))
    scale, _, style, digits = UNITS[measure]
    return validate.instance("one", one, Interval).text(scale, digits, style)


def _sample(name, values):
    v = np.asarray(validate.finite(name, values), dtype=float)
    if v.ndim != 1 or v.size < 2:
        raise ValueError(f"{name} must be a 1-D array of at least 2 per-seed values, got shape {v.shape}")
    return v


def verdict(a, b, relation="less", paired=False, level=LEVEL):
    """The verdict on the claim "A relation B" from per-seed values of A and B.

    Parameters
    ----------
    a, b : array_like, shape (n,)
        The per-seed values of the two sides, n >= 2 each (equal n if `paired`).
    relation : {"less", "greater", "similar"}
        The claim: A < B, A > B or A ~ B.
    paired : bool
        False (default): by whether the two intervals separate. True: by the interval
        of the per-seed difference A - B (the seeds matched, common random numbers);
        "less" and "greater" only.
    level : float
        Coverage of the intervals, 0 < level < 1.

    Returns
    -------
    str
        One of `VERDICTS`: "confirmed", "contradicted" or "not decided by this bench"
        (rules in the module notes).

    Raises
    ------
    ValueError
        If `a` or `b` is not a 1-D array of >= 2 finite values, if `relation` is unknown,
        if `paired` is not a bool, is given "similar", or the lengths differ.

    Examples
    --------
    >>> verdict([1.0, 2.0, 3.0], [1.5, 2.5, 3.5], "similar")
    'confirmed'
    >>> verdict([1.0, 2.0, 3.0], [1.5, 2.5, 3.5], paired=True)
    'confirmed'
    """
    a, b = _sample("a", a), _sample("b", b)
    relation = validate.choice("relation", relation, RELATIONS)
    paired = validate.flag("paired", paired)
    confirmed, contradicted, open_ = VERDICTS
    if relation == "greater":
        a, b, relation = b, a, "less"
    if paired:
        if relation == "similar":
            raise ValueError("paired must be False for relation 'similar'")
        if a.size != b.size:
            raise ValueError(f"paired needs as many values in a as in b, got {a.size} and {b.size}")
        d = interval(a - b, level)
        return confirmed if d.high < 0 else contradicted if d.low > 0 else open_
    A, B = interval(a, level), interval(b, level)
    apart = A.high < B.low or B.high < A.low
    if relation == "less":
        return confirmed if A.high < B.low else contradicted if A.low > B.high else open_
    if apart:
        return contradicted
    inside = B.low <= A.median <= B.high and A.low <= B.median <= A.high
    return confirmed if inside else open_


@dataclass(frozen=True)
class SeedSpread:
    """The figures of merit of a comparison, one row per noise seed.

    Attributes
    ----------
    seeds : tuple of int
        The noise seeds, in order.
    labels : tuple of str
        The settings (`prr.experiments.SETTINGS` labels).
    values : dict of str to (dict of str to ndarray)
        Measure (`MEASURES`) -> label -> array of shape (seeds, 2), one column per joint.
        ``power_ratio`` holds the PD+G labels only (and is absent without PR+G).
    """

    seeds: tuple
    labels: tuple
    values: dict

    def sample(self, measure, label, joint):
        """The per-seed values of one measure of one setting and joint.

        Parameters
        ----------
        measure : str
            A key of `values`.
        label : str
            A setting of `labels` (that has the measure).
        joint : {1, 2}
            The joint.

        Returns
        -------
        ndarray, shape (seeds,)

        Raises
        ------
        ValueError
            If the measure, label or joint is not there.
        """
        if measure not in self.values:
            raise ValueError(f"measure must be one of {sorted(self.values)}, got {measure!r}")
        if label not in self.values[measure]:
            raise ValueError(f"label must be one of {list(self.values[measure])} for {measure!r}, got {label!r}")
        joint = validate.integer("joint", joint, low=1, high=2)
        return self.values[measure][label][:, joint - 1]

    def interval(self, measure, label, level=LEVEL):
        """The `Interval` of one measure of one setting, both joints.

        Parameters
        ----------
        measure, label : str
            As in `sample`.
        level : float
            Coverage, 0 < level < 1.

        Returns
        -------
        Interval
            Arrays of shape (2,).

        Raises
        ------
        ValueError
            As `sample` and `interval`.
        """
        return interval(np.column_stack([self.sample(measure, label, j) for j in (1, 2)]), level)

    def head(self, n):
        """The same statistics over the first `n` seeds only.

        Parameters
        ----------
        n : int
            2 <= n <= len(seeds).

        Returns
        -------
        SeedSpread

        Raises
        ------
        ValueError
            If n is out of range.
        """
        n = validate.integer("n", n, low=2, high=len(self.seeds))
        values = {m: {k: v[:n] for k, v in per.items()} for m, per in self.values.items()}
        return SeedSpread(self.seeds[:n], self.labels, values)


def seed_spread(bench=None, seeds=SEEDS, settings=SETTINGS, t_end=25.0, damping=None, workers=1,
                **kwargs):
    """Run the comparison on a bench once per noise seed and keep its figures of merit.

    Parameters
    ----------
    bench : prr.hardware.Bench, optional
        Default `Bench.paper()`; its seed is replaced by each seed in turn.
    seeds : int or sequence of int
        A count n (seeds 0 ... n - 1; default `SEEDS`), or the seeds, each >= 0; at least 2.
    settings : sequence of (label, kind, omega_c)
        As in `prr.experiments.comparison`; default the four of Section V.
    t_end : float
        Length of each run in s, > 0 (25 s is the paper's scenario).
    damping : sequence of 2 float, optional
        A plant damping added to the bench's (`prr.experiments.run`).
    workers : int
        Processes sharing each seed's runs (`prr.simulate.simulate_batch`), >= 1; the
        result does not depend on it.
    **kwargs
        Passed to the controllers (e.g. ``model=``, ``reference=``, ``derivative=``).

    Returns
    -------
    SeedSpread

    Raises
    ------
    ValueError
        If `seeds` is not a count >= 2 or a list of >= 2 distinct integers >= 0, the runs
        would exceed `MAX_RUNS`, or as `prr.experiments.comparison` raises.

    See Also
    --------
    check : the verdicts on the claims.

    Examples
    --------
    >>> s = seed_spread(seeds=2, settings=SETTINGS[2:], t_end=1.5)
    >>> s.seeds, s.values["isi"]["PR+G"].shape
    ((0, 1), (2, 2))
    """
    bench = Bench.paper() if bench is None else validate.instance("bench", bench, Bench)
    if np.ndim(seeds) == 0:
        seeds = tuple(range(validate.integer("seeds", seeds, low=2)))
    else:
        seeds = tuple(validate.integer("seeds", k, low=0) for k in seeds)
        if len(seeds) < 2 or len(set(seeds)) != len(seeds):
            raise ValueError(f"seeds must hold at least 2 distinct seeds, got {seeds!r}")
    settings = list(settings)
    validate.limit("seeds", len(seeds) * len(settings), MAX_RUNS, "runs", "prr.statistics.MAX_RUNS")
    pr = next((s[0] for s in settings if s[1] == "pr"), None)
    rows = {m: {} for m in MEASURES}
    for k in seeds:
        runs = experiments.comparison(replace(bench, seed=k), t_end, settings, damping=damping,
                                      workers=workers, **kwargs)
        claims = experiments.comparison_claims(runs, pr=pr) if pr else None
        summaries = claims.summaries if claims else metrics.summaries(runs)
        for label in runs:
            for m in MEASURES[:6]:
                rows[m].setdefault(label, []).append(summaries[label][m])
            if claims is not None:
                for m in ("low_share", "plateau", "ripple"):
                    rows[m].setdefault(label, []).append(getattr(claims, m)[label])
                if label != pr:
                    rows["power_ratio"].setdefault(label, []).append(claims.power_ratio[label])
    values = {m: {k: np.array(v, dtype=float) for k, v in per.items()} for m, per in rows.items() if per}
    return SeedSpread(seeds, tuple(s[0] for s in settings), values)


@dataclass(frozen=True)
class Claim:
    """One of the paper's claims as a comparison of one measure between two settings.

    Attributes
    ----------
    key : str
        A short name (for tables, glue and tests).
    quote : str
        The paper's words the claim checks.
    measure : str
        A key of `MEASURES`.
    a : str
        The setting on the left.
    relation : {"less", "greater", "similar"}
        The claim: a < b, a > b or a ~ b.
    b : str
        The setting on the right.
    joint : {1, 2}
        The joint.
    """

    key: str
    quote: str
    measure: str
    a: str
    relation: str
    b: str
    joint: int

    def statement(self):
        """The comparison in a line, e.g. ``isi: PD+G, wc = 100 < PR+G``.

        Returns
        -------
        str
        """
        return f"{self.measure}: {self.a} {SYMBOLS[self.relation]} {self.b}"


def _claims():
    PD300, PD100, PDRAW, PR = (s[0] for s in SETTINGS)
    tracking = "PD+G presents better results for trajectory tracking"
    noise = "PR+G torque: clear decrease in noise amplitude"
    low = "its components are concentrated in low frequencies"
    peak = "the PD spectral peak moves from about 80 Hz (300) to about 50 Hz (100)"
    raw = "without filter, high frequencies that affect the system"
    ripple = "the ripple of PR is lower than that of PD (Figure 7)"
    similar = "300 similar to 100; PR+G close to the nominal case (Figures 17, 18)"
    short = {PD300: "pd300", PD100: "pd100", PDRAW: "pdraw", PR: "pr"}
    rows = [("isi", PD300, "less", PR, tracking), ("isi", PD100, "less", PR, tracking),
            ("power_above", PR, "less", PD300, noise), ("power_above", PR, "less", PD100, noise),
            ("power_above", PR, "less", PDRAW, noise),
            ("low_share", PR, "greater", PD300, low), ("low_share", PR, "greater", PD100, low),
            ("peak_hz", PD100, "less", PD300, peak), ("plateau", PD100, "less", PD300, peak),
            ("power_above", PD300, "less", PDRAW, raw), ("isi", PD300, "less", PDRAW, raw),
            ("ripple", PR, "less", PD300, ripple), ("ripple", PR, "less", PD100, ripple),
            ("isi", PD300, "similar", PD100, similar), ("isi", PR, "similar", PD300, similar)]
    # Figure 7's zoom (the ripple) shows joint 1 only; every other claim is on both joints.
    return tuple(Claim(f"{m}_{short[a]}_{rel}_{short[b]}_{j}", quote, m, a, rel, b, j)
                 for m, a, rel, b, quote in rows for j in (1, 2) if j == 1 or quote != ripple)


CLAIMS = _claims()
"""The paper's claims of Section V, each a `Claim` (a comparison on one joint), grouped by
the claim they check."""


@dataclass(frozen=True)
class ClaimCheck:
    """A claim with its statistics and verdict.

    Attributes
    ----------
    claim : Claim
    a, b : Interval
        The intervals of the two sides.
    verdict : str
        One of `VERDICTS`.
    """

    claim: Claim
    a: Interval
    b: Interval
    verdict: str


def check(spread, claims=CLAIMS, paired=False, level=LEVEL):
    """The verdict on each claim from a comparison's statistics.

    Parameters
    ----------
    spread : SeedSpread
        Of the four settings of Section V (or those the claims name).
    claims : sequence of Claim
        Default `CLAIMS`.
    paired : bool
        As in `verdict`; "similar" claims are always judged unpaired.
    level : float
        Coverage of the intervals.

    Returns
    -------
    dict of str to ClaimCheck
        Claim key -> its check, in the order of `claims`.

    Raises
    ------
    ValueError
        If a claim names a measure or setting that `spread` lacks, or as `verdict` raises.

    Examples
    --------
    >>> s = SeedSpread((0, 1, 2), ("x", "y"), {"isi": {"x": np.ones((3, 2)), "y": 2 * np.ones((3, 2))}})
    >>> check(s, [Claim("k", "x tracks better", "isi", "x", "less", "y", 1)])["k"].verdict
    'confirmed'
    """
    validate.instance("spread", spread, SeedSpread)
    out = {}
    for c in claims:
        validate.instance("claims", c, Claim)
        a, b = spread.sample(c.measure, c.a, c.joint), spread.sample(c.measure, c.b, c.joint)
        word = verdict(a, b, c.relation, paired and c.relation != "similar", level)
        out[c.key] = ClaimCheck(c, interval(a, level), interval(b, level), word)
    return out
