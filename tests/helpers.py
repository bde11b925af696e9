"""Shared test helpers: comparing with printed tables, numeric evaluation."""

from __future__ import annotations

import re

import numpy as np
import sympy as sp


def printed_tolerance(text: str) -> tuple[float, float]:
    """Value and half-unit-in-the-last-place of a number as printed in the thesis.

    Understands ``-5.68×10^{-2}`` and ``7.9×10^{-2}`` as well as plain decimals.
    """
    m = re.fullmatch(r"\s*(-?[0-9.]+)\s*(?:×10\^\{(-?\d+)\})?\s*", text)
    if not m:
        raise ValueError(text)
    mant, exp = m.group(1), int(m.group(2) or 0)
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return float(mant) * 10.0**exp, 0.5 * 10.0 ** (exp - decimals) * (1 + 1e-9)


def assert_printed(value: float, text: str, what: str = "") -> None:
    """Assert ``value`` rounds to the printed ``text``."""
    ref, tol = printed_tolerance(text)
    assert abs(value - ref) <= tol + 1e-12, f"{what}: {value!r} does not print as {text}"


def numeric_matrices(eqs, values: dict | None = None) -> dict[str, np.ndarray]:
    """Every matrix of ``eqs`` evaluated with SymPy (30 digits) at ``values`` (names or symbols)."""
    values = {sp.Symbol(k, real=True) if isinstance(k, str) else k: v
              for k, v in (values or {}).items()}
    out = {}
    for name, m in eqs.matrices().items():
        m = m.xreplace(values)
        assert not m.free_symbols, (name, m.free_symbols)
        out[name] = np.array(m.evalf(30), dtype=float).reshape(m.shape)
    return out


def numeric_state_matrix(eqs, values: dict | None = None) -> np.ndarray:
    """A = [[R, S], [-M^-1 K, -M^-1 C]] from the numerically evaluated matrices."""
    n = numeric_matrices(eqs, values)
    MK = np.linalg.solve(n["M"], n["K"])
    MC = np.linalg.solve(n["M"], n["C"])
    return np.block([[n["R"], n["S"]], [-MK, -MC]])


def eigen_quantities(s: complex) -> dict:
    """Thesis Tables B.2/B.4 conventions: omega_n [Hz], zeta, tau [s], period [s] (NaN if real)."""
    real = abs(s.imag) < 1e-10
    return {
        "nfreq": np.nan if real else abs(s) / (2 * np.pi),
        "zeta": np.nan if real else -s.real / abs(s),
        "tau": -1 / s.real,
        "lambda": np.nan if real else 2 * np.pi / abs(s.imag),
    }
