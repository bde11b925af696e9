"""Declared item fields: each field says once how its value is converted and checked.

An item class is a frozen dataclass deriving from :class:`~symeom.items.api.Item`;
its fields are declared with :func:`argument` (the name, the bodies, the
locations and what defines the item: positional) and :func:`option` (everything
with a default: keyword-only).  ``Item.__post_init__`` runs every converter in
declaration order with ``(value, item name, field name)``, so a bad value is
refused at construction by a :class:`~symeom.errors.ModelError` subclass that
names the item and the field.

The converters below cover the built-in items; any callable
``convert(value, item, field) -> value`` will do.

Examples
--------
>>> from dataclasses import dataclass
>>> from symeom.items.api import Item
>>> @dataclass(frozen=True)
... class Ballast(Item):
...     name: str = argument(text)
...     body: str = argument(body_ref)
...     mass: object = option(nonnegative_scalar, default=0)
...     def contributions(self, ctx):
...         return []
>>> Ballast("lead", "chassis", mass=3).mass
3
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from ..errors import ModelError
from ._base import body_name, check_count, flag, pair, scalar, vector3
from .api import requirement_text

__all__ = [
    "NONNEGATIVE", "POSITIVE", "Requirement", "argument", "body_pair", "body_ref", "count",
    "flag", "location_pair", "nonnegative_scalar", "option", "optional", "scalar",
    "scalar_pair", "text", "vector3",
]

#: ``convert(value, item name, field name) -> converted value``.
Converter = Callable[[Any, str, str], Any]


@dataclass(frozen=True)
class Requirement:
    """The range a numeric field must lie in, for every value its symbols may take.

    A number is checked by the field's converter at construction; a value
    holding symbols is carried as a :class:`~symeom.items.api.Condition` through
    :class:`~symeom.symbolic.equations.Equations` into compiled models and
    generated modules, which refuse parameter values that violate it (naming
    the item, the field and the value), with the same ``error`` class.

    Attributes
    ----------
    lower, upper : float or None
        Bounds (None: unbounded).
    lower_strict, upper_strict : bool
        Whether the bound itself is excluded.
    error : str
        Name of the :mod:`symeom.errors` class raised (``"MaterialError"`` ...).
    """

    lower: float | None = None
    lower_strict: bool = False
    upper: float | None = None
    upper_strict: bool = False
    error: str = "ModelError"

    def with_error(self, error: str) -> Requirement:
        """The same range, refused with another error class."""
        return dataclasses.replace(self, error=error)

    @property
    def bounds(self) -> tuple[float | None, bool, float | None, bool]:
        """``(lower, lower_strict, upper, upper_strict)``."""
        return (self.lower, self.lower_strict, self.upper, self.upper_strict)

    def text(self) -> str:
        """``"must be positive"``, ``"must not be negative"``, ``"must lie in (-1, 0.5]"``."""
        return requirement_text(self.bounds)


#: A value above zero (a thickness, a modulus, a length).
POSITIVE = Requirement(lower=0.0, lower_strict=True)
#: A value not below zero (a mass, a moment of inertia, a density).
NONNEGATIVE = Requirement(lower=0.0)


def argument(convert: Converter | None = None, *, default: Any = dataclasses.MISSING,
             requires: Requirement | None = None) -> Any:
    """A positional field (without default, unless given), converted by ``convert``.

    ``requires``: the range its value must lie in; a number is checked by
    ``convert`` (or the item's ``check``), a symbolic value at evaluation (see
    :class:`Requirement`).  For a 3-vector field it holds for each component.
    """
    return dataclasses.field(default=default, metadata={"convert": convert,
                                                        "requires": requires})


def option(convert: Converter | None = None, *, default: Any,
           requires: Requirement | None = None) -> Any:
    """A keyword-only field with a default, converted by ``convert`` (the default too);
    ``requires`` as for :func:`argument`."""
    return dataclasses.field(default=default, kw_only=True,
                             metadata={"convert": convert, "requires": requires})


def optional(convert: Converter) -> Converter:
    """``None`` stays ``None``; anything else goes through ``convert``."""
    def conv(value: Any, item: str, field: str) -> Any:
        return None if value is None else convert(value, item, field)
    return conv


def text(value: Any, item: str, field: str) -> str:
    """A string (names, units)."""
    return str(value)


def body_ref(value: Any, item: str, field: str) -> str:
    """A body, given as its name or as the Body."""
    return body_name(value)


def body_pair(value: Any, item: str, field: str) -> tuple[str, str]:
    """Exactly two bodies, by name or as Bodies (body 1 minus body 2 is the sense)."""
    first, second = pair(value, item, field)
    return body_name(first), body_name(second)


def location_pair(value: Any, item: str, field: str) -> tuple[sp.Matrix, sp.Matrix]:
    """Exactly two 3-vectors [m]: the attachment points on body 1 and on body 2."""
    return tuple(vector3(p, item, field) for p in pair(value, item, field))


def scalar_pair(value: Any, item: str, field: str) -> tuple[sp.Expr, sp.Expr]:
    """Exactly two scalars (translation, rotation), named ``field[0]``, ``field[1]``."""
    return tuple(scalar(v, item, f"{field}[{i}]") for i, v in enumerate(pair(value, item, field)))


def count(value: Any, item: str, field: str) -> int:
    """A number of constrained directions: an integer 0..3."""
    return check_count(item, field, value)


def nonnegative_scalar(value: Any, item: str, field: str) -> sp.Expr:
    """A scalar that is not negative (by value, or by its symbols' assumptions)."""
    from ._base import nonnegative

    out = scalar(value, item, field)
    nonnegative(out, item, field, ModelError)
    return out
