"""EoM.jl's sample suite: the models of ``BPMinaker/EoM_samples`` (folder ``models/``)
that have no counterpart in :mod:`symeom.models` or :mod:`symeom.models.eom_examples`.

B. Minaker's Julia EoM ships a second set of input files besides eom_pkg's
examples.  Each module here builds one of them item for item (same item names,
locations, axes and parameter defaults unless its docstring says otherwise and
why) as ``name(symbolic=(), **values) -> System``; ``ARGUMENT`` names the
keyword the sample sweeps, or is ``None``.  Structural counts (the number of
links of a chain, of rows of a pyramid) are keyword-only integers, not
parameters: they change the items, not a coefficient.

Which sample has which counterpart, and which are left out and why:
``docs/guide/eom-samples.md``.
"""

#: The samples, as named in EoM_samples without the ``input_ex_`` / ``input_`` prefix.
SAMPLES = (
    "pendulum_1dof", "pendulum_spring", "pendulum_2dof", "double_pendulum",
    "cross_axis_double_pendulum", "top", "ziegler", "n_dof", "beam", "hanging_chain",
    "bricard", "drag_race", "b_train", "bendy_bus", "full_car_ride",
    "quarter_car_a_arm_pushrod", "full_car_a_arm_pushrod", "full_car_a_arm",
    "full_car_a_arm_diff", "full_car_steering", "pyramid", "five_bar_pendulum", "planar_loops",
    "yaw_plane_flex_steer", "yaw_plane_roll_steer", "yaw_plane_flex_roll_steer", "roll_centre",
    "quarter_car_planar_a_arm",
    "gsxr",
)
