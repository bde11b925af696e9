"""The runtime checks of the items' conditions on symbolic fields (a thickness positive).

Like :mod:`symeom.numeric._evaluation`, everything here is copied verbatim into
every generated module, so it may use only NumPy and the error classes.  The
conditions come from ``Equations.conditions`` (:mod:`symeom.symbolic.conditions`);
:mod:`symeom.numeric._condition_source` writes their table ``_CONDITIONS`` and
their kernel ``_condition_kernel``, which gives the bounded values at once for
the whole batch, so the check costs one kernel call and a few array comparisons.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..errors import InertiaError, MaterialError, ModelError


def _condition_error(name: str) -> type[ModelError]:
    """The error class an item raises for a value outside its condition, by name."""
    return {"InertiaError": InertiaError, "MaterialError": MaterialError}.get(name, ModelError)


def _inertia_checks(values: tuple, kind: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per point: not positive semi-definite, triangle inequality violated, and the sorted
    principal moments, of ``kind`` "triangle" (three principal moments) or "inertia"
    (``Ixx, Iyy, Izz, Ixy, Iyz, Izx``)."""
    parts = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in values))
    if kind == "triangle":
        ev = np.sort(np.stack(parts, axis=-1), axis=-1)
        indefinite = np.zeros(ev.shape[:-1], bool)
    else:
        ixx, iyy, izz, ixy, iyz, izx = parts
        J = np.stack([ixx, -ixy, -izx, -ixy, iyy, -iyz, -izx, -iyz, izz], axis=-1)
        J = np.where(np.isfinite(J), J, 0.0).reshape(ixx.shape + (3, 3))
        ev = np.linalg.eigvalsh(J)
        indefinite = ev[..., 0] < -1e-9 * np.maximum(np.abs(ev).max(axis=-1), 1e-300)
    triangle = (ev[..., 0] > 0) & (ev[..., 2] > (ev[..., 0] + ev[..., 1]) * (1 + 1e-9))
    return indefinite, triangle & ~indefinite, ev


def _eigenvalues3(a: float, b: float, c: float, d: float, e: float, f: float
                  ) -> tuple[float, float, float]:
    """Ascending eigenvalues of the symmetric ``[[a, d, f], [d, b, e], [f, e, c]]`` in closed
    form (the trigonometric solution of the characteristic cubic; O. K. Smith, 1961)."""
    off = d * d + e * e + f * f
    if off == 0:
        lo, mid, hi = sorted((a, b, c))
        return lo, mid, hi
    q = (a + b + c) / 3
    p = math.sqrt(((a - q) ** 2 + (b - q) ** 2 + (c - q) ** 2 + 2 * off) / 6)
    if p == 0:
        return q, q, q
    a, b, c = (a - q) / p, (b - q) / p, (c - q) / p
    d, e, f = d / p, e / p, f / p
    r = (a * (b * c - e * e) - d * (d * c - e * f) + f * (d * e - b * f)) / 2
    phi = math.acos(min(1.0, max(-1.0, r))) / 3
    hi = q + 2 * p * math.cos(phi)
    lo = q + 2 * p * math.cos(phi + 2 * math.pi / 3)
    return lo, 3 * q - hi - lo, hi


def _all_hold(conditions: tuple, results: tuple) -> bool:
    """Whether every condition holds at a single point (plain floats: a few microseconds;
    NaN counts as holding, as in the batch check, and is refused where it is computed)."""
    k = 0
    for _, _, kind, bounds, *_ in conditions:
        if kind == "range":
            v = float(results[k])
            k += 1
            lower, lower_strict, upper, upper_strict = bounds
            if lower is not None and (v <= lower if lower_strict else v < lower):
                return False
            if upper is not None and (v >= upper if upper_strict else v > upper):
                return False
            continue
        if kind == "triangle":
            lo, mid, hi = sorted(float(x) for x in results[k : k + 3])
            k += 3
        else:
            ixx, iyy, izz, ixy, iyz, izx = (float(x) for x in results[k : k + 6])
            k += 6
            lo, mid, hi = _eigenvalues3(ixx, iyy, izz, -ixy, -iyz, -izx)
            if lo < -1e-9 * max(abs(lo), abs(hi), 1e-300):
                return False
        if lo > 0 and hi > (lo + mid) * (1 + 1e-9):
            return False
    return True


def _condition_problems(model: Any, values: list[np.ndarray], batch: tuple[int, ...],
                        offset: int = 0) -> tuple[list[np.ndarray], list]:
    """The items' conditions on the symbolic fields of ``model``'s equations (a thickness
    positive, a Poisson ratio in range, an inertia matrix positive semi-definite).

    Returns the masks of the points that violate one and the problems, as
    :meth:`_checked` collects them; at a single point (``batch == ()``) the first
    violation raises the item's error, naming the item, the field and the value.
    """
    kernel = model._condition_kernel
    if not model._conditions or kernel is None:
        return [], []
    with np.errstate(all="ignore"):
        results = kernel(*values)
    if not batch and _all_hold(model._conditions, results):  # the common case, in floats
        return [], []
    masks, problems, k = [], [], 0
    for item, field, kind, bounds, error, requirement, names in model._conditions:
        n = {"range": 1, "triangle": 3}.get(kind, 6)
        vals, k = results[k : k + n], k + n
        if kind == "range":
            v = np.asarray(vals[0], dtype=float)
            lower, lower_strict, upper, upper_strict = bounds
            with np.errstate(invalid="ignore"):
                bad = np.zeros(v.shape, bool)
                if lower is not None:
                    bad = bad | ((v <= lower) if lower_strict else (v < lower))
                if upper is not None:
                    bad = bad | ((v >= upper) if upper_strict else (v > upper))
        else:
            indefinite, triangle, ev = _inertia_checks(vals, kind)
            bad = indefinite | triangle
        if not bad.any():
            continue
        texts = []
        for index in np.argwhere(bad)[:3]:
            index = tuple(index)
            if kind == "range":
                what = f"{field} {requirement}, got {float(v[index]):.6g}"
            else:
                moments = ", ".join(f"{e:.6g}" for e in ev[index])
                what = (f"inertia matrix is not positive semi-definite (eigenvalues "
                        f"{moments})" if indefinite[index] else
                        f"principal moments of inertia {moments} violate the triangle "
                        "inequality: no body has them")
            at = model._point(values, names, bad.shape, index, offset)
            if not batch:
                raise _condition_error(error)(item, f"{what} (model {model.name!r}, at {at})")
            texts.append((_condition_error(error), f"item {item!r}: {what} at {at}"))
        masks.append(bad)
        problems.append((texts, int(bad.sum()) * int(np.prod(batch) // max(bad.size, 1))))
    return masks, problems


#: What a generated module copies of this module, in this order.
CONDITION_RUNTIME = (_condition_error, _inertia_checks, _eigenvalues3, _all_hold,
                     _condition_problems)
