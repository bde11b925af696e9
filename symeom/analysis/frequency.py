"""Frequency response ``G(jω) = C (jωI - A)^-1 B + D`` and the wheelbase filter.

The response is computed for all input/output pairs at once.  When ``A`` is
diagonalisable with a well-conditioned eigenvector matrix ``V`` the modal form
``G(jω) = (C V) diag(1 / (jω - λ)) (V^-1 B) + D`` is used (one eigendecomposition, then
``O(ny nu n nω)`` work); otherwise a batched linear solve over the frequencies.
"""

from __future__ import annotations

import html
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ._core import (
    LinearSystem,
    _linear_system,
    finite_array,
    finite_eigvals,
    model_parameters,
    resolve_indices,
)

__all__ = [
    "FrequencyResponse",
    "default_frequency_grid_hz",
    "evaluate_transfer",
    "frequency_response",
    "wheelbase_filter",
]

#: Largest cond(V) for which the modal (diagonalised) evaluation is used.
MODAL_COND_MAX = 1e5


def evaluate_transfer(
    A: np.ndarray,
    B: np.ndarray,
    C: np.ndarray,
    D: np.ndarray,
    s: np.ndarray,
    method: str = "auto",
) -> np.ndarray:
    """Evaluate ``C (sI - A)^-1 B + D`` at complex points ``s``.

    Parameters
    ----------
    A, B, C, D : ndarray
        State-space matrices, shapes ``S + (n, n)``, ``S + (n, m)``, ``S + (p, n)``,
        ``S + (p, m)`` (``S`` batch dimensions, may be empty).
    s : ndarray, shape (nf,)
        Complex frequencies [rad/s].
    method : {"auto", "modal", "solve"}
        ``"modal"`` diagonalises ``A`` once; ``"solve"`` solves ``(sI - A) X = B`` for each
        ``s``; ``"auto"`` uses the modal form when ``cond(V) <= 1e5``.

    Returns
    -------
    ndarray of complex, shape ``S + (p, m, nf)``

    Examples
    --------
    >>> A, B, C, D = (np.array([[-2.0]]), np.array([[1.0]]), np.array([[1.0]]),
    ...               np.array([[0.0]]))
    >>> complex(evaluate_transfer(A, B, C, D, np.array([0j]))[0, 0, 0])
    (0.5+0j)
    """
    A, B, C, D = np.asarray(A), np.asarray(B), np.asarray(C), np.asarray(D)
    s = np.asarray(s, dtype=complex).ravel()
    if A.ndim == B.ndim == C.ndim == D.ndim == 2:
        batch: tuple = ()
    else:
        batch = np.broadcast_shapes(A.shape[:-2], B.shape[:-2], C.shape[:-2], D.shape[:-2])
    if batch:
        A, B, C, D = (np.broadcast_to(X, batch + X.shape[-2:]) for X in (A, B, C, D))
    n = A.shape[-1]
    if n == 0:
        return np.broadcast_to(D[..., None], D.shape + (s.size,)).astype(complex)
    if method not in ("auto", "modal", "solve"):
        raise ValueError("method must be 'auto', 'modal' or 'solve'")
    if batch:
        finite = np.ones(batch, bool)
        for X in (A, B, C, D):
            finite &= np.isfinite(X).all(axis=(-2, -1))
        if not finite.all():  # bad points of a batch (NaN from the model): NaN responses
            out = np.full(batch + (C.shape[-2], B.shape[-1], s.size), np.nan, dtype=complex)
            if finite.any():
                out[finite] = evaluate_transfer(A[finite], B[finite], C[finite], D[finite], s,
                                                method)
            return out
    if method in ("auto", "modal"):
        lam, V = np.linalg.eig(A)
        # eig's columns have unit norm, so ||V||_F = sqrt(n) and cond(V) <= sqrt(n) ||V^-1||_F:
        # a cheap sufficient test with the inverse the residues need anyway; the SVD-based
        # condition number only where it is inconclusive.
        with np.errstate(all="ignore"):
            try:
                W = np.linalg.inv(V)
                bound = (np.sqrt(n * np.vdot(W, W).real) if not batch else  # ||W||_F^2
                         np.sqrt(n) * np.sqrt((np.abs(W) ** 2).sum(axis=(-2, -1))))
            except np.linalg.LinAlgError:
                W, bound = None, np.inf
        ok = bool((bound <= MODAL_COND_MAX).all()) if batch else bool(bound <= MODAL_COND_MAX)
        if not ok and W is not None:
            cond = np.linalg.cond(V)
            ok = bool(np.all(np.isfinite(cond)) and np.all(cond <= MODAL_COND_MAX))
        if (method == "modal" or ok) and W is not None:
            CV = C @ V  # S + (p, n)
            WB = W @ B  # S + (n, m)
            p, m = CV.shape[-2], WB.shape[-1]
            # residues R[i, j, k] = CV[i, k] WB[k, j], and D as the residue of a last
            # "mode" whose factor is 1: flattened to (p m, n + 1), one matrix product
            R = np.empty(batch + (p, m, n + 1), dtype=complex)
            np.multiply(CV[..., :, None, :], np.swapaxes(WB, -1, -2)[..., None, :, :],
                        out=R[..., :n])
            R[..., n] = D
            H = np.empty(batch + (n + 1, s.size), dtype=complex)  # 1 / (s - lam), then 1
            np.subtract(s, lam[..., :, None], out=H[..., :n, :])
            np.reciprocal(H[..., :n, :], out=H[..., :n, :])
            H[..., n, :] = 1.0
            return (R.reshape(batch + (p * m, n + 1)) @ H).reshape(batch + (p, m, s.size))
    # batched solve, in chunks of frequencies to bound memory
    out = np.empty(batch + (C.shape[-2], B.shape[-1], s.size), dtype=complex)
    eye = np.eye(n)
    chunk = max(1, int(4e6 // max(1, n * n * max(1, int(np.prod(batch))))))
    for k in range(0, s.size, chunk):
        sk = s[k : k + chunk]
        M = sk[:, None, None] * eye - A[..., None, :, :]  # S + (nf, n, n)
        X = np.linalg.solve(M, np.broadcast_to(B[..., None, :, :], M.shape[:-1] + B.shape[-1:]))
        G = C[..., None, :, :] @ X + D[..., None, :, :]  # S + (nf, p, m)
        out[..., k : k + chunk] = np.moveaxis(G, -3, -1)
    return out


@dataclass
class FrequencyResponse:
    """Complex frequency response for all input/output pairs.

    Attributes
    ----------
    omega_rad_s : ndarray, shape (nf,)
        Angular frequencies [rad/s].
    response : ndarray of complex, shape ``S + (ny, nu, nf)``
        ``G(jω)`` in output units per input unit (python-control's axis order).
    inputs, outputs : list of str
    params : dict
        Parameter values used (compiled models).

    Examples
    --------
    >>> import control
    >>> fr = frequency_response(control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]]), [1.0])
    >>> round(float(fr.magnitude_db[0, 0, 0]), 6), round(float(fr.phase_deg[0, 0, 0]), 6)
    (-3.0103, -45.0)
    """

    omega_rad_s: np.ndarray
    response: np.ndarray
    inputs: list[str]
    outputs: list[str]
    params: dict[str, Any] = field(default_factory=dict)

    @property
    def frequency_hz(self) -> np.ndarray:
        """Frequencies ``ω / 2π`` [Hz]."""
        return self.omega_rad_s / (2 * np.pi)

    @property
    def magnitude(self) -> np.ndarray:
        """``|G|`` (output units per input unit)."""
        return np.abs(self.response)

    @property
    def magnitude_db(self) -> np.ndarray:
        """``20 log10 |G|`` [dB]."""
        with np.errstate(divide="ignore"):
            return 20 * np.log10(np.abs(self.response))

    @property
    def phase_deg(self) -> np.ndarray:
        """Phase of ``G`` [deg] in ``(-180, 180]``."""
        return np.angle(self.response, deg=True)

    @property
    def phase_deg_unwrapped(self) -> np.ndarray:
        """Phase [deg] unwrapped along frequency (continuous curve)."""
        return np.rad2deg(np.unwrap(np.angle(self.response), axis=-1))

    def __getitem__(self, key: tuple[str | int, str | int]) -> np.ndarray:
        """``fr[output, input]`` -> complex response over frequency."""
        out, inp = key
        i = resolve_indices(out, self.outputs, "output")[0]
        j = resolve_indices(inp, self.inputs, "input")[0]
        return self.response[..., i, j, :]

    def peaks(self) -> list[tuple[str, str, float, float]]:
        """Per output/input pair: ``(output, input, peak |G|, frequency of the peak [Hz])``.

        Only for a single response (no parameter batch).
        """
        if self.response.ndim != 3:
            raise ValueError("peaks() needs a single response, not a batch of shape "
                             f"{self.response.shape[:-3]}; select one with [index]")
        mag = self.magnitude
        out = []
        for i, y in enumerate(self.outputs):
            for j, u in enumerate(self.inputs):
                k = int(np.nanargmax(mag[i, j])) if np.isfinite(mag[i, j]).any() else 0
                out.append((y, u, float(mag[i, j, k]), float(self.frequency_hz[k])))
        return out

    def _repr_html_(self) -> str:
        """A summary table (peaks per pair), so a notebook cell that ends in one shows it."""
        f = self.frequency_hz
        par = ", ".join(f"{k} = {v}" for k, v in self.params.items())
        cap = (f"frequency response, {len(f)} frequencies {f.min():.4g}-{f.max():.4g} Hz"
               + (f", at {par}" if par else ""))
        if self.response.ndim != 3:
            return (f"<p>{html.escape(cap)}; a batch of shape {self.response.shape[:-3]} "
                    f"over {len(self.outputs)} outputs x {len(self.inputs)} inputs</p>")
        rows = "".join(
            f"<tr><td>{html.escape(y)}</td><td>{html.escape(u)}</td>"
            f"<td style='text-align:right'>{g:.4g}</td>"
            f"<td style='text-align:right'>{fp:.4g}</td></tr>"
            for y, u, g, fp in self.peaks())
        return (f"<table class='symeom-frequency'><caption>{html.escape(cap)}</caption>"
                "<thead><tr><th>output</th><th>input</th><th>peak |G|</th>"
                f"<th>at [Hz]</th></tr></thead><tbody>{rows}</tbody></table>")

    def select(
        self,
        inputs: Sequence[str | int] | str | None = None,
        outputs: Sequence[str | int] | str | None = None,
    ) -> FrequencyResponse:
        """Subset of inputs/outputs."""
        iu = resolve_indices(inputs, self.inputs, "input")
        iy = resolve_indices(outputs, self.outputs, "output")
        return FrequencyResponse(
            self.omega_rad_s,
            self.response[..., iy, :, :][..., :, iu, :],
            [self.inputs[j] for j in iu],
            [self.outputs[i] for i in iy],
            dict(self.params),
        )

    def plot(
        self,
        inputs: Sequence[str | int] | str | None = None,
        outputs: Sequence[str | int] | str | None = None,
        hz: bool = True,
        unwrap: bool = True,
        axes: Any = None,
        **line_kw: Any,
    ) -> tuple[Any, Any, list[Any]]:
        """Bode plot (magnitude [dB] and phase [deg]) of the chosen pairs.

        Parameters
        ----------
        inputs, outputs : optional
            Pairs to draw (default all).
        hz : bool
            Frequency axis in Hz (default) or rad/s.
        unwrap : bool
            Unwrap the phase along frequency.
        axes : sequence of two matplotlib Axes, optional
            Draw into these (magnitude, phase) instead of a new figure.
        **line_kw
            Passed to ``Axes.semilogx``.

        Returns
        -------
        fig, (ax_mag, ax_phase), lines
            ``lines`` is a list of ``(magnitude_line, phase_line)`` per pair.

        Examples
        --------
        >>> import control
        >>> fr = frequency_response(control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]]),
        ...                         np.logspace(-1, 1, 50))
        >>> fig, (ax1, ax2), lines = fr.plot()  # doctest: +SKIP
        """
        import matplotlib.pyplot as plt

        if self.response.ndim != 3:
            raise ValueError("plot() needs a response without parameter batch dimensions")
        sub = self.select(inputs, outputs)
        if axes is None:
            fig, (ax_mag, ax_ph) = plt.subplots(2, 1, sharex=True)
        else:
            ax_mag, ax_ph = axes
            fig = ax_mag.figure
        f = sub.frequency_hz if hz else sub.omega_rad_s
        mag = sub.magnitude_db
        ph = sub.phase_deg_unwrapped if unwrap else sub.phase_deg
        lines = []
        for i, yo in enumerate(sub.outputs):
            for j, ui in enumerate(sub.inputs):
                label = f"{yo}/{ui}"
                (lm,) = ax_mag.semilogx(f, mag[i, j], label=label, **line_kw)
                (lp,) = ax_ph.semilogx(f, ph[i, j], label=label, **line_kw)
                lines.append((lm, lp))
        ax_mag.set_ylabel("magnitude [dB]")
        ax_ph.set_ylabel("phase [deg]")
        ax_ph.set_xlabel("frequency [Hz]" if hz else "frequency [rad/s]")
        ax_mag.legend()
        ax_mag.grid(True, which="both")
        ax_ph.grid(True, which="both")
        return fig, (ax_mag, ax_ph), lines


def default_frequency_grid_hz(eigenvalues: Any, step_decades: float = 0.005) -> np.ndarray:
    """EoM's default Bode grid [Hz] from the eigenvalues.

    ``low = floor(log10(0.5 f_min))``, ``high = ceil(log10(2 f_max))`` with ``f = |s|/2π``
    over the eigenvalues above 2e-5 Hz (at least one decade), ``f = 10^(low:step:high)``.

    Examples
    --------
    >>> f = default_frequency_grid_hz([-1 + 2 * np.pi * 1j, -1 - 2 * np.pi * 1j])
    >>> float(f[0]), float(f[-1])
    (0.1, 10.0)
    """
    f = np.unique(np.abs(np.asarray(eigenvalues, dtype=complex)) / (2 * np.pi))
    f = f[f > 2e-5]
    if f.size == 0:
        low, high = -1, 1
    else:
        low = int(np.floor(np.log10(0.5 * f.min())))
        high = int(np.ceil(np.log10(2 * f.max())))
        if high <= low:
            high = low + 1
    n = int(round((high - low) / step_decades)) + 1
    return 10.0 ** np.linspace(low, high, n)


def frequency_response(
    sys_or_compiled: Any,
    omega_rad_s: Any = None,
    inputs: Sequence[str | int] | str | int | None = None,
    outputs: Sequence[str | int] | str | int | None = None,
    *,
    frequency_hz: Any = None,
    method: str = "auto",
    params: Mapping[str, Any] | None = None,
    **kwargs: Any,
) -> FrequencyResponse:
    """Frequency response ``G(jω) = C (jωI - A)^-1 B + D`` of all input/output pairs.

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    omega_rad_s : array_like, optional
        Angular frequencies [rad/s].  Alternatively give ``frequency_hz``; if neither is
        given, EoM's default grid (:func:`default_frequency_grid_hz`) is used.
    inputs, outputs : str, int or list, optional
        Subsets (default all).
    frequency_hz : array_like, optional
        Frequencies [Hz] (instead of ``omega_rad_s``).
    method : {"auto", "modal", "solve"}
        See :func:`evaluate_transfer`.
    params : mapping, optional
        Parameter values of a compiled model; arrays broadcast and give a response of
        shape ``S + (ny, nu, nf)``.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    FrequencyResponse

    Examples
    --------
    Oscillator ``x'' + 0.4 x' + 4 x = 4 u`` at resonance: ``|G| = 1 / (2 zeta) = 5``.

    >>> import control
    >>> sys = control.ss([[0, 1], [-4, -0.4]], [[0], [4]], [[1, 0]], [[0]])
    >>> fr = frequency_response(sys, [2.0])
    >>> round(float(fr.magnitude[0, 0, 0]), 12), round(float(fr.phase_deg[0, 0, 0]), 9)
    (5.0, -90.0)
    """
    params = model_parameters(frequency_response, sys_or_compiled, params, kwargs, locals())
    lin = _linear_system(sys_or_compiled, inputs, outputs, params)
    omega = _omega(lin, omega_rad_s, frequency_hz)
    G = evaluate_transfer(lin.A, lin.B, lin.C, lin.D, 1j * omega, method=method)
    return FrequencyResponse(omega, G, lin.inputs, lin.outputs, dict(params))


def _omega(lin: LinearSystem, omega_rad_s: Any, frequency_hz: Any) -> np.ndarray:
    if omega_rad_s is not None and frequency_hz is not None:
        raise TypeError("give omega_rad_s or frequency_hz, not both")
    if frequency_hz is not None:
        return 2 * np.pi * np.atleast_1d(finite_array(frequency_hz, "frequency_hz", " [Hz]"))
    if omega_rad_s is not None:
        return np.atleast_1d(finite_array(omega_rad_s, "omega_rad_s", " [rad/s]"))
    return 2 * np.pi * default_frequency_grid_hz(finite_eigvals(lin.A).ravel())


def wheelbase_filter(
    response_or_sys: Any,
    front_input: str | int,
    rear_input: str | int,
    wheelbase_m: float,
    u_m_s: float,
    omega_rad_s: Any = None,
    *,
    name: str | None = None,
    frequency_hz: Any = None,
    params: Mapping[str, Any] | None = None,
    **kwargs: Any,
) -> FrequencyResponse:
    """Combine front and rear road inputs into one with the wheelbase delay (thesis 4.3.1).

    The rear wheel sees the front road input delayed by ``τ = wheelbase / u``, so
    (thesis eq. 4.20)::

        G_combined(jω) = G_front(jω) + G_rear(jω) e^{-jωτ}

    At road wavelength ``λ`` (``ω = 2π u / λ``) the phase lag is ``-2π wheelbase / λ``.

    Parameters
    ----------
    response_or_sys : FrequencyResponse, control.StateSpace or compiled model
        A computed response, or a system (then the response is computed at
        ``omega_rad_s``/``frequency_hz`` with ``params``).
    front_input, rear_input : str or int
        The two road inputs.
    wheelbase_m : float
        Axle distance [m].
    u_m_s : float
        Forward speed [m/s], positive.
    omega_rad_s, frequency_hz : array_like, optional
        Frequencies when a system is given.
    name : str, optional
        Name of the combined input (default: the front input's name, like EoM's
        ``input_delay!``).
    params : mapping, optional
        Parameter values of a compiled model.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    FrequencyResponse
        The rear input is removed and the front input replaced by the combined one (same
        position); all other inputs are kept.

    Examples
    --------
    A system whose output is ``u_f - u_r``: at wavelength = wheelbase the two inputs are in
    phase and the output vanishes.

    >>> import control
    >>> sys = control.ss(np.zeros((0, 0)), np.zeros((0, 2)), np.zeros((1, 0)), [[1.0, -1.0]])
    >>> fr = wheelbase_filter(sys, 0, 1, wheelbase_m=2.5, u_m_s=10.0,
    ...                       omega_rad_s=[2 * np.pi * 10.0 / 2.5])
    >>> bool(abs(fr.response[0, 0, 0]) < 1e-12)
    True
    """
    params = model_parameters(wheelbase_filter, response_or_sys, params, kwargs, locals())
    if u_m_s <= 0:
        raise ValueError("u_m_s must be positive")
    if isinstance(response_or_sys, FrequencyResponse):
        if params or omega_rad_s is not None or frequency_hz is not None:
            raise TypeError("frequencies/parameters cannot be given with a FrequencyResponse")
        fr = response_or_sys
    else:
        fr = frequency_response(response_or_sys, omega_rad_s, frequency_hz=frequency_hz,
                                params=params)
    jf = resolve_indices(front_input, fr.inputs, "input")[0]
    jr = resolve_indices(rear_input, fr.inputs, "input")[0]
    if jf == jr:
        raise ValueError("front_input and rear_input must differ")
    tau = wheelbase_m / u_m_s
    G = fr.response
    comb = G[..., :, jf, :] + G[..., :, jr, :] * np.exp(-1j * fr.omega_rad_s * tau)
    newG = G.copy()
    newG[..., :, jf, :] = comb
    keep = [j for j in range(len(fr.inputs)) if j != jr]
    names = list(fr.inputs)
    names[jf] = name if name is not None else fr.inputs[jf]
    return FrequencyResponse(
        fr.omega_rad_s,
        newG[..., :, keep, :],
        [names[j] for j in keep],
        list(fr.outputs),
        dict(fr.params),
    )
