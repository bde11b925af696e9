"""Modal analysis: eigenvalues in the thesis's table conventions.

Mode shapes, steady-state gains, zeros and Hankel values are in :mod:`.gains`.

Conventions follow the thesis Appendix B (Tables B.1-B.4) and EoM's ``write_output``:

* ``real``, ``imag`` : Re(s), Im(s) in rad/s; ``real_hz``, ``imag_hz`` = Re/2π, Im/2π.
* ``omega_n_hz`` : natural frequency ``|s| / 2π`` in Hz.
* ``zeta`` : damping ratio ``-Re(s) / |s|`` (negative = unstable).
* ``tau_s`` : time constant ``-1 / Re(s)`` in s (negative = unstable, ``inf`` if Re = 0).
* ``period_s`` : damped period ``2π / |Im(s)|`` in s (EoM's "lambda").
* Real roots (``|Im(s)| <= 1e-10``) get NaN for ``omega_n_hz``, ``zeta`` and ``period_s``;
  ``tau_s`` is still ``-1/Re(s)``.  Oscillatory roots are listed twice (both conjugates).
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
from scipy.optimize import linear_sum_assignment

from ._core import state_matrix
from .deflation import nonzero_roots

__all__ = [
    "ModalRow",
    "ModalTable",
    "modal_order",
    "modal_properties",
    "modal_table",
]

#: |Im(s)| at or below this is a real root (thesis/2019 EoM convention).
IMAG_TOL = 1e-10

_COLUMNS = (
    ("real", "real [rad/s]"),
    ("imag", "imag [rad/s]"),
    ("real_hz", "real [Hz]"),
    ("imag_hz", "imag [Hz]"),
    ("omega_n_hz", "omega_n [Hz]"),
    ("zeta", "zeta [-]"),
    ("tau_s", "tau [s]"),
    ("period_s", "period [s]"),
)


def modal_properties(eigenvalues: Any, imag_tol: float = IMAG_TOL) -> dict[str, np.ndarray]:
    """Modal quantities of eigenvalues of any shape (element-wise).

    Parameters
    ----------
    eigenvalues : array_like of complex
        Eigenvalues ``s`` [rad/s].
    imag_tol : float
        Roots with ``|Im(s)| <= imag_tol`` are treated as real.

    Returns
    -------
    dict of ndarray
        Keys ``real``, ``imag`` [rad/s], ``real_hz``, ``imag_hz`` [Hz], ``omega_n_hz`` [Hz],
        ``zeta`` [-], ``tau_s`` [s] and ``period_s`` [s], each with the shape of the input.
        Real roots have NaN ``omega_n_hz``, ``zeta`` and ``period_s``; a root with Re = 0
        has ``tau_s = inf``.

    Examples
    --------
    >>> p = modal_properties([-1 + 2j, -3.0])
    >>> float(p["zeta"][0]), bool(np.isnan(p["zeta"][1])), float(p["tau_s"][1])
    (0.4472135954999579, True, 0.3333333333333333)
    """
    s = np.asarray(eigenvalues, dtype=complex)
    re, im = s.real, s.imag
    mag = np.abs(s)
    real_root = np.abs(im) <= imag_tol
    with np.errstate(divide="ignore", invalid="ignore"):
        omega_n = mag / (2 * np.pi)
        zeta = -re / mag
        tau = np.where(re == 0, np.inf, -1.0 / np.where(re == 0, 1.0, re))
        period = 2 * np.pi / np.abs(im)
    nan = np.full(s.shape, np.nan)
    return {
        "real": re.copy(),
        "imag": im.copy(),
        "real_hz": re / (2 * np.pi),
        "imag_hz": im / (2 * np.pi),
        "omega_n_hz": np.where(real_root, nan, omega_n),
        "zeta": np.where(real_root, nan, zeta),
        "tau_s": tau,
        "period_s": np.where(real_root, nan, period),
    }


def modal_order(eigenvalues: Any, imag_tol: float = IMAG_TOL) -> np.ndarray:
    """Deterministic display order of a 1-D set of eigenvalues.

    Order: by descending ``|s|``; complex-conjugate pairs are kept together with the
    positive-imaginary member first; ties in ``|s|`` are broken by descending ``Im`` and
    then ascending ``Re``.  Conjugates are paired explicitly (minimal-distance assignment),
    so roundoff in ``|s|`` cannot separate them.

    Parameters
    ----------
    eigenvalues : array_like, shape (n,)
    imag_tol : float
        ``|Im(s)| <= imag_tol`` counts as a real root.

    Returns
    -------
    ndarray of int, shape (n,)
        Permutation such that ``eigenvalues[order]`` is sorted.

    Examples
    --------
    >>> s = np.array([-1.0, -1 - 5j, -2 + 1j, -1 + 5j, -2 - 1j])
    >>> s[modal_order(s)]
    array([-1.+5.j, -1.-5.j, -2.+1.j, -2.-1.j, -1.+0.j])
    """
    s = np.asarray(eigenvalues, dtype=complex).ravel()
    idx = np.arange(s.size)
    pos = idx[s.imag > imag_tol]
    neg = idx[s.imag < -imag_tol]
    real = idx[np.abs(s.imag) <= imag_tol]
    units: list[tuple[float, float, float, list[int]]] = []
    if pos.size == neg.size and pos.size:
        cost = np.abs(s[pos][:, None] - np.conj(s[neg])[None, :])
        r, c = linear_sum_assignment(cost)
        for i, j in zip(r, c, strict=True):
            rep = s[pos[i]]
            units.append((-abs(rep), -rep.imag, rep.real, [int(pos[i]), int(neg[j])]))
    else:
        for i in np.concatenate([pos, neg]):
            rep = s[i]
            units.append((-abs(rep), -rep.imag, rep.real, [int(i)]))
    for i in real:
        rep = s[i]
        units.append((-abs(rep), -rep.imag, rep.real, [int(i)]))
    units.sort(key=lambda u: (u[0], u[1], u[2]))
    return np.array([i for u in units for i in u[3]], dtype=int)


class ModalRow(NamedTuple):
    """One row of a :class:`ModalTable` (units as in the column names)."""

    num: int
    eigenvalue: complex
    real: float
    imag: float
    real_hz: float
    imag_hz: float
    omega_n_hz: float
    zeta: float
    tau_s: float
    period_s: float


def _fmt(x: float, width: int = 12) -> str:
    if isinstance(x, float) and np.isnan(x):
        return f"{'NaN':>{width}}"
    if isinstance(x, float) and np.isinf(x):
        return f"{('inf' if x > 0 else '-inf'):>{width}}"
    if x == 0:
        return f"{'0':>{width}}"
    return f"{x:>{width}.4g}"


@dataclass
class ModalTable:
    """Eigenvalue table in the thesis Appendix B conventions.

    Attributes
    ----------
    eigenvalues : ndarray of complex, shape (n,)
        Eigenvalues [rad/s] in display order (see :func:`modal_order`).
    params : dict
        Parameter values used (for compiled models), informational.
    imag_tol : float
        Real-root tolerance on ``|Im|``.

    Examples
    --------
    >>> import control
    >>> tab = modal_table(control.ss([[0, 1], [-4, -0.4]], [[0], [1]], [[1, 0]], [[0]]))
    >>> [round(r.omega_n_hz * 2 * np.pi, 6) for r in tab.rows]
    [2.0, 2.0]
    """

    eigenvalues: np.ndarray
    params: dict[str, Any]
    imag_tol: float = IMAG_TOL

    @property
    def properties(self) -> dict[str, np.ndarray]:
        """Column arrays (see :func:`modal_properties`)."""
        return modal_properties(self.eigenvalues, self.imag_tol)

    def __getattr__(self, name: str) -> np.ndarray:
        # column access: tab.zeta, tab.omega_n_hz, ...
        if name in dict(_COLUMNS):
            return self.properties[name]
        raise AttributeError(name)

    def __len__(self) -> int:
        return len(self.eigenvalues)

    def __getitem__(self, i: int) -> ModalRow:
        """Row ``i`` (0-based; ``row.num`` is 1-based)."""
        return self.rows[i]

    @property
    def rows(self) -> list[ModalRow]:
        """List of :class:`ModalRow`, numbered from 1 like the thesis tables."""
        p = self.properties
        return [
            ModalRow(
                i + 1,
                complex(s),
                *(float(p[key][i]) for key, _ in _COLUMNS),
            )
            for i, s in enumerate(self.eigenvalues)
        ]

    def _header(self) -> list[str]:
        return ["num"] + [label for _, label in _COLUMNS]

    def _cells(self) -> list[list[str]]:
        return [
            [str(r.num)] + [_fmt(getattr(r, key), 0).strip() for key, _ in _COLUMNS]
            for r in self.rows
        ]

    def __repr__(self) -> str:
        head = f"{'num':>4}" + "".join(f"{label:>14}" for _, label in _COLUMNS)
        lines = [head, "-" * len(head)]
        for r in self.rows:
            lines.append(f"{r.num:>4}" + "".join(_fmt(getattr(r, key), 14) for key, _ in _COLUMNS))
        if self.params:
            par = ", ".join(f"{k}={v}" for k, v in self.params.items())
            lines.insert(0, f"ModalTable ({par})")
        else:
            lines.insert(0, "ModalTable")
        lines.append(f"Real roots (|imag| <= {self.imag_tol:g}) have NaN omega_n, zeta, period;")
        lines.append("negative tau denotes an unstable root.")
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        """The table as HTML, so a notebook cell that ends in a modal table shows it."""
        head = "".join(f"<th>{html.escape(h)}</th>" for h in self._header())
        body = "".join("<tr>" + "".join(f"<td style='text-align:right'>{html.escape(c)}</td>"
                                        for c in row) + "</tr>" for row in self._cells())
        par = ", ".join(f"{k} = {v}" for k, v in self.params.items())
        cap = f"<caption>modal table at {html.escape(par)}</caption>" if par else ""
        return (f"<table class='symeom-modal'>{cap}<thead><tr>{head}</tr></thead>"
                f"<tbody>{body}</tbody></table>")

    def to_markdown(self) -> str:
        """GitHub-flavoured Markdown table (4 significant digits).

        Examples
        --------
        >>> import control
        >>> md = modal_table(control.ss([[-2.0]], [[1.0]], [[1.0]], [[0.0]])).to_markdown()
        >>> md.splitlines()[2]
        '| 1 | -2 | 0 | -0.3183 | 0 | NaN | NaN | 0.5 | NaN |'
        """
        head = self._header()
        lines = ["| " + " | ".join(head) + " |", "|" + "|".join("---:" for _ in head) + "|"]
        lines += ["| " + " | ".join(c) + " |" for c in self._cells()]
        return "\n".join(lines)

    def to_latex(self, caption: str | None = None, label: str | None = None) -> str:
        """LaTeX ``table``/``tabular`` (booktabs rules) like thesis Tables B.1-B.4.

        Examples
        --------
        >>> import control
        >>> tex = modal_table(control.ss([[-2.0]], [[1.0]], [[1.0]], [[0.0]])).to_latex()
        >>> "\\\\toprule" in tex
        True
        """
        head = [
            "num",
            r"real [rad/s]",
            r"imag [rad/s]",
            r"real [Hz]",
            r"imag [Hz]",
            r"$\omega_n$ [Hz]",
            r"$\zeta$",
            r"$\tau$ [s]",
            r"period [s]",
        ]

        def tex(cell: str) -> str:
            if "e" in cell and cell not in ("NaN", "inf", "-inf"):
                mant, exp = cell.split("e")
                return rf"${mant}\times 10^{{{int(exp)}}}$"
            if cell == "inf":
                return r"$\infty$"
            if cell == "-inf":
                return r"$-\infty$"
            return cell

        lines = [r"\begin{table}[htbp]", r"\centering"]
        if caption:
            lines.append(rf"\caption{{{caption}}}")
        if label:
            lines.append(rf"\label{{{label}}}")
        lines += [
            r"\begin{tabular}{" + "r" * len(head) + "}",
            r"\toprule",
            " & ".join(head) + r" \\",
            r"\midrule",
        ]
        lines += [" & ".join(tex(c) for c in row) + r" \\" for row in self._cells()]
        lines += [r"\bottomrule", r"\end{tabular}", r"\end{table}"]
        return "\n".join(lines)

    def to_pandas(self):
        """Return a ``pandas.DataFrame`` (index ``num`` from 1).

        Raises
        ------
        ImportError
            If pandas is not installed (it is an optional dependency).

        Examples
        --------
        >>> import control
        >>> df = modal_table(control.ss([[-2.0]], [[1.0]], [[1.0]], [[0.0]])).to_pandas()
        ... # doctest: +SKIP
        """
        try:
            import pandas as pd
        except ImportError as exc:  # pragma: no cover - depends on the environment
            raise ImportError(
                "ModalTable.to_pandas() needs pandas, which is an optional dependency: "
                "pip install pandas"
            ) from exc
        p = self.properties
        data = {"eigenvalue": self.eigenvalues}
        data.update({key: p[key] for key, _ in _COLUMNS})
        return pd.DataFrame(data, index=pd.RangeIndex(1, len(self) + 1, name="num"))


def _eigvals_unbatched(sys: Any, what: str, **params: Any) -> np.ndarray:
    # only A is needed: an output matrix that is not finite here does not matter
    A = state_matrix(sys, **params)
    if A.ndim > 2:
        raise ValueError(
            f"{what} needs scalar parameter values; got parameter arrays giving batch "
            f"shape {A.shape[:-2]} (use symeom.analysis.sweep for parameter grids)"
        )
    return np.linalg.eigvals(A)


def modal_table(sys_or_compiled: Any, *, imag_tol: float = IMAG_TOL, deflate: bool = False,
                **params: Any) -> ModalTable:
    """Eigenvalue table (thesis Tables B.1-B.4 conventions) of a linear system.

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
        The system; for compiled models the parameter values are ``params``.
    imag_tol : float
        Roots with ``|Im(s)| <= imag_tol`` (default 1e-10, the thesis value) are real:
        NaN natural frequency, damping ratio and period.
    deflate : bool, default False
        Leave out the structural zero roots (rigid-body positions, headings, which
        rounding shows as roots of order ``sqrt(eps ||A||)``): the rows of
        :func:`~symeom.analysis.deflation.nonzero_roots` only.
    **params
        Scalar parameter values of a compiled model (e.g. ``u=50``).

    Returns
    -------
    ModalTable
        Rows sorted by descending ``|s|``, conjugate pairs together with ``+Im`` first
        (see :func:`modal_order`).

    Examples
    --------
    Single-DOF oscillator ``x'' + 0.4 x' + 4 x = 4 u``: ``omega_n = 2 rad/s``, ``zeta = 0.1``.

    >>> import control
    >>> sys = control.ss([[0, 1], [-4, -0.4]], [[0], [4]], [[1, 0]], [[0]])
    >>> tab = modal_table(sys)
    >>> round(float(tab.zeta[0]), 12), round(float(tab.tau_s[0]), 12)
    (0.1, 5.0)
    """
    if deflate:
        A = state_matrix(sys_or_compiled, **params)
        if A.ndim > 2:
            _eigvals_unbatched(sys_or_compiled, "modal_table", **params)  # the error
        s = nonzero_roots(A)
    else:
        s = _eigvals_unbatched(sys_or_compiled, "modal_table", **params)
    s = s[modal_order(s, imag_tol)]
    return ModalTable(s, dict(params), imag_tol)
