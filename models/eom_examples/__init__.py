"""EoM's own example suite: the 37 input files of eom_pkg, one module each.

B. Minaker's Octave EoM (``BPMinaker/eom_pkg``, folder
``inst/data/input/examples/``, commit 4f19e5c) ships these examples; each
module here builds its input file item for item (same item names, locations,
axes and parameter defaults) as ``name(symbolic=(), **values) -> System``.
``ARGUMENT`` names the keyword that carries the example's scalar argument (the
first argument of the eom_pkg input function), or is ``None``.

Conventions of eom_pkg that the ports translate (see ``_eom.py``): a beam's
``stiffness`` is EI/L there (EI here), ``thin_rod`` bodies, and duplicated item
names (symeom needs unique names: a second item of a name gets a suffix).
Derive with ``convention="eom"`` to reproduce eom_pkg's roots.
"""

#: The examples, as named in eom_pkg without the ``input_ex_`` / ``input_`` prefix.
EXAMPLES = (
    "smd", "quarter_car", "bounce_pitch", "half_car", "yaw_plane", "truck_trailer",
    "ellis_benchmark", "a_arm_pushrod", "full_car", "bicycle_rider", "genta_bike",
    "bmd_bike_trailer", "shimmy", "disk", "rotor", "ex_1", "ex_2", "ex_3", "ex_5", "ex_6",
    "ex_7", "ex_8", "ex_9", "ex_9b", "ex_10", "ex_14", "ex_15", "ex_16", "ex_20", "ex_25",
    "four_bar", "freqdamp", "wing", "mac_strut", "eight_dof_flex_frame", "cook", "cook_2",
)
