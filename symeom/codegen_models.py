"""Regenerate the committed modules of ``codegen/``: one per model, every parameter declared.

Run from the repository root::

    python -m symeom.codegen_models

Each model is derived with all its parameters symbolic (defaults kept), in
the default (consistent) convention, so the generated module takes any
parameter as a keyword.
"""

from __future__ import annotations

import importlib
from pathlib import Path

from .codegen import write_module
from .derivation import derive

MODELS = (
    "smd", "quarter_car", "bounce_pitch", "yaw_plane", "shimmy", "half_car",
    "half_car_wings", "smd_wing", "aircraft", "bicycle",
)


def derive_for_codegen(name: str):
    """Equations of ``symeom.models.<name>`` with every parameter symbolic.

    A model that needs chosen coordinates (the bicycle's lean and steer)
    provides ``<name>_equations(symbolic=...)``, which is used instead.
    """
    module = importlib.import_module(f"symeom.models.{name}")
    special = getattr(module, f"{name}_equations", None)
    if special is not None:
        return special(symbolic="all")
    return derive(getattr(module, name)(symbolic="all"))


def main(root: str | Path = ".") -> list[Path]:
    """Write ``codegen/<name>.py`` for every model; return the paths."""
    out = []
    for name in MODELS:
        eqs = derive_for_codegen(name)
        out.append(write_module(eqs, Path(root) / "codegen" / f"{name}.py", speed=eqs.speed))
        print(out[-1])
    return out


if __name__ == "__main__":  # pragma: no cover
    main()
