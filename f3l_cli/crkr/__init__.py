"""The learning engine: CrKR (exact) and CrKR++ units, their settings, kernels and stored form.

The engine knows nothing of processes, files layouts, YAML or simulators: a caller asks a unit
for a residual (``sample``), runs the rollout, and tells it the cost (``train``).
"""

from f3l_cli.crkr.kernels import GaussianKernel, Kernel, kernel_from_dict, register_kernel
from f3l_cli.crkr.settings import UnitSettings
from f3l_cli.crkr.unit import Baseline, CrKR, CrKRPlusPlus, Expansion, TrainResult

__all__ = [
    "Baseline", "CrKR", "CrKRPlusPlus", "Expansion", "GaussianKernel", "Kernel", "TrainResult",
    "UnitSettings", "kernel_from_dict", "register_kernel",
]
