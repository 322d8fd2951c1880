"""f3l: structured robot motion learning.

CrKR and CrKR++ units (:mod:`f3l_cli.crkr`), the F3L framework that structures the learning of
many primitives, and a PyBullet DARwIn-OP that learns to walk on slopes.

Quick start::

    from f3l_cli.crkr import CrKRPlusPlus, UnitSettings
    u = CrKRPlusPlus(UnitSettings(numberStateVariables=1, numberMetaParameters=1), seed=0)
    residual = u.sample([0.3]); u.train([0.3], residual, cost=0.5)
"""

import os

# Threaded OpenBLAS makes worker processes several times slower and results irreproducible in
# the 4th digit; this only takes effect if numpy has not been imported yet.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

__version__ = "0.1.0"
