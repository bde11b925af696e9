"""The kernels of a generated module: one elimination of common subexpressions, printed.

``_kernel`` writes every matrix at the broadcast shape of the parameters it depends
on (any mix of scalars and arrays); ``_point_kernel`` returns the nonzero entries of
all the matrices in one flat tuple, for a single point in plain floats.  Both are
the same printed elimination (:func:`sympy.cse`, numbered symbols, so the text is
deterministic): the point kernel only returns the entries instead of writing them
into arrays, which at one point costs far more than the arithmetic (see
:mod:`symeom.numeric._point`, which places the entries with ``_POINT_ENTRIES``).
"""

from __future__ import annotations

from typing import Any

import sympy as sp

__all__ = ["emit_kernel"]


def emit_kernel(name: str, args: list[str], blocks: list[tuple[str, Any, list[str]]],
                doc: str, printer: Any, point: tuple[str, str] | None = None
                ) -> tuple[list[str], list[str], tuple[tuple[str, tuple[int, ...]], ...]]:
    """A kernel function from one CSE over all entries of ``blocks``.

    Parameters
    ----------
    name : str
        The function's name.
    args : list of str
        Its arguments (the parameters' identifiers).
    blocks : list of (str, sympy.Matrix, list of str)
        ``(variable, matrix, shape_args)``: the array each matrix is written into and
        the arguments whose broadcast shape it has.
    doc : str
        The function's docstring.
    printer : sympy printer
        Prints the expressions (NumPy code).
    point : (str, str), optional
        Name and docstring of the point kernel to emit beside it.

    Returns
    -------
    kernel : list of str
        The lines of the kernel, up to (not including) its ``return``.
    point_kernel : list of str
        The lines of the point kernel (empty without ``point``): the same elimination,
        returning the nonzero entries block by block, each block row by row.
    entries : tuple of (str, tuple of int)
        Per block with nonzero entries, its variable and the flat (row-major)
        positions of the entries in the point kernel's order.
    """
    entries, where = [], []
    for k, (_, m, _) in enumerate(blocks):
        for i in range(m.rows):
            for j in range(m.cols):
                if m[i, j] != 0:
                    entries.append(m[i, j])
                    where.append((k, i, j))
    subs, reduced = sp.cse(entries, symbols=sp.numbered_symbols("_x"), order="canonical")
    body = [f"    {sym} = {printer.doprint(expr)}" for sym, expr in subs]
    printed = [printer.doprint(expr) for expr in reduced]
    assigned: dict[int, list[str]] = {}
    positions: dict[int, list[int]] = {}
    for (k, i, j), text in zip(where, printed, strict=True):
        assigned.setdefault(k, []).append(f"    {blocks[k][0]}[..., {i}, {j}] = {text}")
        positions.setdefault(k, []).append(i * blocks[k][1].cols + j)
    lines = [f"def {name}({', '.join(args)}):", f'    """{doc}"""', *body]
    for k, (var, m, shape_args) in enumerate(blocks):
        batch = f"_bshape({', '.join(shape_args)}) + " if shape_args else ""
        lines.append(f"    {var} = np.zeros({batch}{tuple(m.shape)!r})")
        lines += assigned.get(k, [])
    point_lines: list[str] = []
    if point is not None:
        point_lines = [f"def {point[0]}({', '.join(args)}):", f'    """{point[1]}"""', *body]
        point_lines += ["    return (", *(f"        {text}," for text in printed), "    )"]
    table = tuple((blocks[k][0], tuple(p)) for k, p in sorted(positions.items()))
    return lines, point_lines, table
