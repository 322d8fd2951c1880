"""The learning engine: CrKR (exact) and CrKR++ units, their settings, kernels and stored form,
and the peers C-REPS and C-CMA-ES behind the same calls (``learners.LEARNERS``).

The engine knows nothing of processes, files layouts, YAML or simulators: a caller asks a unit
for a residual (``sample``), runs the rollout, and tells it the cost (``train``).
"""

from f3l_cli.crkr.ccmaes import CCmaEs, CCmaEsSettings  # noqa: E402  (after unit: they build on it)
from f3l_cli.crkr.creps import CReps, CRepsSettings  # noqa: E402
from f3l_cli.crkr.kernels import GaussianKernel, Kernel, kernel_from_dict, register_kernel
from f3l_cli.crkr.learners import LEARNERS, learner_class, unit_from_state_dict  # noqa: E402
from f3l_cli.crkr.settings import UnitSettings
from f3l_cli.crkr.unit import Baseline, CrKR, CrKRPlusPlus, Expansion, TrainResult

__all__ = [
    "Baseline", "CCmaEs", "CCmaEsSettings", "CReps", "CRepsSettings", "CrKR", "CrKRPlusPlus", "Expansion",
    "GaussianKernel", "Kernel", "LEARNERS", "TrainResult", "UnitSettings", "kernel_from_dict", "learner_class",
    "register_kernel", "unit_from_state_dict",
]
