"""The derived linear equations of motion: a symbolic result object.

The equations are held in the structured form that every later step uses::

    q' = R q + S v                       (kinematics; R = 0, S = I if holonomic)
    M v' + C v + K q = F u + G u'        (dynamics)
    y  = Cq q + Cv v + Ca v' + D u       (outputs)

``q`` are the independent position coordinates (``coordinates``), ``v`` the
independent speeds (``speeds``; ``v = q'`` for a holonomic system), ``u`` the
actuator inputs and ``y`` the sensor outputs.  For a holonomic system this is
the familiar ``M q'' + C q' + K q = F u + G u'``.  Acceleration outputs (``Ca``)
use ``v' = M^-1 (F u - C v - K q)``: like EoM they omit the impulsive ``G u'``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import TYPE_CHECKING, Any, NamedTuple

import sympy as sp

from ..parameters import Parameter
from .blocks import canonical
from .conditions import substituted
from .linalg import diagonal_blocks, solve_exact
from .preload import Statics, item_preloads, statics_of

if TYPE_CHECKING:
    from .system import System
from .speed import speed_polynomial

#: Compilers of Equations into numeric models, by backend name.  The numeric
#: stage registers its own ("numpy") when it is imported, which ``import symeom``
#: does; the symbolic stage itself never imports the numeric one.
BACKENDS: dict[str, Callable] = {}


def register_backend(name: str, compiler: Callable) -> None:
    """Make ``Equations.compile(backend=name)`` call ``compiler(eqs, backend=name, speed=...)``."""
    BACKENDS[name] = compiler


class SymbolicStateSpace(NamedTuple):
    """Explicit state space ``x' = A x + B u``, ``y = C x + D u`` (:meth:`Equations.state_space`).

    Unpacks as ``A, B, C, D`` like the tuple it replaces; the numeric stage's
    :class:`~symeom.numeric.StateSpaceMatrices` has the same field names.
    """

    A: sp.Matrix
    B: sp.Matrix
    C: sp.Matrix
    D: sp.Matrix


class Descriptor(NamedTuple):
    """Descriptor form ``E x' = A x + B u``, ``y = C x + D u`` (:meth:`Equations.descriptor`).

    Unpacks as ``E, A, B, C, D, states``; ``states`` names the entries of ``x``.
    """

    E: sp.Matrix
    A: sp.Matrix
    B: sp.Matrix
    C: sp.Matrix
    D: sp.Matrix
    states: list[str]


@dataclass
class Equations:
    """Linearized equations of motion of a :class:`~symeom.symbolic.system.System`.

    Attributes
    ----------
    name : str
        System name.
    convention : {"consistent", "eom"}
        Velocity convention used across items (see :func:`symeom.derive`).
    coordinates : list of str
        Names of the independent coordinates ``q`` (e.g. ``chassis_z`` [m],
        ``chassis_pitch`` [rad]).
    speeds : list of str
        Names of the independent speeds ``v``.
    inputs, outputs : list of str
        Actuator and sensor names, in definition order.
    input_units, output_units : list of str
        Units of each input and output.
    M, C, K, F, G : sympy.Matrix
        Dynamic matrices (shapes nv x nv, nv x nv, nv x nq, nv x nu, nv x nu).
    R, S : sympy.Matrix
        Kinematic matrices (nq x nq, nq x nv): ``q' = R q + S v + Fq u``.
    Cq, Cv, Ca, D : sympy.Matrix
        Output matrices (ny x nq, ny x nv, ny x nv, ny x nu).
    parameters : list of Parameter
        The free symbols with their default values and units.
    speed : str or None
        Name of the forward-speed parameter (the symbol in the bodies' nominal
        velocities), used by :meth:`compile` and :meth:`speed_polynomial`.
    preloads : dict of str to sympy.Matrix
        Static force of every constraint and flexible item at the reference
        configuration, one entry per constrained/elastic direction (forces then
        moments, EoM's order; lines: tension positive) [N, N m].
    derivation_seconds : float
        Wall time of :func:`symeom.derive` [s].
    statics : Statics or None
        The derivation's static problem (solved lazily); ``None``: rebuilt from
        ``system`` when :attr:`preloads` is first asked for.
    Fq : sympy.Matrix
        Kinematics' input (nq x nu); zero unless an input drives a massless coordinate.
    substitutions : tuple of dict
        The replacements :meth:`subs` applied since the derivation, in order;
        :attr:`preloads` applies them too, so every derived quantity of a
        substituted copy agrees with its matrices.
    conditions : tuple of Condition
        What the items require of their symbolic fields (a thickness ``t`` positive,
        a Poisson ratio in ``(-1, 0.5]``, an inertia matrix positive semi-definite;
        :class:`~symeom.items.api.Condition`): :meth:`subs` refuses numbers that
        violate them, and compiled models and generated modules refuse such
        parameter values, naming the item, the field and the value.
    """

    name: str
    convention: str
    coordinates: list[str]
    speeds: list[str]
    inputs: list[str]
    outputs: list[str]
    M: sp.Matrix
    C: sp.Matrix
    K: sp.Matrix
    F: sp.Matrix
    G: sp.Matrix
    R: sp.Matrix
    S: sp.Matrix
    Cq: sp.Matrix
    Cv: sp.Matrix
    Ca: sp.Matrix
    D: sp.Matrix
    parameters: list[Parameter] = field(default_factory=list)
    input_units: list[str] = field(default_factory=list)
    output_units: list[str] = field(default_factory=list)
    derivation_seconds: float = float("nan")
    coordinate_units: list[str] = field(default_factory=list)
    speed: str | None = None
    system: System | None = field(default=None, repr=False, compare=False)
    statics: Statics | None = field(default=None, repr=False, compare=False)
    substitutions: tuple[dict, ...] = field(default=(), repr=False, compare=False)
    conditions: tuple = field(default=(), repr=False, compare=False)
    Fq: sp.Matrix = None  # None: zero (set in __post_init__)

    def __post_init__(self) -> None:
        self.Fq = sp.zeros(self.R.rows, self.F.cols) if self.Fq is None else self.Fq

    @cached_property
    def preloads(self) -> dict[str, sp.Matrix]:
        """Static force of every constraint and flexible item (see the class docstring).

        Computed on first use: the derivation itself solves the static problem
        only where a preload enters the tangent stiffness.  The replacements of
        :meth:`subs` are applied to it as to the matrices.
        """
        statics = self.statics
        if statics is None:
            if self.system is None:
                raise ValueError("preloads need the system the equations were derived from")
            statics = statics_of(self.system)
        out = item_preloads(statics)
        for rep in self.substitutions:
            out = {name: f.xreplace(rep) for name, f in out.items()}
        return out

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["statics"] = None  # holds item closures; rebuilt from the system on demand
        return state

    # ------------------------------------------------------------------ shape
    @property
    def is_holonomic(self) -> bool:
        """True when every speed is the rate of one coordinate (``v = q'``)."""
        return len(self.speeds) == len(self.coordinates) and self.R.is_zero_matrix and (
            self.S == sp.eye(len(self.coordinates))
        )

    @property
    def states(self) -> list[str]:
        """State names of :meth:`state_space`: coordinates, then speeds."""
        return list(self.coordinates) + list(self.speeds)

    @property
    def free_symbols(self) -> set[sp.Symbol]:
        """All symbols that appear in the matrices."""
        syms: set[sp.Symbol] = set()
        for m in self.matrices().values():
            syms |= m.free_symbols
        return syms

    @property
    def symbols(self) -> list[sp.Symbol]:
        """Free symbols in a stable order: declared parameters first, then the rest by name."""
        free = self.free_symbols
        ordered = [p.symbol for p in self.parameters if p.symbol in free]
        rest = sorted(free - set(ordered), key=lambda s: s.name)
        return ordered + rest

    def matrices(self) -> dict[str, sp.Matrix]:
        """All matrices by name: M, C, K, F, G, R, S, Fq, Cq, Cv, Ca, D."""
        names = ("M", "C", "K", "F", "G", "R", "S", "Fq", "Cq", "Cv", "Ca", "D")
        return {n: getattr(self, n) for n in names}

    # --------------------------------------------------------------- forms
    def descriptor(self) -> Descriptor:
        """Descriptor form ``E x' = A x + B u``, ``y = C x + D u``.

        States are ``[q, v]`` and ``E = diag(I, M)``.  When ``G != 0`` the
        input-rate term is absorbed exactly by a third block of states
        ``z = M v - G u`` with an algebraic row ``0 = -M v + z + G u``, so that
        no symbolic inverse of ``M`` is needed.

        Returns
        -------
        Descriptor
            ``(E, A, B, C, D, states)``: sympy matrices and the state names.
        """
        nq, nv, nu = len(self.coordinates), len(self.speeds), len(self.inputs)
        ny = len(self.outputs)
        Z = sp.zeros
        # Ca v' is an output of accelerations: write it through the dynamics, with E.
        if self.G.is_zero_matrix:
            E = sp.diag(sp.eye(nq), self.M)
            A = _blocks([[self.R, self.S], [-self.K, -self.C]])
            B = self.Fq.col_join(self.F) if nu else Z(nq + nv, 0)
            states = self.states
        else:
            E = sp.diag(sp.eye(nq), Z(nv, nv), sp.eye(nv))
            A = _blocks([[self.R, self.S, Z(nq, nv)],
                         [Z(nv, nq), -self.M, sp.eye(nv)],
                         [-self.K, -self.C, Z(nv, nv)]])
            B = sp.Matrix.vstack(self.Fq, self.G, self.F)
            states = self.states + [f"{s}_momentum" for s in self.speeds]
        if self.Ca.is_zero_matrix:
            Cx = self.Cq.row_join(self.Cv) if ny else Z(0, nq + nv)
            D = self.D
        else:
            Minv_ca = self._solve_m_transpose(self.Ca)  # Ca M^-1
            Cx = (self.Cq - Minv_ca * self.K).row_join(self.Cv - Minv_ca * self.C)
            D = self.D + Minv_ca * self.F
        if len(states) > nq + nv:
            Cx = Cx.row_join(Z(ny, nv))
        return Descriptor(E, A, B, Cx, D, states)

    def _solve_m_transpose(self, X: sp.Matrix) -> sp.Matrix:
        """``X M^-1`` by an exact solve (no explicit inverse)."""
        return solve_exact(self.M.T, X.T).T

    def state_space(self, reduce_limit: int = 8) -> SymbolicStateSpace:
        """Explicit state space ``x' = A x + B u``, ``y = C x + D u``.

        States are ``x = [q, v - M^-1 G u]`` (the second block equals ``v``
        whenever ``G = 0``).  ``M`` is solved exactly, never inverted
        element-wise, one diagonal block at a time (a decoupled body or
        kinematic group is a block of its own).  A block whose entries and
        right-hand sides hold at most ``reduce_limit`` symbols is solved in
        lowest terms; a larger one (the fully symbolic bicycle's lean/steer
        pair) is left as nested fractions, which are far shorter than their
        expanded quotient.  Use :meth:`compile` for numbers.

        Returns
        -------
        SymbolicStateSpace
            ``(A, B, C, D)``, sympy matrices; the states are :attr:`states`.
        """
        nq, nv, nu = len(self.coordinates), len(self.speeds), len(self.inputs)
        rhs = sp.Matrix.hstack(self.K, self.C, self.F, self.G)
        sol = sp.zeros(nv, rhs.cols)
        cols = list(range(rhs.cols))
        for idx in diagonal_blocks(self.M):
            Mb, Rb = self.M.extract(idx, idx), rhs.extract(idx, cols)
            if len(idx) == 1:
                Xb = Rb.applyfunc(lambda e, m=Mb[0, 0]: canonical(e / m) if e != 0 else e)
            elif len(Mb.free_symbols | Rb.free_symbols) <= reduce_limit:
                Xb = solve_exact(Mb, Rb)
            else:
                Xb = Mb.LUsolve(Rb)
            for k, i in enumerate(idx):
                sol[i, :] = Xb[k, :]
        MK = sol[:, :nq]
        MC = sol[:, nq : nq + nv]
        MF = sol[:, nq + nv : nq + nv + nu]
        MG = sol[:, nq + nv + nu :]
        A = _blocks([[self.R, self.S], [-MK, -MC]])

        def clean(m: sp.Matrix) -> sp.Matrix:
            small = len(m.free_symbols) <= reduce_limit
            return m.applyfunc(lambda e: canonical(e) if e != 0 and small else e)

        if MG.is_zero_matrix:
            B = sp.Matrix.vstack(self.Fq, MF)
            D = self.D + (clean(self.Ca * MF) if not self.Ca.is_zero_matrix else
                          sp.zeros(*self.D.shape))
        else:
            B = clean(sp.Matrix.vstack(self.S * MG + self.Fq, MF - MC * MG))
            # y = Cq q + Cv v + Ca v' + D u, with v = x2 + MG u and v' = -MK q - MC v + MF u
            D = clean(self.D + (self.Cv - self.Ca * MC) * MG + self.Ca * MF)
        if self.Ca.is_zero_matrix:
            Cx = sp.Matrix.hstack(self.Cq, self.Cv)
        else:
            Cx = clean(sp.Matrix.hstack(self.Cq - self.Ca * MK, self.Cv - self.Ca * MC))
        return SymbolicStateSpace(A, B, Cx, D)

    # ---------------------------------------------------------- evaluation
    def subs(self, values: dict) -> Equations:
        """A copy with symbols replaced by values.

        Parameters
        ----------
        values : dict
            Keys are symbol names or symbols, matched **by name** against the
            model's own symbols (those of the matrices, the declared parameters
            and the items of the system), so ``{"m": 2}`` replaces the model's
            ``m`` whatever its assumptions (``positive=True`` ...).  Values are
            real numbers or SymPy expressions.

        Raises
        ------
        ParameterError
            For a name that is none of the model's symbols, or a value that is
            not a real number or expression (a string, say).
        NonFiniteError
            For NaN or infinity.
        ModelError
            (the item's own subclass: ``MaterialError``, ``InertiaError`` ...) for a
            value that violates one of the items' :attr:`conditions`, such as a
            negative thickness, naming the item and the field.
        """
        from ..errors import ParameterError
        from ..parameters import item_symbols, to_sympy

        symbols = set(self.free_symbols) | {p.symbol for p in self.parameters}
        if self.system is not None:
            symbols |= item_symbols(self.system.items)
        own: dict[str, list[sp.Symbol]] = {}
        for sym in sorted(symbols, key=sp.default_sort_key):
            own.setdefault(sym.name, []).append(sym)
        rep, unknown = {}, []
        for k, v in values.items():
            name = k.name if isinstance(k, sp.Symbol) else str(k)
            if name not in own:
                unknown.append(name)
                continue
            checked = to_sympy(v, None, f"model {self.name!r}: the value of {name!r}",
                               ParameterError)
            value = sp.sympify(v) if isinstance(v, float) else checked
            # the very symbol when it is the model's, else every model symbol of that name
            for target in [k] if k in symbols else own[name]:
                rep[target] = value
        if unknown:
            raise ParameterError(
                None, f"model {self.name!r}: subs: unknown symbol(s) {', '.join(sorted(unknown))};"
                      f" the model's symbols are {', '.join(sorted(own)) or '(none)'}")
        conditions = substituted(self.conditions, rep)
        new = {n: m.xreplace(rep) for n, m in self.matrices().items()}
        names = {s.name for s in rep}
        kept = [p for p in self.parameters if p.name not in names]
        return replace(self, **new, parameters=kept, conditions=conditions,
                       substitutions=(*self.substitutions, rep))

    def defaults(self) -> dict[sp.Symbol, float | None]:
        """Default numbers of the free symbols (from the model's parameters)."""
        return {p.symbol: p.default for p in self.parameters}

    def compile(self, backend: str = "numpy") -> Any:
        """Compile into a fast numeric model (:class:`symeom.numeric.compiled.CompiledModel`).

        Parameters default to the numbers the model was built with; when the
        matrices are polynomial in the forward speed (``self.speed``), a speed
        sweep is evaluated as a sum of precomputed coefficient matrices.

        Examples
        --------
        >>> import symeom
        >>> from symeom.models.half_car import half_car
        >>> num = symeom.derive(half_car()).compile()
        >>> num.eigenvalues(u=50.0).shape
        (8,)
        """
        if backend not in BACKENDS:
            raise ValueError(f"unknown backend {backend!r}; available: {', '.join(BACKENDS)}")
        return BACKENDS[backend](self, backend=backend, speed=self.speed or "u")

    def speed_polynomial(self, speed: str | None = None
                         ) -> dict[str, dict[int, sp.Matrix]] | None:
        """Coefficient matrices of each matrix as a Laurent polynomial in the speed.

        Returns
        -------
        dict or None
            ``{matrix name: {power: sympy.Matrix}}`` (speed-free coefficients),
            or ``None`` where some entry is not a Laurent polynomial in the speed;
            e.g. the Whipple bicycle gives ``C = {1: C1}``, ``K = {0: K0, 2: K2}``.
        """
        return speed_polynomial(self, speed or self.speed or "u")

    # ---------------------------------------------------------- printing
    def latex(self, which: tuple[str, ...] = ("M", "C", "K", "F", "G")) -> str:
        """LaTeX of the equations: coordinate vector and the chosen matrices."""
        parts = []
        qs = sp.Matrix([sp.Symbol(_latex_name(c)) for c in self.coordinates])
        parts.append(r"\mathbf{q} = " + sp.latex(qs))
        if not self.is_holonomic:
            vs = sp.Matrix([sp.Symbol(_latex_name(c)) for c in self.speeds])
            parts.append(r"\mathbf{v} = " + sp.latex(vs))
        for n in which:
            m = getattr(self, n)
            if m.shape[0] and m.shape[1]:
                parts.append(rf"\mathbf{{{n}}} = " + sp.latex(m))
        return r",\quad ".join(parts)

    def _repr_latex_(self) -> str:
        if self.is_holonomic:
            head = r"\mathbf{M}\ddot{\mathbf{q}} + \mathbf{C}\dot{\mathbf{q}}"
            head += r" + \mathbf{K}\mathbf{q} = \mathbf{F}\mathbf{u} + \mathbf{G}\dot{\mathbf{u}}"
        else:
            head = r"\dot{\mathbf{q}} = \mathbf{R}\mathbf{q} + \mathbf{S}\mathbf{v},\ "
            head += r"\mathbf{M}\dot{\mathbf{v}} + \mathbf{C}\mathbf{v} + \mathbf{K}\mathbf{q}"
            head += r" = \mathbf{F}\mathbf{u} + \mathbf{G}\dot{\mathbf{u}}"
        which: tuple[str, ...] = ("M", "C", "K", "F", "G")
        if not self.is_holonomic:
            which = ("R", "S") + which
        return "$$" + head + r"\\" + self.latex(which) + "$$"

    def to_markdown(self) -> str:
        """Markdown text with the equations as LaTeX blocks."""
        lines = [f"## {self.name} ({self.convention} convention)", ""]
        lines.append("Coordinates: " + ", ".join(f"`{c}`" for c in self.coordinates))
        if not self.is_holonomic:
            lines.append("Speeds: " + ", ".join(f"`{c}`" for c in self.speeds))
        lines.append("Inputs: " + ", ".join(f"`{c}`" for c in self.inputs))
        lines.append("Outputs: " + ", ".join(f"`{c}`" for c in self.outputs))
        lines.append("")
        for n, m in self.matrices().items():
            if m.shape[0] and m.shape[1] and not (n in ("R", "Fq") and m.is_zero_matrix):
                if self.is_holonomic and n in ("R", "S"):
                    continue
                lines += ["$$", rf"\mathbf{{{n}}} = " + sp.latex(m), "$$", ""]
        return "\n".join(lines)

    def __repr__(self) -> str:
        return (
            f"Equations({self.name!r}, convention={self.convention!r}, "
            f"coordinates={self.coordinates}, inputs={self.inputs}, outputs={self.outputs})"
        )


def _integral_floats(e: sp.Expr, digits: int) -> sp.Expr:
    """Floats that read as integers at ``digits`` digits as integers (``2200``, not ``2200.0``)."""
    reps = {}
    for f in e.atoms(sp.Float):
        shown = float(f"{float(f):.{digits}g}")
        if shown.is_integer() and abs(shown) < 1e15:
            reps[f] = sp.Integer(int(shown))
    return e.xreplace(reps) if reps else e


def decimal(m: sp.Matrix | sp.Expr, digits: int = 6) -> sp.Matrix | sp.Expr:
    """A matrix or expression with every number as a decimal of ``digits`` digits.

    Exact integers stay integers; ``pi`` and rationals are evaluated.

    Examples
    --------
    >>> import sympy as sp
    >>> u = sp.Symbol("u")
    >>> decimal(sp.Rational(8651885830784913, 5000000000000) + 2200 * u)
    2200*u + 1730.38
    """
    def one(e: sp.Expr) -> sp.Expr:
        if not isinstance(e, sp.Basic) or e.is_Integer:
            return e
        return _integral_floats(sp.N(e, digits), digits)

    if isinstance(m, sp.MatrixBase):
        return m.applyfunc(one)
    return one(sp.sympify(m))


def _blocks(rows: list[list[sp.Matrix]]) -> sp.Matrix:
    """A block matrix from rows of blocks (``sympy.BlockMatrix`` is far slower to flatten)."""
    return sp.Matrix.vstack(*[sp.Matrix.hstack(*row) for row in rows])


def _latex_name(name: str) -> str:
    base, _, rest = name.partition("_")
    sep = r"\,"
    return base + "_{" + rest.replace("_", sep) + "}" if rest else base
