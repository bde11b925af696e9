"""Input files: one model per module, each a function ``<name>(symbolic=..., **values) -> System``.

Every physical parameter is a keyword with its default value (unit in the
docstring); names listed in ``symbolic`` (or ``symbolic="all"``) become SymPy
symbols of that name.
"""
