"""The float path against the exact path on odd and bad inputs (issue 25's kinds).

Each case runs :func:`symeom.derive` and :func:`symeom.derive_numeric` on the same
system and asserts the same outcome: the same error type with the same message, or
equal matrices and eigenvalues -- and, where the answer is known by hand, that answer.
All systems are bodies on vertical sliders (one coordinate each, ``z``).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from symeom import (
    Actuator,
    Body,
    ModelError,
    NoDynamicsError,
    NonFiniteError,
    RigidPoint,
    Sensor,
    Spring,
    System,
    derive,
    derive_numeric,
)


def _slider(s: System, body: str, z: float) -> None:
    s.add(RigidPoint(f"{body} guide", (body, "ground"), (0, 0, z), forces=2, moments=3,
                     axis=(0, 0, 1)))


def _spring(s: System, name: str, bodies: tuple[str, str], z1: float, z2: float,
            k: float, c: float = 0.0) -> None:
    s.add(Spring(name, bodies, ((0, 0, z1), (0, 0, z2)), stiffness=k, damping=c))


def _both(build):
    """(exact outcome, float outcome): each the equations' eigenvalues and matrices, or the
    exception raised (at derivation or evaluation)."""
    out = []
    for derive_with in (derive, derive_numeric):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                eqs = derive_with(build())
                num = eqs.compile()
                out.append((np.sort_complex(num.eigenvalues()), num.state_space()))
        except ModelError as exc:
            out.append(exc)
    return out


def _same_error(build, kind: type[ModelError], words: str) -> None:
    exact, floats = _both(build)
    assert type(exact) is kind and type(floats) is kind, (exact, floats)
    assert str(exact) == str(floats)
    assert words in str(floats)


def _two_bodies(m_small: float, k_small: float) -> System:
    """Body ``a`` (1 kg) on a unit spring to body ``m`` (``m_small``), which a spring
    ``k_small`` holds to the ground."""
    s = System("two")
    s.add(Body("a", mass=1.0, location=(0, 0, 1)))
    s.add(Body("m", mass=m_small, location=(0, 0, 0)))
    _slider(s, "a", 1)
    _slider(s, "m", 0)
    _spring(s, "k", ("m", "ground"), 0, -1, k_small)
    _spring(s, "ka", ("a", "m"), 1, 0, 1.0)
    return s


def test_overflow_of_k_over_m_is_named_as_overflow():
    """A 1e-160 kg body on a 1e160 N/m spring: k/m = 1e320 exceeds double precision.
    M = diag(1, 1e-160) is regular (unit diagonal once scaled), so both paths must say
    overflow, not "M singular" -- alone and next to a 1 kg body."""
    def alone() -> System:
        s = System("ovf")
        s.add(Body("m", mass=1e-160))
        _slider(s, "m", 0)
        _spring(s, "k", ("m", "ground"), 0, -1, 1e160)
        return s

    _same_error(alone, NonFiniteError, "overflows double precision")
    _same_error(lambda: _two_bodies(1e-160, 1e160), NonFiniteError,
                "overflows double precision")


def test_small_mass_is_a_mass():
    """A 1e-14 kg body beside a 1 kg one is not massless.  By hand (K = [[1, -1], [-1, 2]]
    in (a, m), M = diag(1, 1e-14)): the fast mode has omega^2 = 2/1e-14 (to 1e-14), the
    slow one 1 kg on two unit springs in series, omega^2 = 1/2."""
    exact, floats = _both(lambda: _two_bodies(1e-14, 1.0))
    for w in (exact[0], floats[0]):
        np.testing.assert_allclose(np.sort(np.abs(w.imag))[::2], [0.5 ** 0.5, 2e14 ** 0.5],
                                   rtol=1e-7)
    np.testing.assert_allclose(floats[0], exact[0], rtol=1e-10)


def test_all_massless_first_order_system_is_named():
    """A massless body on a spring and damper is the first-order system c z' + k z = 0:
    both paths refuse it as such (NoDynamicsError), not as an underconstrained body."""
    def build() -> System:
        s = System("first_order")
        s.add(Body("m", mass=0))
        _slider(s, "m", 0)
        _spring(s, "kc", ("m", "ground"), 0, -1, 1000.0, 10.0)
        return s

    _same_error(build, NoDynamicsError, "first-order system")


def _massless_node(damped: bool) -> System:
    """A 10 kg body on a spring k1 = 1000 N/m to a massless node that k2 = 4000 N/m holds
    to the ground; a damper c = 30 N s/m from the body to the ground (or, when
    ``damped``, a 5 N s/m damper across k1 instead, making the node first order); a force
    on the node; sensors of both heights."""
    s = System("node")
    s.add(Body("m", mass=10.0, location=(0, 0, 1)))
    s.add(Body("n", mass=0))
    _slider(s, "m", 1)
    _slider(s, "n", 0)
    _spring(s, "k1", ("m", "n"), 1, 0, 1000.0, 5.0 if damped else 0.0)
    _spring(s, "k2", ("n", "ground"), 0, -1, 4000.0)
    if not damped:
        _spring(s, "c", ("m", "ground"), 1, 2, 0.0, 30.0)
    s.add(Actuator("f", ("n", "ground"), ((0, 0, 0), (0, 0, -1)), gain=1))
    s.add(Sensor("zn", ("n", "ground"), ((0, 0, 0), (0, 0, -1)), gain=1))
    s.add(Sensor("zm", ("m", "ground"), ((0, 0, 1), (0, 0, 0)), gain=1))
    return s


def test_input_on_spring_held_massless_coordinate_is_quasi_static():
    """The node follows quasi-statically: the body sees k1 k2 / (k1 + k2) = 800 N/m, so
    s = -1.5 +- j sqrt(80 - 2.25); the node's height reads the force directly,
    D = 1 / (k1 + k2) = 1/5000 m/N (static deflection), the body's not at all."""
    exact, floats = _both(lambda: _massless_node(damped=False))
    for w, (*_, D) in (exact, floats):
        np.testing.assert_allclose(w, [-1.5 - 1j * 77.75 ** 0.5, -1.5 + 1j * 77.75 ** 0.5],
                                   rtol=1e-12)
        np.testing.assert_allclose(np.abs(np.asarray(D, dtype=float)), [[1 / 5000], [0.0]],
                                   rtol=1e-12, atol=1e-15)
    for a, b in zip(exact[1], floats[1], strict=True):
        np.testing.assert_allclose(np.asarray(b, dtype=float), np.asarray(a, dtype=float),
                                   rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("path", ["exact", "float"])
def test_input_on_damped_massless_coordinate(path):
    """A force on a first-order (damped) massless node: both paths write it
    ``q' = R q + S v + Fq u``, with the roots of
    ``(10 s^2 + c s + k1)(c s + k1 + k2) - (c s + k1)^2`` (c = 5, k1 = 1000, k2 = 4000)
    and ``Fq`` the node's rate per unit force, ``1 / c``."""
    c, k1, k2 = 5.0, 1000.0, 4000.0
    want = np.roots(np.polysub(np.polymul([10.0, c, k1], [c, k1 + k2]),
                               np.polymul([c, k1], [c, k1])))
    eqs = (derive if path == "exact" else derive_numeric)(_massless_node(damped=True))
    np.testing.assert_allclose(np.sort_complex(eqs.compile().eigenvalues()),
                               np.sort_complex(want), rtol=1e-10)
    Fq = np.array(eqs.Fq.evalf() if path == "exact" else eqs.Fq, dtype=float).ravel()
    np.testing.assert_allclose(np.sort(np.abs(Fq))[-1], 1 / c, rtol=1e-12)


@pytest.mark.parametrize("mass", [0.0, 1e-300])
def test_massless_body_held_by_nothing_is_named_alike(mass):
    """A body with no (or a vanishing) mass that nothing holds: the same error either way."""
    def build() -> System:
        s = System("loose")
        s.add(Body("a", mass=1.0, location=(0, 0, 1)))
        s.add(Body("m", mass=mass))
        _slider(s, "a", 1)
        _slider(s, "m", 0)
        _spring(s, "ka", ("a", "ground"), 1, 2, 1.0)
        return s

    exact, floats = _both(build)
    assert type(exact) is type(floats) and str(exact) == str(floats), (exact, floats)
