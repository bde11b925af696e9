"""An independent linearizer for the suspension and motorcycle examples.

It shares nothing with symeom's method (no small-rotation Jacobian rows, no
tangent-stiffness formulas): each body gets six coordinates, the displacement
``d`` of its mass centre and Euler angles ``(a, b, c)`` with the *finite*
rotation ``R = Rz(c) Ry(b) Rx(a)``, and every joint is written as nonlinear
equations ``g(q) = 0`` of the points and body-fixed directions it ties
together.  Values, gradients and Hessians at the reference ``q = 0`` come from
second-order forward differentiation (:class:`Jet`).  Then:

* the static multipliers ``lam`` (constraint reactions) and ``f`` (the static
  forces of the springs, whose preloads are unknown like reactions) solve
  ``dV/dq + G^T lam + sum f_e dL_e/dq = 0``, ``V`` the potential of the dead
  loads, ``G = dg/dq``, ``L_e`` the springs' length functions;
* the stiffness is the Hessian of the Lagrangian,
  ``W = d2V + sum lam_k d2g_k + sum f_e d2L_e + sum k_e dL_e dL_e^T``, the
  damping ``sum c_e dL_e dL_e^T`` (plus the tyre dampers below), the mass
  ``diag(m I, I_G)`` per body (the angle rates are the angular velocity at
  ``q = 0``);
* the reduced matrices are ``T^T (.) T``, ``T`` an orthonormal basis of the null
  space of ``G`` (the independent motions).

This is the textbook second-order condition of constrained equilibrium; the
reduced ``T^T W T`` does not depend on how the constraints are written, only on
the constrained manifold, so it is a fair reference for any correct
linearization.  All bodies may translate at a common speed ``u`` along x (a
frame that moves with them): then a damper along a body-fixed direction ``n``
at a material point ``p`` resists the slip velocity ``n . (u x + dp/dt)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg


class Jet:
    """Value, gradient and Hessian of a function of ``q`` at ``q = 0`` (second-order AD)."""

    __slots__ = ("v", "g", "H")

    def __init__(self, v, g, H):
        self.v, self.g, self.H = float(v), g, H

    @staticmethod
    def const(v, n: int) -> Jet:
        return Jet(v, np.zeros(n), np.zeros((n, n)))

    @staticmethod
    def var(i: int, n: int) -> Jet:
        g = np.zeros(n)
        g[i] = 1.0
        return Jet(0.0, g, np.zeros((n, n)))

    def _lift(self, o) -> Jet:
        return o if isinstance(o, Jet) else Jet.const(o, self.g.size)

    def __add__(self, o):
        o = self._lift(o)
        return Jet(self.v + o.v, self.g + o.g, self.H + o.H)

    __radd__ = __add__

    def __neg__(self):
        return Jet(-self.v, -self.g, -self.H)

    def __sub__(self, o):
        return self + (-self._lift(o))

    def __rsub__(self, o):
        return self._lift(o) - self

    def __mul__(self, o):
        if not isinstance(o, Jet):
            return Jet(self.v * o, self.g * o, self.H * o)
        return Jet(self.v * o.v, self.v * o.g + o.v * self.g,
                   self.v * o.H + o.v * self.H + np.outer(self.g, o.g) + np.outer(o.g, self.g))

    __rmul__ = __mul__

    def sqrt(self) -> Jet:
        s = np.sqrt(self.v)
        return Jet(s, self.g / (2 * s), self.H / (2 * s) - np.outer(self.g, self.g) / (4 * s**3))


def _sin(x: Jet) -> Jet:
    return Jet(np.sin(x.v), np.cos(x.v) * x.g, np.cos(x.v) * x.H - np.sin(x.v) * np.outer(x.g, x.g))


def _cos(x: Jet) -> Jet:
    return Jet(np.cos(x.v), -np.sin(x.v) * x.g,
               -np.sin(x.v) * x.H - np.cos(x.v) * np.outer(x.g, x.g))


def _times(x, y):
    """Product with any Jet on the left (numpy scalars would try to broadcast a Jet)."""
    if isinstance(x, Jet):
        return x * (y if isinstance(y, Jet) else float(y))
    return y * float(x) if isinstance(y, Jet) else float(x) * float(y)


def _matmul(A, B):
    return [[sum((_times(A[i][k], B[k][j]) for k in range(3)), 0.0) for j in range(3)]
            for i in range(3)]


def _rot(a: Jet, b: Jet, c: Jet):
    ca, sa, cb, sb, cc, sc = _cos(a), _sin(a), _cos(b), _sin(b), _cos(c), _sin(c)
    rx = [[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]]
    ry = [[cb, 0.0, sb], [0.0, 1.0, 0.0], [-sb, 0.0, cb]]
    rz = [[cc, -sc, 0.0], [sc, cc, 0.0], [0.0, 0.0, 1.0]]
    return _matmul(rz, _matmul(ry, rx))


def dot(a, b) -> Jet:
    return sum((_times(x, y) for x, y in zip(a, b, strict=True)), 0.0)


@dataclass
class _Body:
    index: int
    mass: float
    inertia: np.ndarray
    centre: np.ndarray
    d: list
    R: list


class Reference:
    """Build a model from points, directions and constraint functions; then :meth:`linearize`.

    Parameters
    ----------
    n_bodies : int
        Number of bodies that will be added (ground excluded).
    speed : float
        Common forward speed of all bodies (for :meth:`slip_damper`).
    """

    def __init__(self, n_bodies: int, speed: float = 0.0):
        self.n = 6 * n_bodies
        self.speed = float(speed)
        self.bodies: dict[str, _Body] = {}
        self.constraints: list[Jet] = []
        self.springs: list = []  # (L jet, k, c)
        self.potential = Jet.const(0.0, self.n)
        self.slip_dampers: list = []  # (lateral position jet, n_x jet, c)

    # ----------------------------------------------------------------- building
    def body(self, name: str, mass: float, inertia, centre) -> None:
        k = len(self.bodies)
        q = [Jet.var(6 * k + i, self.n) for i in range(6)]
        inertia = np.diag(inertia) if np.ndim(inertia) == 1 else np.asarray(inertia, float)
        self.bodies[name] = _Body(k, float(mass), inertia, np.asarray(centre, float), q[:3],
                                  _rot(*q[3:]))

    def point(self, name: str, p) -> list:
        """Position of the material point of ``name`` that is at ``p`` in the reference."""
        p = np.asarray(p, float)
        if name == "ground":
            return [Jet.const(x, self.n) for x in p]
        b = self.bodies[name]
        r = p - b.centre
        return [b.d[i] + float(b.centre[i])
                + sum((_times(b.R[i][j], r[j]) for j in range(3)), 0.0) for i in range(3)]

    def direction(self, name: str, n) -> list:
        """A direction fixed in body ``name`` (``n`` in the reference)."""
        n = np.asarray(n, float)
        if name == "ground":
            return [Jet.const(x, self.n) for x in n]
        R = self.bodies[name].R
        return [sum((_times(R[i][j], n[j]) for j in range(3)), Jet.const(0.0, self.n))
                for i in range(3)]

    def coincide(self, b1, b2, p, directions=None) -> None:
        """Points of ``b1`` and ``b2`` at ``p`` coincide (along ``directions``, fixed in b2)."""
        d = [x - y for x, y in zip(self.point(b1, p), self.point(b2, p), strict=True)]
        if directions is None:
            self.constraints += d
        else:
            self.constraints += [dot(d, self.direction(b2, n)) for n in directions]

    def align(self, b1, b2, axis, normals) -> None:
        """``axis`` fixed in ``b1`` stays normal to ``normals`` fixed in ``b2`` (a hinge)."""
        a = self.direction(b1, axis)
        self.constraints += [dot(a, self.direction(b2, n)) for n in normals]

    def weld_rotation(self, b1, b2) -> None:
        """No relative rotation."""
        ex, ey, ez = np.eye(3)
        self.align(b1, b2, ex, (ey, ez))
        self.align(b1, b2, ey, (ez,))

    def line_length(self, b1, p1, b2, p2) -> Jet:
        d = [x - y for x, y in zip(self.point(b1, p1), self.point(b2, p2), strict=True)]
        return dot(d, d).sqrt()

    def link(self, b1, p1, b2, p2) -> None:
        self.constraints.append(self.line_length(b1, p1, b2, p2))

    def spring(self, length: Jet, k: float, c: float = 0.0) -> None:
        self.springs.append((length, float(k), float(c)))

    def load(self, name, p, force) -> None:
        """A dead load: potential ``-F . x_p``."""
        x = self.point(name, p)
        self.potential = self.potential - dot(np.asarray(force, float), x)

    def weight(self, name, g: float, direction=(0, 0, -1)) -> None:
        b = self.bodies[name]
        self.load(name, b.centre, b.mass * g * np.asarray(direction, float))

    def slip_damper(self, name, p, n, c: float) -> None:
        """Damper ``c`` against the velocity of material point ``p`` along ``n`` (fixed in
        the body), the body moving at the common speed along x."""
        x = self.point(name, p)
        nb = self.direction(name, n)
        n0 = np.asarray(n, float)
        self.slip_dampers.append((dot(n0, x), nb[0], float(c)))

    # -------------------------------------------------------------- linearizing
    def linearize(self) -> dict:
        """Reduced ``M, C, K`` (in the basis ``T``), the multipliers, ``T``."""
        n = self.n
        G = np.array([g.g for g in self.constraints]).reshape(-1, n)
        dL = [L.g for L, _, _ in self.springs]
        gV = self.potential.g
        A = np.vstack([G] + [d[None, :] for d in dL]).T
        sol, *_ = np.linalg.lstsq(A, -gV, rcond=None)
        residual = float(np.linalg.norm(A @ sol + gV))
        determinate = np.linalg.matrix_rank(A, tol=1e-9 * max(1.0, np.abs(A).max())) == A.shape[1]
        lam, f = sol[: G.shape[0]], sol[G.shape[0]:]
        W = self.potential.H.copy()
        for lk, g in zip(lam, self.constraints, strict=True):
            W += lk * g.H
        C = np.zeros((n, n))
        for fe, (L, k, c) in zip(f, self.springs, strict=True):
            W += fe * L.H + k * np.outer(L.g, L.g)
            C += c * np.outer(L.g, L.g)
        for lateral, nx, c in self.slip_dampers:
            J = lateral.g  # lateral velocity per q'
            h = self.speed * nx.g  # slip from turning n against the forward speed
            C += c * np.outer(J, J)
            W += c * np.outer(J, h)
        M = np.zeros((n, n))
        for b in self.bodies.values():
            k = 6 * b.index
            M[k : k + 3, k : k + 3] = b.mass * np.eye(3)
            M[k + 3 : k + 6, k + 3 : k + 6] = b.inertia
        T = scipy.linalg.null_space(G) if G.size else np.eye(n)
        return {"M": T.T @ M @ T, "C": T.T @ C @ T, "K": T.T @ W @ T, "T": T, "lam": lam,
                "preloads": f, "static_residual": residual, "determinate": determinate}


def state_roots(M: np.ndarray, C: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Roots of ``M q'' + C q' + K q = 0``."""
    n = M.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    return np.linalg.eigvals(A)


def unit_and_normals(axis) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``axis`` normalized and two unit normals completing a right-handed frame."""
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    e = np.eye(3)[np.argmin(np.abs(a))]
    n1 = np.cross(e, a)
    n1 /= np.linalg.norm(n1)
    return a, n1, np.cross(a, n1)


def precise_roots(eqs, dps: int = 40, zero: float = 1e-12) -> tuple[np.ndarray, int]:
    """Non-zero roots of symeom's (numeric) equations in ``dps``-digit arithmetic, and the
    number of roots below ``zero`` (relative to the largest).

    symeom's default coordinates can make the double-precision state matrix very
    ill-conditioned (a defective double zero root next to small real roots); the exact
    matrices evaluated to ``dps`` digits avoid that.
    """
    import mpmath

    with mpmath.workdps(dps):
        n = {k: mpmath.matrix(getattr(eqs, k).evalf(dps).tolist()) for k in "MCKRS"}
        nq, nv = eqs.S.shape
        Mi = mpmath.inverse(n["M"])
        A = mpmath.zeros(nq + nv, nq + nv)
        blocks = (n["R"], n["S"], -Mi * n["K"], -Mi * n["C"])
        for (r0, c0), blk in zip(((0, 0), (0, nq), (nq, 0), (nq, nq)), blocks, strict=True):
            for i in range(blk.rows):
                for j in range(blk.cols):
                    A[r0 + i, c0 + j] = blk[i, j]
        s = np.array([complex(e) for e in mpmath.eig(A)[0]])
    small = np.abs(s) <= zero * np.abs(s).max()
    return s[~small], int(small.sum())
