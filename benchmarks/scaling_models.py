"""Models whose size is a parameter: the scaling benchmarks of the symbolic core.

* :func:`chain` - n masses on tracks along x, each joined to the previous one
  (the first to ground) by a spring-damper: the n-mass chain of
  ``sympy.physics.mechanics.models.multi_mass_spring_damper``.
* :func:`full_car_3d` - chassis heave/pitch/roll and four unsprung masses with
  weights, every parameter symbolic.
* :func:`spring_tree` - n blocks on vertical sliders with gravity, each hung
  from a parent (ground or an earlier block) and also sprung to ground: a
  statically indeterminate layout whose preload needs the stiffnesses.

Every parameter is a symbol when ``symbolic=True`` (the default).
"""

from __future__ import annotations

import random

import sympy as sp

from symeom import Body, RigidPoint, Spring, System, weight


def _symbols(names: str, symbolic: bool, values: dict):
    out = []
    for n in names.split():
        out.append(sp.Symbol(n, positive=True) if symbolic else values.get(n.rstrip("0123456789"),
                                                                            1.0))
    return out


def chain(n: int, symbolic: bool = True) -> System:
    """n masses ``m_i`` along x, springs ``k_i`` and dampers ``c_i`` to the previous mass."""
    s = System(f"chain_{n}")
    prev, prev_x = "ground", 0
    for i in range(n):
        m, k, c = (sp.Symbol(f"{v}{i}", positive=True) for v in "mkc") if symbolic else (
            1.0 + 0.1 * i, 100.0 + i, 1.0 + 0.01 * i)
        name = f"mass{i}"
        s.add(Body(name, mass=m, location=(i + 1, 0, 0)))
        s.add(RigidPoint(f"track{i}", (name, "ground"), (i + 1, 0, 0), forces=2, moments=3,
                         axis=(1, 0, 0)))
        s.add(Spring(f"spring{i}", (name, prev), ((i + 1, 0, 0), (prev_x, 0, 0)),
                     stiffness=k, damping=c))
        prev, prev_x = name, i + 1
    return s


def full_car_3d(symbolic: bool = True) -> System:
    """Chassis (heave, roll, pitch) on four corners, each an unsprung mass on a slider."""
    v = {"m": 1500.0, "Ixx": 500.0, "Iyy": 2500.0, "a": 1.2, "b": 1.5, "tf": 0.8, "tr": 0.78,
         "muf": 40.0, "mur": 35.0, "kf": 30000.0, "kr": 28000.0, "cf": 2500.0, "cr": 2300.0,
         "ktf": 200000.0, "ktr": 200000.0, "g": 9.81, "h": 0.5}
    S = {k: (sp.Symbol(k, positive=True) if symbolic else val) for k, val in v.items()}
    s = System("full_car_3d")
    h = S["h"]
    chassis = s.add(Body("chassis", mass=S["m"], inertia=(S["Ixx"], S["Iyy"], 0),
                         location=(0, 0, h)))
    s.add(weight(chassis, S["g"]))
    s.add(RigidPoint("chassis xy", (chassis, "ground"), (0, 0, h), forces=2, moments=0,
                     axis=(0, 0, 1)))
    s.add(RigidPoint("chassis yaw", (chassis, "ground"), (0, 0, h), forces=0, moments=1,
                     axis=(0, 0, 1)))
    corners = {"lf": (S["a"], S["tf"], "f"), "rf": (S["a"], -S["tf"], "f"),
               "lr": (-S["b"], S["tr"], "r"), "rr": (-S["b"], -S["tr"], "r")}
    for name, (x, y, axle) in corners.items():
        zu = sp.Rational(3, 10)
        body = s.add(Body(f"{name} wheel", mass=S[f"mu{axle}"], location=(x, y, zu)))
        s.add(weight(body, S["g"]))
        s.add(RigidPoint(f"{name} slider", (body, "ground"), (x, y, zu), forces=2, moments=3,
                         axis=(0, 0, 1)))
        s.add(Spring(f"{name} suspension", (chassis, body), ((x, y, h), (x, y, zu)),
                     stiffness=S[f"k{axle}"], damping=S[f"c{axle}"]))
        s.add(Spring(f"{name} tyre", (body, "ground"), ((x, y, zu), (x, y, 0)),
                     stiffness=S[f"kt{axle}"]))
    return s


def spring_tree(n: int, symbolic: bool = True, seed: int = 0, gravity: bool = True) -> System:
    """n blocks on vertical sliders, each hung from a random parent and sprung to ground."""
    rng = random.Random(seed)
    s = System(f"spring_tree_{n}")
    g = sp.Symbol("g", positive=True) if symbolic else 9.81
    heights = {}
    for i in range(n):
        name = f"block{i}"
        z = 2 * (i + 1)
        heights[name] = z
        m = sp.Symbol(f"m{i}", positive=True) if symbolic else 1.0 + rng.random()
        body = s.add(Body(name, mass=m, location=(i, 0, z)))
        if gravity:
            s.add(weight(body, g))
        s.add(RigidPoint(f"slider{i}", (name, "ground"), (i, 0, z), forces=2, moments=3,
                         axis=(0, 0, 1)))
        parent = rng.choice(["ground"] + [f"block{j}" for j in range(i)])
        zp = heights.get(parent, 0)
        k = sp.Symbol(f"k{i}", positive=True) if symbolic else 10.0 ** rng.uniform(2, 5)
        kg = sp.Symbol(f"kg{i}", positive=True) if symbolic else 10.0 ** rng.uniform(2, 5)
        # parent springs are vertical between the two sliders' x positions: keep them
        # vertical by attaching at the block's own x on both ends (parent slides in z only)
        s.add(Spring(f"spring{i}", (name, parent), ((i, 0, z), (i, 0, zp)), stiffness=k))
        if parent != "ground":
            s.add(Spring(f"ground spring{i}", (name, "ground"), ((i, 0, z), (i, 0, 0)),
                         stiffness=kg))
    return s
