"""Meijaard, Papadopoulos, Ruina, Schwab (2007), Proc. R. Soc. A 463, 1955-1982.

Table 2 of the benchmark paper: the roots of the Whipple bicycle at its Table 1
parameters and v = 5 m/s, in the lean/steer model (the heading and the lateral
position, ignorable, are not in it): weave (a pair), capsize, castor [1/s].
"""

from __future__ import annotations

import numpy as np

#: weave pair, capsize, castor at v = 5 m/s [1/s]
ROOTS_V5 = np.array([-0.775341882195811 + 4.46486771378819j,
                     -0.775341882195811 - 4.46486771378819j,
                     -0.322866429004106, -14.0783896927981])
