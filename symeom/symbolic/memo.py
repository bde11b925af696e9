"""Bounded memos of the exact core: module-level dicts that forget all at a size.

The exact core remembers per expression what it computed (an expression's generic
value, its atoms, a polynomial's factors), because the same entries recur in every
item's field and every rank test.  A long session must not grow them without bound,
so each is cleared when it passes its limit: simple, and the next derivation refills
what it needs.
"""

from __future__ import annotations

from typing import Any

__all__ = ["remember"]


def remember(memo: dict, key: Any, value: Any, limit: int = 50_000) -> Any:
    """Store ``memo[key] = value`` (first clearing ``memo`` when it holds more than
    ``limit`` entries) and return ``value``."""
    if len(memo) > limit:
        memo.clear()
    memo[key] = value
    return value
