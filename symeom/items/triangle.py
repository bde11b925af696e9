"""Flat triangular membrane elements joining three bodies (eom_pkg's triangle_3, triangle_5).

Each node of a triangle is a point of one body; the element is a thin flat
sheet of an isotropic linear-elastic material in plane stress, massless and
undamped, that resists the in-plane motion of its three nodes.  Out-of-plane
motion is free (a membrane has no bending stiffness).

Geometry, shared by both elements
---------------------------------
The normal is Newell's (for a triangle the cross product)
``c = (p2 - p1) x (p3 - p1)``.  A triangle in a coordinate plane gets that
axis, positive, as its normal ``n`` and the other two axes (right-handed about
``n``) as its in-plane basis ``e1, e2``, so that everything stays rational; any
other triangle gets ``n = c / |c|`` and the basis of
:func:`~symeom.items._geometry.perpendicular_basis`.  Local coordinates
``(xi, eta) = (e1, e2) . (p - p_c)`` are measured from the centroid ``p_c``.
With the signed area ``A_s = ((xi2-xi1)(eta3-eta1) - (xi3-xi1)(eta2-eta1)) / 2``
the gradients of the linear shape functions are the textbook
``N_i,x = (eta_j - eta_k) / (2 A_s)``, ``N_i,y = (xi_k - xi_j) / (2 A_s)``
(``i, j, k`` cyclic); the volume is ``t |A_s|``.  Neither element depends on the
node order or on the choice of in-plane basis (the material is isotropic).

The motion of node ``i`` is that of its attachment point on body ``b_i``,
``u_i = x_b + theta_b x r_i`` (``r_i`` from the body's centre of mass), in local
components ``(e1, e2) . u_i``; its drilling rotation is ``n . theta_b``.

Strains are engineering strains ``(eps_x, eps_y, gamma_xy)`` in the local
basis, positive in tension.  The plane-stress material matrix is::

    C = E / (1 - nu^2) [[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]]

How they enter the equations
----------------------------
An :class:`~symeom.items._contrib.Elastic` record: rows ``H`` (strain-like
measures, linear in the body coordinates) and a stiffness ``S`` with element
stiffness ``H^T S H``.  eom_pkg scales its rows by ``sqrt(A t)`` and keeps
``S = C``; here the rows are the unscaled strains and the volume ``t |A|``
goes into ``S``, which gives the same ``H^T S H`` but keeps every matrix
rational (a ``sqrt`` per element would put a different surd into every entry
of a mesh).

Sign: the rows are *minus* the strains, as a line item's row is minus its
extension, so that the static force of the rows (``Equations.preloads``) comes
out tension positive like a spring's: the stress times the volume,
``t |A| sigma`` [N m] (and for Triangle5's two curvature rows the matching
moment resultants ``Q kappa``).  ``H^T S H`` does not depend on the sign.

Like eom_pkg's triangles (and beams) the elements have no geometric
(initial-stress) stiffness, and they do not turn their nodal forces with the
nodes (no ``hessian``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import sympy as sp

from ..errors import GeometryError, MaterialError, ModelError
from ._base import body_name, scalar, vector3
from ._geometry import numeric_value, perpendicular_basis, skew
from .api import Context, Contribution, Elastic, Item, Rows
from .fields import POSITIVE, Requirement, argument, text


def _three(value: Any, item: str, field: str) -> tuple:
    try:
        vals = tuple(value)
    except TypeError:
        raise ModelError(item, f"{field} must have exactly 3 entries, got {value!r}") from None
    if len(vals) != 3:
        raise ModelError(item, f"{field} must have exactly 3 entries (one per node), "
                               f"got {len(vals)}")
    return vals


def _value(expr: sp.Expr) -> float | None:
    """The number of a symbol-free expression, else None."""
    return None if expr.free_symbols else float(expr)


def _three_bodies(value: Any, item: str, field: str) -> tuple[str, str, str]:
    """Three distinct bodies, one per node."""
    first, second, third = (body_name(b) for b in _three(value, item, field))
    names = (first, second, third)
    for k in range(3):
        for m in range(k):
            if names[k] == names[m]:
                raise ModelError(item, f"nodes {m + 1} and {k + 1} are both on body "
                                       f"'{names[k]}': each node needs its own body")
    return names


def _three_locations(value: Any, item: str, field: str) -> tuple:
    """Three node locations [m] (each a 3-vector named ``location k``)."""
    return tuple(vector3(p, item, f"location {k + 1}")
                 for k, p in enumerate(_three(value, item, field)))


def _positive(value: Any, item: str, field: str) -> sp.Expr:
    """A scalar that is positive (by value, or not non-positive by its assumptions)."""
    v = scalar(value, item, field)
    num = _value(v)
    if (num is not None and num <= 0) or v.is_positive is False:
        raise MaterialError(item, f"{field} must be positive, got {v}")
    return v


#: Poisson's ratio of an isotropic material in plane stress: (-1, 0.5].
POISSON_RATIO = Requirement(lower=-1.0, lower_strict=True, upper=0.5, error="MaterialError")


def _poisson(value: Any, item: str, field: str) -> sp.Expr:
    """A Poisson ratio in (-1, 0.5]: 0.5 (incompressible) is regular in plane stress, whose
    material matrix is singular only at nu = +-1."""
    nu = scalar(value, item, field)
    num = _value(nu)
    if num is not None and not -1 < num <= 0.5:
        raise MaterialError(item, f"poisson_ratio must lie in (-1, 0.5], got {nu}")
    return nu


@dataclass(frozen=True)
class _Frame:
    """Exact plane geometry of one triangle (see the module docstring)."""

    normal: sp.Matrix  # n, 3x1
    basis: sp.Matrix  # (e1, e2), 3x2
    coords: tuple  # centroid-relative (xi_i, eta_i) of the nodes
    signed_area: sp.Expr  # A_s [m^2]
    area: sp.Expr  # |A_s| [m^2]
    grads: tuple  # (N_i,x, N_i,y) [1/m]


def _simplified(expr: sp.Expr) -> sp.Expr:
    """Simplify symbolic entries only (numbers are already exact and canonical)."""
    return sp.simplify(expr) if expr.free_symbols else expr


def _cross(a: Sequence, b: Sequence) -> list:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _dot(a: Sequence, b: Sequence) -> sp.Expr:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _frame(points: tuple, item: str) -> _Frame:
    p1, p2, p3 = (list(p) for p in points)
    d2 = [b - a for a, b in zip(p1, p2, strict=True)]
    d3 = [b - a for a, b in zip(p1, p3, strict=True)]
    c = [sp.expand(e) for e in _cross(d2, d3)]
    nonzero = [k for k in range(3) if c[k] != 0]
    if not nonzero:
        raise GeometryError(item, "zero area: its three nodes are collinear or coincide")
    size = max(numeric_value(_dot(d, d)) for d in (d2, d3))
    if numeric_value(_dot(c, c)) <= 1e-24 * max(size, 1e-300) ** 2:
        raise GeometryError(item, "zero area: its three nodes are collinear or coincide "
                                  "(to rounding)")
    if len(nonzero) == 1:
        n = sp.zeros(3, 1)
        n[nonzero[0]] = 1
    else:
        norm = sp.sqrt(_dot(c, c))
        n = sp.Matrix([_simplified(e / norm) for e in c])
    E = perpendicular_basis(n)
    e1, e2 = list(E[:, 0]), list(E[:, 1])
    centroid = [(a + b + q) / 3 for a, b, q in zip(p1, p2, p3, strict=True)]
    coords = []
    for p in (p1, p2, p3):
        rel = [a - b for a, b in zip(p, centroid, strict=True)]
        coords.append((_simplified(_dot(e1, rel)), _simplified(_dot(e2, rel))))
    (x1, y1), (x2, y2), (x3, y3) = coords
    two_a = _simplified((x2 - x1) * (y3 - y1) - (x3 - x1) * (y2 - y1))
    grads = []
    for i in range(3):
        (xj, yj), (xk, yk) = coords[(i + 1) % 3], coords[(i + 2) % 3]
        grads.append((_simplified((yj - yk) / two_a), _simplified((xk - xj) / two_a)))
    signed = two_a / 2
    return _Frame(n, E, tuple(coords), signed, sp.Abs(signed), tuple(grads))


def material_matrix(modulus: Any, poisson_ratio: Any) -> sp.Matrix:
    """Plane-stress matrix ``C`` of an isotropic material: ``sigma = C eps``.

    Parameters
    ----------
    modulus : number or expr
        Young's modulus E [Pa].
    poisson_ratio : number or expr
        nu [-].

    Returns
    -------
    sympy.Matrix
        3x3, for ``(eps_x, eps_y, gamma_xy)`` (engineering shear strain) [Pa].
    """
    E, nu = sp.sympify(modulus), sp.sympify(poisson_ratio)
    return E / (1 - nu**2) * sp.Matrix([[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]])


@dataclass(frozen=True)
class _Triangle(Item):
    """Fields and checks shared by the two elements."""

    name: str = argument(text)
    bodies: tuple[str, str, str] = argument(_three_bodies)
    locations: tuple[sp.Matrix, sp.Matrix, sp.Matrix] = argument(_three_locations)
    modulus: sp.Expr = argument(_positive, requires=POSITIVE.with_error("MaterialError"))
    poisson_ratio: sp.Expr = argument(_poisson, requires=POISSON_RATIO)
    thickness: sp.Expr = argument(_positive, requires=POSITIVE.with_error("MaterialError"))
    if TYPE_CHECKING:  # set by check(), not a field
        _geometry: _Frame = field(init=False)

    def check(self) -> None:
        """Refuse a degenerate triangle now, not at derive time; keep its geometry (not a
        field)."""
        object.__setattr__(self, "_geometry", _frame(self.locations, self.name))

    @property
    def frame(self) -> _Frame:
        """Normal, in-plane basis, centroid-relative node coordinates, area, gradients."""
        return self._geometry

    @property
    def area(self) -> sp.Expr:
        """Area of the triangle [m^2]."""
        return self.frame.area

    @property
    def material(self) -> sp.Matrix:
        """The plane-stress material matrix ``C`` [Pa] (:func:`material_matrix`)."""
        return material_matrix(self.modulus, self.poisson_ratio)

    def _node_blocks(self, ctx: Context) -> list[tuple[str, sp.Matrix, sp.Matrix]]:
        """Per node: (body, local translation rows 2x6, drilling rotation row 1x6)."""
        f = self.frame
        Et = f.basis.T
        drill = sp.zeros(1, 3).row_join(f.normal.T)
        out = []
        for b, p in zip(self.bodies, self.locations, strict=True):
            r = ctx.radius(b, p, self.name)
            moment_arm = -Et * skew(r) if any(e != 0 for e in r) else sp.zeros(2, 3)
            out.append((b, Et.row_join(moment_arm), drill))
        return out


@dataclass(frozen=True)
class Triangle3(_Triangle):
    """Constant-strain triangle (CST) in plane stress: eom_pkg's ``triangle_3``.

    The in-plane displacement is interpolated linearly between the three nodes,
    so the strain is constant over the element::

        eps = sum_i [[N_i,x, 0], [0, N_i,y], [N_i,y, N_i,x]] (u_i, v_i)

    and the element stiffness is ``t |A| B^T C B`` (exact).  Rigid in-plane
    motions give no strain, a linear displacement field gives its strain exactly
    (the patch test).  In bending the CST is too stiff: it converges, from below
    in the deflection, but slowly.

    Parameters
    ----------
    name : str
    bodies : three str or Body
        The body that carries each node; three different bodies (ground allowed).
    locations : three 3-vectors
        Node positions [m], in the reference configuration.
    modulus : number or expr
        Young's modulus E [Pa], positive.
    poisson_ratio : number or expr
        nu, in (-1, 0.5]: 0.5 (incompressible) is regular in plane stress.
    thickness : number or expr
        Sheet thickness t [m], positive.

    Raises
    ------
    GeometryError
        Collinear or coincident nodes (zero area), a location that is not a 3-vector.
    MaterialError
        Non-positive modulus or thickness, Poisson ratio outside (-1, 0.5].
    NonFiniteError
        NaN or infinite values.
    ModelError
        Two nodes on one body, not three bodies/locations.

    Notes
    -----
    Contributes three elastic rows, minus the local strains ``(eps_x, eps_y,
    gamma_xy)`` (see the module docstring), with stiffness ``t |A| C``; their static
    force is ``t |A|`` times the stress ``(sigma_x, sigma_y, tau_xy)``, tension positive.
    Symbols are allowed in every field; the checks then apply where the value is
    known.

    Examples
    --------
    >>> from symeom import Triangle3
    >>> tri = Triangle3("sheet", ("a", "b", "c"), ((0, 0, 0), (2, 0, 0), (0, 1, 0)),
    ...                 modulus=200e9, poisson_ratio=0.3, thickness=0.001)
    >>> tri.area
    1
    """

    def contributions(self, ctx: Context) -> list[Contribution]:
        """Three strain rows and the stiffness ``t |A| C`` (see the class docstring)."""
        f = self.frame
        blocks = []
        for (b, trans, _), (gx, gy) in zip(self._node_blocks(ctx), f.grads, strict=True):
            Bi = sp.Matrix([[gx, 0], [0, gy], [gy, gx]])
            blocks.append((b, -Bi * trans))
        S = self.thickness * f.area * self.material
        z = sp.zeros(3, 3)
        return [Elastic(self, Rows(tuple(blocks), 3, None), S, z, z)]


@dataclass(frozen=True)
class Triangle5(_Triangle):
    """Membrane triangle with drilling rotations (Ellis): eom_pkg's ``triangle_5``.

    Each node also carries its body's rotation about the normal, ``theta_i``.
    The displacement field interpolates, with the linear shape functions, each
    node's rigid motion with half its rotation::

        u(x) = sum_i N_i(x) [u_i + (theta_i / 2) n x (x - x_i)]

    (quadratic, and continuous between elements that share an edge, so the mesh
    is conforming).  Its strain is linear: with ``(xi, eta)`` from the centroid,
    ``eps(x) = eps_c + (1/2) [[-eta, 0], [0, xi], [xi, -eta]] kappa``, where
    ``eps_c`` is the CST strain of the nodal displacements carried to the
    centroid, ``u_i + (theta_i / 2) n x (x_c - x_i)``, and ``kappa`` the
    gradient ``(Theta,x, Theta,y)`` of the interpolated drilling rotation.  The
    strain field has eom_pkg's five parameters (``eps_x = a1 + a2 y``,
    ``eps_y = a3 + a4 x``, ``gamma = a5 - a2 x - a4 y``) and the stiffness is its
    exact integral, which eom_pkg takes with the 3-point rule (exact here).

    Rigid motions (with ``theta_i`` the rigid rotation) give no strain.  One
    more mode has none: equal drilling rotations of the three nodes without
    translation (the field above vanishes); a mesh needs one drilling rotation
    held (or loaded through another item) to remove it.  In bending the element
    is much more flexible than the CST on the same mesh.

    Parameters
    ----------
    name, bodies, locations, modulus, poisson_ratio, thickness
        As :class:`Triangle3`.

    Raises
    ------
    GeometryError, MaterialError, NonFiniteError, ModelError
        As :class:`Triangle3`.

    Notes
    -----
    Contributes five elastic rows, minus ``(eps_c; kappa)``, with the block-diagonal
    stiffness ``diag(t |A| C, Q)``, ``Q = (t/4) integral L^T C L dA`` with
    ``L = [[-eta, 0], [0, xi], [xi, -eta]]`` (the cross terms vanish about the
    centroid; ``integral [xi, eta]^T [xi, eta] dA = (|A|/12) sum_i (xi_i, eta_i)^T
    (xi_i, eta_i)``).  Units: strains [-], curvatures ``kappa`` [rad/m], ``Q``
    [N m^3].
    """

    def contributions(self, ctx: Context) -> list[Contribution]:
        """Five rows ``(eps_c, kappa)`` and the stiffness ``diag(t |A| C, Q)``."""
        f = self.frame
        blocks = []
        for (b, trans, drill), (gx, gy), (xi, eta) in zip(self._node_blocks(ctx), f.grads,
                                                          f.coords, strict=True):
            Bi = sp.Matrix([[gx, 0], [0, gy], [gy, gx], [0, 0], [0, 0]])
            # theta_i: carried to the centroid (1/2 theta n x (-xi, -eta) = (eta, -xi) theta/2)
            Ti = sp.Matrix([gx * eta / 2, -gy * xi / 2, (gy * eta - gx * xi) / 2, gx, gy])
            blocks.append((b, -(Bi * trans + Ti * drill)))
        C = self.material
        t, nu = self.thickness, self.poisson_ratio
        g = (1 - nu) / 2
        sxx = sum(xi**2 for xi, _ in f.coords)
        syy = sum(eta**2 for _, eta in f.coords)
        sxy = sum(xi * eta for xi, eta in f.coords)
        c0 = self.modulus / (1 - nu**2)
        Q = t * f.area * c0 / 48 * sp.Matrix([[syy + g * sxx, -(nu + g) * sxy],
                                              [-(nu + g) * sxy, sxx + g * syy]])
        S = sp.diag(t * f.area * C, Q)
        z = sp.zeros(5, 5)
        return [Elastic(self, Rows(tuple(blocks), 5, None), S, z, z)]
