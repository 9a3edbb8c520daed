"""Input checks shared by the package: every bad value raises a ValueError that names
the parameter and its valid range, so nothing is clipped or turned into NaN.

Examples
--------
>>> positive("nu", [50, 45])
array([50., 45.])
>>> positive("nu", -1.0)
Traceback (most recent call last):
...
ValueError: nu must be > 0, got -1
"""
import math

import numpy as np

__all__ = ["finite", "real", "positive", "nonnegative", "check", "joint_array", "joint_pair",
           "broadcast_joints", "show"]


def finite(name, value):
    """`value` as a float array of any shape; finite, else ValueError."""
    if type(value) is float and math.isfinite(value):   # the common case, without numpy's checks
        return np.array(value)
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or a sequence of them, got {value!r}") from None
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite, got {show(array)}")
    return array


def real(name, value):
    """`value` as a float scalar or 1-D float array; finite, else ValueError."""
    array = finite(name, value)
    if array.ndim > 1:
        raise ValueError(f"{name} must be a scalar or a 1-D sequence, got shape {array.shape}")
    if array.size == 0:
        raise ValueError(f"{name} must not be empty")
    return array


def check(name, array, ok, valid_range):
    """Raise ValueError naming `name` and `valid_range` unless `ok` holds everywhere."""
    if not (ok.all() if hasattr(ok, "all") else np.all(ok)):
        raise ValueError(f"{name} must be {valid_range}, got {show(array)}")
    return array


def positive(name, value):
    """`value` as by `real`, and > 0."""
    array = real(name, value)
    return check(name, array, array > 0, "> 0")


def nonnegative(name, value):
    """`value` as by `real`, and >= 0."""
    array = real(name, value)
    return check(name, array, array >= 0, ">= 0")


def joint_array(name, value):
    """`value` as a finite float array whose last axis holds one entry per joint (2).

    Examples
    --------
    >>> joint_array("q", [[0, 1], [2, 3]]).shape
    (2, 2)
    """
    array = finite(name, value)
    if array.ndim == 0 or array.shape[-1] != 2:
        raise ValueError(f"{name} must have a last axis of length 2 (one entry per joint), "
                         f"got shape {array.shape}")
    return array


def joint_pair(name, value, rule=real):
    """`value` as two floats (joint 1, joint 2), each checked by `rule` (e.g. `positive`).

    Examples
    --------
    >>> joint_pair("tau_max", (4.412, 0.294), positive)
    (4.412, 0.294)
    """
    v = rule(name, value)
    if v.shape != (2,):
        raise ValueError(f"{name} must hold 2 entries (joint 1, joint 2), got {show(v)}")
    return float(v[0]), float(v[1])


def broadcast_joints(**arrays):
    """Broadcast scalars and per-joint sequences to one length, naming a mismatch."""
    try:
        return np.broadcast_arrays(*arrays.values())
    except ValueError:
        lengths = ", ".join(f"{k}: {np.size(v)}" for k, v in arrays.items())
        raise ValueError(
            f"{', '.join(arrays)} must be scalars or sequences of one length, got {lengths}"
        ) from None


def show(value):
    """A short text of a scalar or 1-D array for error messages: 3125 or [3125, 2531.25]."""
    array = np.asarray(value)
    if array.ndim == 0:
        return f"{array.item():.6g}" if np.issubdtype(array.dtype, np.number) else repr(array.item())
    if array.size > 6:
        return f"an array of shape {array.shape}"
    return "[" + ", ".join(f"{v:.6g}" for v in array.ravel()) + "]"
