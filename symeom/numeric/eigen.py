"""Eigenvalues with the structural zero roots deflated exactly (copied into generated modules).

Models with ignorable coordinates -- a vehicle's lateral position and heading,
a free rotation -- have roots that are exactly zero for every parameter value,
often in a Jordan block (the heading feeds the lateral velocity).  A plain
double-precision eigensolver resolves a Jordan block of size ``k`` only to
``(eps ||A||)^(1/k)`` (``4e-5`` for the bicycle), and the error spills onto the
small roots beside it (the bicycle's capsize root, ``-0.0040669 1/s``, off by
``4e-7``).  :func:`_eigvals_deflated` removes such roots first: it balances
``A`` (exact powers of two) and removes, one after the other, the states whose
column or row vanishes (entries at rounding level: an ignorable coordinate, on
which nothing depends); each removal is exact (the matrix is block triangular)
and can free the next (the heading feeds only the lateral position).  The zero
roots are returned as exact zeros and the others come from the remaining,
better-conditioned block (:func:`_deflation`, the one place that decides what a
structural zero root is).  A null space left at rounding level (16 ulps of the
largest singular value: an ignorable combination of states) is deflated after
that; a looser numerical null-space test would take the soft physical mode of
a stiff model (a long beam's first bending mode) for a structural zero.  Only points
with a root below ``1e-4 ||A||`` are deflated; the others are the plain
eigenvalues.
"""

from __future__ import annotations

import numpy as np

__all__ = ["_deflation", "_eigvals_deflated"]

def _balanced(A: np.ndarray) -> np.ndarray:
    """``D^-1 A D`` with ``D`` a diagonal of powers of two (same eigenvalues, exactly),
    rows and columns of comparable norms (Parlett-Reinsch); ``A`` one matrix or a stack
    ``(..., n, n)``, balanced each on its own.

    For each state ``i`` in turn, with ``c`` and ``r`` the off-diagonal absolute sums of
    its column and row, the scale is the power of two ``2^e`` that brings
    ``c 2^e / (r 2^-e)`` into ``[1/2, 2)``; it is applied where it lowers ``c + r`` by 5%.
    The products with powers of two are exact, so the tests are those of the textbook
    loop that doubles ``c`` and halves ``r`` one step at a time."""
    B = np.array(A, dtype=float)
    n = B.shape[-1]
    for _ in range(64):
        changed = False
        for i in range(n):
            diag = np.abs(B[..., i, i])
            c = np.abs(B[..., :, i]).sum(axis=-1) - diag
            r = np.abs(B[..., i, :]).sum(axis=-1) - diag
            ok = (c != 0.0) & (r != 0.0)
            if not np.any(ok):
                continue
            with np.errstate(divide="ignore", invalid="ignore"):
                ratio = np.log2(np.where(ok, c, 1.0)) - np.log2(np.where(ok, r, 1.0))
            e = np.round(-0.5 * ratio).astype(int)
            for _ in range(2):  # the estimate from the logarithm, made exact
                low = ok & (np.ldexp(c, e) < np.ldexp(r, -e) / 2.0)
                high = ok & (np.ldexp(c, e) >= np.ldexp(r, -e) * 2.0)
                e = e + low - high
            apply = ok & (e != 0) & (np.ldexp(c, e) + np.ldexp(r, -e) < 0.95 * (c + r))
            if not np.any(apply):
                continue
            changed = True
            e = np.where(apply, e, 0)
            B[..., i, :] = np.ldexp(B[..., i, :], -e[..., None])
            B[..., :, i] = np.ldexp(B[..., :, i], e[..., None])
        if not changed:
            break
    return B


def _vanishing_states(B: np.ndarray, rtol: float) -> np.ndarray:
    """The states whose column or row vanishes (entries at most ``rtol`` of the largest),
    shape ``(..., n)``, for one matrix or a stack."""
    dead = np.abs(B) <= rtol * np.abs(B).max(axis=(-2, -1), keepdims=True)
    return dead.all(axis=-2) | dead.all(axis=-1)


def _rounding_nullity(s: np.ndarray, rtol: float) -> np.ndarray:
    """The dimension of the null space at rounding level from the singular values ``s``
    (descending, shape ``(..., n)``): those at most ``rtol`` of the largest, or all when
    the matrix is zero."""
    return np.where(s[..., 0] == 0.0, s.shape[-1], (s <= rtol * s[..., :1]).sum(axis=-1))


def _plain_roots(B: np.ndarray, rtol: float = 16 * np.finfo(float).eps) -> np.ndarray:
    """For a stack of balanced matrices ``(k, n, n)``: True where :func:`_deflation`
    would deflate nothing (the same two tests, for the whole stack at once)."""
    ignorable = _vanishing_states(B, rtol).any(axis=-1)
    null = _rounding_nullity(np.linalg.svd(B, compute_uv=False), rtol) > 0
    return ~(ignorable | null)


def _deflation(A: np.ndarray, rtol: float = 16 * np.finfo(float).eps, balance: bool = True
               ) -> tuple[np.ndarray, int]:
    """``(B, z)``: the number ``z`` of structural zero roots of one real square matrix and
    a matrix ``B`` (size ``n - z``) whose eigenvalues are the other roots.

    This is symeom's one rank decision on structural zero roots (the eigenvalues of
    compiled models, :mod:`symeom.analysis.deflation`, the stability and crossing
    searches and the report all use it).  A state whose column (nothing depends on it:
    a lateral position) or whose row (it depends on nothing and is fixed) vanishes
    carries a zero root exactly, and removing its row and column leaves the other roots
    unchanged (block triangular).  Removing one can free the next (the heading, once the
    lateral position is gone).  "Vanishes" means entries at rounding level, at most
    ``rtol`` of the largest entry: a structural zero, never a small physical root (a
    soft mode has a column of order one).  A null space at the same rounding level that
    is not along the states (an ignorable combination of coordinates) is then deflated
    by restricting the matrix to its orthogonal complement (Kublanovskaya); the
    threshold ``rtol`` (16 ulps, not scaled with the size) stays far below the smallest
    singular value of a stiff model's soft mode (a long beam's first bending mode: 1e-13
    of the largest).  ``A`` is balanced first (exact powers of two; ``balance=False``:
    ``A`` is balanced already)."""
    B = _balanced(A) if balance else np.array(A, dtype=float)
    zeros = 0
    while B.shape[0]:
        ignorable = np.flatnonzero(_vanishing_states(B, rtol))
        if ignorable.size == 0:
            break
        keep = np.setdiff1d(np.arange(B.shape[0]), ignorable)
        B = B[np.ix_(keep, keep)]
        zeros += ignorable.size
    while B.shape[0]:  # a null space at rounding level that is not along the states
        s, vh = np.linalg.svd(B)[1:]
        n = B.shape[0]
        k = int(_rounding_nullity(s, rtol))
        if k == 0:
            break
        W = vh[: n - k].T  # B restricted to the complement of its null space
        B = W.T @ B @ W
        zeros += k
    return B, zeros


def _deflated_one(A: np.ndarray, rtol: float = 16 * np.finfo(float).eps,
                  balance: bool = True) -> np.ndarray:
    """Eigenvalues of one real square matrix, its structural zero roots exact zeros
    (:func:`_deflation` decides which) after the others."""
    B, zeros = _deflation(A, rtol, balance)
    rest = np.linalg.eigvals(B) if B.shape[0] else np.zeros(0)
    return np.concatenate([rest.astype(complex), np.zeros(zeros, dtype=complex)])


def _eigvals_deflated(A: np.ndarray, candidate: float = 1e-4) -> np.ndarray:
    """Eigenvalues of a stack of finite real matrices ``(..., n, n)``, the structural zero
    roots exact (see the module docstring); complex, unsorted.  Points with a root below
    ``candidate ||A||_1`` are deflated."""
    A = np.asarray(A, dtype=float)
    w = np.linalg.eigvals(A).astype(complex)
    n = A.shape[-1]
    if n == 0:
        return w
    scale = np.abs(A).sum(axis=-2).max(axis=-1)
    near = (np.abs(w) <= candidate * scale[..., None]).any(axis=-1)
    if A.ndim == 2:
        return _deflated_one(A) if near else w
    if not near.any():
        return w
    # the candidates balanced and sorted out together: most have no structural zero (a
    # slow physical root) and take the eigenvalues of the balanced matrix, as
    # _deflated_one would; the others are deflated one by one
    B = _balanced(A[near])
    plain = _plain_roots(B)
    wk = w[near]
    if plain.any():
        wk[plain] = np.linalg.eigvals(B[plain])
    for j in np.flatnonzero(~plain):
        wk[j] = _deflated_one(B[j], balance=False)
    w[near] = wk
    return w
