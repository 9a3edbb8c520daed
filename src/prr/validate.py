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
    """`value` as a float array of any shape; finite, else ValueError.

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    value : float or array_like
        The value to check.

    Returns
    -------
    ndarray
        `value` as a float array of its own shape (0-d for a scalar).

    Raises
    ------
    ValueError
        If `value` is not numeric ("must be a real number or a sequence of them") or
        holds NaN or infinity ("must be finite").

    See Also
    --------
    real, joint_array
    """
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
    """`value` as a float scalar or 1-D float array; finite, else ValueError.

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    value : float or sequence of float
        The value to check.

    Returns
    -------
    ndarray, shape () or (n,)
        `value` as a float array.

    Raises
    ------
    ValueError
        As `finite` raises, and if `value` has more than one dimension or is empty.

    See Also
    --------
    finite, positive, nonnegative
    """
    array = finite(name, value)
    if array.ndim > 1:
        raise ValueError(f"{name} must be a scalar or a 1-D sequence, got shape {array.shape}")
    if array.size == 0:
        raise ValueError(f"{name} must not be empty")
    return array


def check(name, array, ok, valid_range):
    """Raise ValueError naming `name` and `valid_range` unless `ok` holds everywhere.

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    array : array_like
        The checked value, shown in the message and returned.
    ok : bool or array of bool
        The condition, element-wise.
    valid_range : str
        The valid range in words, e.g. "> 0"; the message reads
        "<name> must be <valid_range>, got <array>".

    Returns
    -------
    array_like
        `array`, unchanged.

    Raises
    ------
    ValueError
        If any element of `ok` is False.
    """
    if not (ok.all() if hasattr(ok, "all") else np.all(ok)):
        raise ValueError(f"{name} must be {valid_range}, got {show(array)}")
    return array


def positive(name, value):
    """`value` as by `real`, and > 0.

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    value : float or sequence of float
        The value to check.

    Returns
    -------
    ndarray, shape () or (n,)
        `value` as a float array.

    Raises
    ------
    ValueError
        As `real` raises, and "<name> must be > 0" if an entry is <= 0.

    See Also
    --------
    nonnegative, real
    """
    array = real(name, value)
    return check(name, array, array > 0, "> 0")


def nonnegative(name, value):
    """`value` as by `real`, and >= 0.

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    value : float or sequence of float
        The value to check.

    Returns
    -------
    ndarray, shape () or (n,)
        `value` as a float array.

    Raises
    ------
    ValueError
        As `real` raises, and "<name> must be >= 0" if an entry is negative.

    See Also
    --------
    positive, real
    """
    array = real(name, value)
    return check(name, array, array >= 0, ">= 0")


def joint_array(name, value):
    """`value` as a finite float array whose last axis holds one entry per joint (2).

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    value : array_like, shape (..., 2)
        E.g. joint angles in rad, one row per sample.

    Returns
    -------
    ndarray, shape (..., 2)
        `value` as a float array.

    Raises
    ------
    ValueError
        As `finite` raises, and if `value` is a scalar or its last axis is not of
        length 2.

    See Also
    --------
    joint_pair, finite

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

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    value : sequence of 2 float
        One entry per joint.
    rule : callable
        ``rule(name, value) -> ndarray``, e.g. `real` (default), `positive` or
        `nonnegative`.

    Returns
    -------
    tuple of 2 float
        (joint 1, joint 2).

    Raises
    ------
    ValueError
        As `rule` raises, and if `value` does not hold exactly 2 entries.

    See Also
    --------
    joint_array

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
    """Broadcast scalars and per-joint sequences to one length, naming a mismatch.

    Parameters
    ----------
    **arrays : array_like
        The values by parameter name, e.g. ``nu=nu, delta=delta``.

    Returns
    -------
    list of ndarray
        The broadcast arrays, in the order given.

    Raises
    ------
    ValueError
        If the shapes do not broadcast; the message names every parameter and its size.
    """
    try:
        return np.broadcast_arrays(*arrays.values())
    except ValueError:
        lengths = ", ".join(f"{k}: {np.size(v)}" for k, v in arrays.items())
        raise ValueError(
            f"{', '.join(arrays)} must be scalars or sequences of one length, got {lengths}"
        ) from None


def show(value):
    """A short text of a scalar or 1-D array for error messages: 3125 or [3125, 2531.25].

    Parameters
    ----------
    value : object
        A number, a sequence of numbers or any other scalar object.

    Returns
    -------
    str
        Numbers with 6 significant digits, other scalars by repr, arrays of more than 6
        entries as "an array of shape (...)".
    """
    array = np.asarray(value)
    if array.ndim == 0:
        return f"{array.item():.6g}" if np.issubdtype(array.dtype, np.number) else repr(array.item())
    if array.size > 6:
        return f"an array of shape {array.shape}"
    return "[" + ", ".join(f"{v:.6g}" for v in array.ravel()) + "]"
