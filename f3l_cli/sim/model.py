"""The robot's model files and the model facts that both engines place and sense the robot by.

`robots/make_urdf.py` writes the URDFs (PyBullet) and `robots/make_mjcf.py` the MJCF files
(MuJoCo), all from `robots/darwin_op_facts.yaml`, with the same link names.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

# The data package f3l_cli.robots: the top-level robots/ folder of a checkout, or the wheel's copy.
# An installed package is a folder of files, and the engines load a model by its path.
ROBOTS_DIR = Path(str(resources.files("f3l_cli.robots")))
URDF_FULL = ROBOTS_DIR / "darwin_op.urdf"
URDF_RIGID_UPPER = ROBOTS_DIR / "darwin_op_rigid_upper.urdf"
MJCF_FULL = ROBOTS_DIR / "darwin_op.xml"
MJCF_RIGID_UPPER = ROBOTS_DIR / "darwin_op_rigid_upper.xml"

FRICTION = 1.0  # sliding friction of the ground and of every robot link
PAD_ORDER = [[[f"{leg}_pad_{fore}_{side}" for fore in ("front", "back")]
              for side in ("left", "right")] for leg in ("l", "r")]  # [leg][side][fore]
GROUND_CLEARANCE = 0.0005  # m left between the lowest pad and the ground when placing
PAD_HALF_HEIGHT = 0.001  # m, half the pads' thickness (robots/darwin_op_facts.yaml)
