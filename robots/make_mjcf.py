"""Write the DARwIn-OP MJCF models (MuJoCo) from the same facts table as the URDFs.

Usage: python robots/make_mjcf.py   (rewrites robots/darwin_op.xml and
robots/darwin_op_rigid_upper.xml; both are committed, the test suite checks they are current).

The bodies, masses, centres of mass, inertia tensors, joint axes and limits, collision
primitives and pads are the URDFs' (`make_urdf.py`), link for link and name for name. What MuJoCo
needs besides, and the URDF cannot say:

- a free joint on the torso and the ground plane; robot geoms collide with the ground only (as
  in PyBullet, which loads URDFs without self-collision); the sole box is drawn but never
  collides (the pads carry the foot, as in the URDF);
- one velocity actuator per servoed joint, force-limited to the MX-28's stall torque: the
  Webots-like servo of `f3l_cli/sim/servo.py` commands its velocity target every 8 ms;
- a touch sensor per pad (a site enclosing the pad reads the normal force of its contacts);
- the MuJoCo-specific settings below, each with its reason (docs/darwin.md, retune table).
"""

from __future__ import annotations

import sys
from xml.sax.saxutils import quoteattr

import numpy as np
import yaml
from make_urdf import FACTS, HERE, UPPER_BODY, pad_layout, upper_body_rotation
from scipy.spatial.transform import Rotation

# Each setting below was varied alone on the committed model, against the walking checks
# (benchmarks/darwin_checks.py --engine mujoco; docs/darwin.md has the table).
# Velocity servo gain (N·m per rad/s): the torque the servo applies per rad/s of velocity error,
# up to the 2.5 N·m limit (integrated implicitly, so stiff is stable). Every walking check passes
# from 10 to 30, but with 0.5° of servo noise (0.035 rad/s of velocity target per control step,
# so kv × 0.035 N·m of torque jitter) the gait falls on flat ground in 10 of 10 50 s walks at 30
# and 9 of 10 at 25, in none at 20, 15 or 10; at 0.75° 20 falls in 10 of 10, 15 in none
# (benchmarks/mujoco_servo_noise.py). 15 keeps that margin and walks flat ground 5.85 m in 100 s
# (30: 6.13 m, PyBullet 6.17 m); 3 walked 2.96 m and fell on −0.02 uphill, 100 fell on three of
# the gentle slopes.
VELOCITY_GAIN = 15.0
# Joint armature (kg·m²): the servo's rotor inertia seen through its 193:1 gear (an assumption:
# 0.01 is a rotor of 2.7e-7 kg·m², small coreless-motor class). Without it the light links
# chattered on their contacts and the robot fell at 1.24 s in every check; 0.005 fell on the
# gentle uphill −0.02 at 71 s; 0.01 and 0.02 passed every check.
ARMATURE = 0.01
# Contact softness: MuJoCo's default (solref 0.02 s, damping ratio 1). Stiffer contacts made the
# gait fragile: 0.004 s fell on three of the gentle slopes within 5 s, 0.01 s on both lateral
# ones at 61 s and 72 s; 0.015 s passed every check.
TOUCH_MARGIN = 0.002  # m a pad's touch site reaches beyond the pad, to enclose its contact points


def _v(values) -> str:
    return " ".join(f"{float(x) + 0.0:.6g}" for x in values)  # + 0.0: no "-0"


def _quat(rotation: Rotation) -> str:
    x, y, z, w = rotation.as_quat()
    return _v((w, x, y, z))


def _geom(prim, *, collide: bool, name: str | None = None) -> str:
    kind = prim[0]
    if kind == "box":
        _, centre, size, rpy = prim
        shape = f'type="box" size="{_v(np.asarray(size) / 2)}"'
    elif kind == "capsule":
        _, centre, radius, length, rpy = prim
        shape = f'type="capsule" size="{radius:.6g} {length / 2:.6g}"'
    else:
        raise ValueError(f"unknown primitive {kind!r}")
    named = f"name={quoteattr(name)} " if name else ""
    off = "" if collide else ' contype="0" conaffinity="0" group="1"'
    return (f'<geom {named}{shape} pos="{_v(centre)}" quat="{_quat(Rotation.from_euler("xyz", rpy))}"'
            f"{off}/>")


def _inertial(mass: float, com, inertia_e6) -> str:
    ixx, iyy, izz, ixy, ixz, iyz = (1e-6 * x for x in inertia_e6)
    return (f'<inertial pos="{_v(com)}" mass="{mass:.7g}" '
            f'fullinertia="{ixx:.6g} {iyy:.6g} {izz:.6g} {ixy:.6g} {ixz:.6g} {iyz:.6g}"/>')


def build(facts: dict, *, rigid_upper: bool) -> str:
    """The MJCF text for the facts table."""
    name = "darwin_op_rigid_upper" if rigid_upper else "darwin_op"
    servo, pads = facts["servo"], facts["pads"]
    children: dict[str, list[str]] = {}
    for joint, row in facts["joints"].items():
        children.setdefault(row[1], []).append(joint)
    welded = {j for j in facts["joints"] if rigid_upper and any(key in j for key in UPPER_BODY)}
    servoed: list[str] = []  # in the tree's order, which is MuJoCo's joint order
    pad_half = np.asarray(pads["size"]) / 2
    site_half = pad_half + TOUCH_MARGIN

    def body(link: str, depth: int, attach: str) -> list[str]:
        ind = "  " * depth
        mass, com, inertia = facts["links"][link]
        foot = link.endswith("_foot")
        if foot:
            mass -= 4 * pads["mass"]
        out = [f"{ind}<body name={quoteattr(link)} {attach}>"]
        if link == "torso":
            out.append(f'{ind}  <freejoint name="root"/>')
        out.append(f"{ind}  {_inertial(mass, com, inertia)}")
        for prim in facts["collisions"].get(link, []):
            out.append(f"{ind}  {_geom(prim, collide=not foot)}")
        for joint in children.get(link, []):
            _, _, child, xyz, axis, lower, upper = facts["joints"][joint]
            if joint in welded:
                out += body(child, depth + 1, f'pos="{_v(xyz)}" quat="{_quat(upper_body_rotation(facts, joint))}"')
            else:
                servoed.append(joint)
                inner = body(child, depth + 1, f'pos="{_v(xyz)}"')
                inner.insert(1, f'{ind}    <joint name={quoteattr(joint)} axis="{_v(axis)}" range="{lower} {upper}"/>')
                out += inner
        if foot:
            for pad, xyz in pad_layout(facts, link[0]):
                out += [f'{ind}  <body name={quoteattr(pad)} pos="{_v(xyz)}">',
                        f'{ind}    <inertial pos="0 0 0" mass="{pads["mass"]:.7g}" diaginertia="1e-09 1e-09 1e-09"/>',
                        f'{ind}    <geom name={quoteattr(pad)} type="box" size="{_v(pad_half)}"/>',
                        f'{ind}    <site name={quoteattr(pad)} type="box" size="{_v(site_half)}"/>',
                        f"{ind}  </body>"]
        out.append(f"{ind}</body>")
        return out

    out = ['<?xml version="1.0"?>',
           "<!-- Generated by robots/make_mjcf.py from robots/darwin_op_facts.yaml; do not edit. -->",
           f'<mujoco model="{name}">',
           '  <compiler angle="radian" autolimits="true"/>',
           '  <option timestep="0.002" integrator="implicitfast"/>',
           "  <default>",
           f'    <joint armature="{ARMATURE:g}"/>',
           # μ = 1 as in PyBullet (sim/model.py FRICTION); MuJoCo takes the larger of two geoms'
           '    <geom contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>',
           "  </default>",
           "  <worldbody>",
           '    <geom name="ground" type="plane" size="0 0 1" contype="0" conaffinity="1"/>',
           *body("torso", 2, 'pos="0 0 0.35"'),
           "  </worldbody>",
           "  <actuator>"]
    for joint in servoed:
        out.append(f'    <velocity name={quoteattr(joint)} joint={quoteattr(joint)} kv="{VELOCITY_GAIN:g}" '
                   f'forcerange="{-servo["effort"]:g} {servo["effort"]:g}"/>')
    out += ["  </actuator>", "  <sensor>"]
    for side in ("l", "r"):
        for pad, _ in pad_layout(facts, side):
            out.append(f"    <touch name={quoteattr(pad)} site={quoteattr(pad)}/>")
    out += ["  </sensor>", "</mujoco>"]
    return "\n".join(out) + "\n"


def outputs() -> dict:
    """Each MJCF path and the text the facts table gives it."""
    facts = yaml.safe_load(FACTS.read_text())
    return {HERE / "darwin_op.xml": build(facts, rigid_upper=False),
            HERE / "darwin_op_rigid_upper.xml": build(facts, rigid_upper=True)}


def main() -> int:
    for path, text in outputs().items():
        path.write_text(text)
        print(path, file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
