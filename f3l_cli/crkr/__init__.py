"""The learning engine: CrKR (exact) and CrKR++ units, their settings, kernels and stored form,
and the peers C-REPS and C-CMA-ES behind the same calls (``learners.LEARNERS``).

Modules, each one job: ``base`` (the interface a learner implements, :class:`Unit`),
``expansions`` (primitives as data and their one stored form), ``factor`` (the packed Cholesky
factor), ``rounds`` (a round's regression systems), ``unit`` (CrKR++ and exact CrKR),
``settings``, ``kernels``, ``standardization``, ``features`` and ``linear_gaussian`` (the peers'
policy), ``creps``, ``ccmaes``, ``learners`` (the learners by name).

The engine knows nothing of processes, files layouts, YAML or simulators: a caller asks a unit
for a residual (``sample``), runs the rollout, and tells it the cost (``train``).
"""

from f3l_cli.crkr.base import TrainResult, Unit
from f3l_cli.crkr.ccmaes import CCmaEs, CCmaEsSettings
from f3l_cli.crkr.creps import CReps, CRepsSettings
from f3l_cli.crkr.expansions import Baseline, Expansion
from f3l_cli.crkr.kernels import GaussianKernel, Kernel, kernel_from_dict, register_kernel
from f3l_cli.crkr.learners import LEARNERS, learner_class, unit_from_state_dict
from f3l_cli.crkr.settings import UnitSettings
from f3l_cli.crkr.unit import CrKR, CrKRPlusPlus

__all__ = [
    "Baseline", "CCmaEs", "CCmaEsSettings", "CReps", "CRepsSettings", "CrKR", "CrKRPlusPlus", "Expansion",
    "GaussianKernel", "Kernel", "LEARNERS", "TrainResult", "Unit", "UnitSettings", "kernel_from_dict", "learner_class",
    "register_kernel", "unit_from_state_dict",
]
