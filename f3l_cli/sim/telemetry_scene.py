"""What Foxglove's 3D panel draws of a walk: the robot's links from its URDF's visuals, the ground
with its grid, and the ground's tilt under the level frame.

Frames: ``level`` (gravity straight down) → ``world`` (the ground) → ``torso`` → every other
link in its parent. The simulation keeps the ground flat and tilts gravity instead;
:func:`level_rotation` turns that back into a tilted ground, so in the 3D panel (display frame
``level``) the robot walks up or across a visibly sloped plane. The recorder (`telemetry`) writes
these entities and frames.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from f3l_cli.sim.telemetry_schemas import color, quaternion, vector3
from f3l_cli.sim.terrain import gravity

ROOT, GROUND = "level", "world"
_COLORS = {"torso": color(0.25, 0.27, 0.32), "pad": color(0.1, 0.1, 0.1), "foot": color(0.35, 0.35, 0.38)}
_LIMB = color(0.72, 0.74, 0.78)
_IDENTITY = quaternion([0.0, 0.0, 0.0, 1.0])


def urdf_rotation(rpy: Sequence[float]) -> Rotation:
    """URDF's fixed-axis roll, pitch, yaw: Rz(yaw) Ry(pitch) Rx(roll), scipy's extrinsic "xyz"."""
    return Rotation.from_euler("xyz", rpy)


def level_rotation(s_frontal: float, s_lateral: float) -> Rotation:
    """The ground frame's orientation in the level frame: the shortest rotation that takes the
    simulation's tilted gravity (in the flat ground's frame) to straight down, a turn by the angle
    between them about the horizontal axis g × down. (Rotation.align_vectors says the same in ten
    times the time, and this runs every control step.)"""
    gx, gy, gz = gravity(s_frontal, s_lateral)
    across = math.hypot(gx, gy)
    if across == 0.0:
        return Rotation.identity()
    turn = math.atan2(across, -gz) / across
    return Rotation.from_rotvec([-gy * turn, gx * turn, 0.0])


def _numbers(element: ET.Element | None, key: str, default: str | None = None) -> list[float]:
    """An attribute's numbers ("0 0.1 0"); the default where the element or the attribute is absent."""
    text = element.get(key, default) if element is not None else default
    if text is None:
        raise ValueError(f"a URDF visual lacks its {key}")
    return [float(v) for v in text.split()]


def model_entities(urdf: Path) -> list[dict]:
    """One SceneEntity per link with visuals, locked to the link's frame (its URDF frame); a
    capsule is drawn as a cylinder and a sphere at each end."""
    out = []
    for link in ET.parse(urdf).getroot().iter("link"):
        name = link.get("name", "")
        link_color = next((c for key, c in _COLORS.items() if key in name), _LIMB)
        cubes: list[dict] = []
        spheres: list[dict] = []
        cylinders: list[dict] = []
        for visual in link.iter("visual"):
            origin = visual.find("origin")
            xyz = np.array(_numbers(origin, "xyz", "0 0 0"))
            rotation = urdf_rotation(_numbers(origin, "rpy", "0 0 0"))
            orientation = quaternion(rotation.as_quat())
            pose = {"position": vector3(xyz), "orientation": orientation}
            for shape in visual.iterfind("geometry/*"):
                if shape.tag == "box":
                    cubes.append({"pose": pose, "size": vector3(_numbers(shape, "size")), "color": link_color})
                elif shape.tag in ("capsule", "cylinder"):
                    (r,), (length,) = _numbers(shape, "radius"), _numbers(shape, "length")
                    cylinders.append({"pose": pose, "size": vector3([2 * r, 2 * r, length]), "bottom_scale": 1.0,
                                      "top_scale": 1.0, "color": link_color})
                    if shape.tag == "capsule":  # the caps: spheres at ±length/2 along the visual's z axis
                        half = rotation.apply([0.0, 0.0, length / 2])
                        for sign in (1, -1):
                            spheres.append({"pose": {"position": vector3(xyz + sign * half), "orientation": orientation},
                                            "size": vector3([2 * r] * 3), "color": link_color})
                elif shape.tag == "sphere":
                    (r,) = _numbers(shape, "radius")
                    spheres.append({"pose": pose, "size": vector3([2 * r] * 3), "color": link_color})
        if cubes or spheres or cylinders:
            out.append(_entity(name, f"link/{name}", cubes=cubes, spheres=spheres, cylinders=cylinders))
    return out


def ground_entities(half: float = 10.0, spacing: float = 0.5) -> list[dict]:
    """The ground plane (its top at z = 0) and a grid on it, in the ground's frame."""
    plane = {"pose": {"position": vector3([0, 0, -0.002]), "orientation": _IDENTITY},
             "size": vector3([2 * half, 2 * half, 0.004]), "color": color(0.55, 0.6, 0.5, 0.85)}
    points = []
    for k in np.arange(-half, half + 1e-9, spacing):
        points += [vector3([k, -half, 0.001]), vector3([k, half, 0.001]), vector3([-half, k, 0.001]),
                   vector3([half, k, 0.001])]
    grid = {"type": 2, "pose": {"position": vector3([0, 0, 0]), "orientation": _IDENTITY},
            "thickness": 0.004, "scale_invariant": False, "points": points, "color": color(0.2, 0.22, 0.2, 1.0),
            "colors": [], "indices": []}
    return [_entity(GROUND, "ground", cubes=[plane], lines=[grid])]


def _entity(frame: str, entity_id: str, **primitives: list[dict]) -> dict:
    return {"frame_id": frame, "id": entity_id, "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": True,
            "metadata": [], **{k: primitives.get(k, []) for k in ("arrows", "cubes", "spheres", "cylinders", "lines",
                                                                  "triangles", "texts", "models")}}
