"""PyBullet clients: each simulation connects its own and resets it before every rollout.

PyBullet writes from C to file descriptors 1 and 2, so `contextlib.redirect_stdout` cannot keep
stdout clean for JSON and paths: `quiet()` redirects the descriptors themselves.
"""

from __future__ import annotations

import contextlib
import os
import sys

CONTACT_BREAKING_M = 0.001


@contextlib.contextmanager
def quiet():
    """Send whatever C code prints to fd 1 and 2 to /dev/null for the block's duration."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, devnull):
            os.close(fd)


with quiet():  # the import itself prints its build time to fd 2
    import pybullet

p = pybullet


def connect(gui: bool = False) -> int:
    """A new PyBullet client of its own (DIRECT, or the GUI: one per process)."""
    with quiet():
        return p.connect(p.GUI if gui else p.DIRECT)


def fresh(cid: int | None = None, *, physics_hz: float, solver_iterations: int, gravity, gui: bool = False) -> int:
    """Reset client `cid` (a new one when None or disconnected) to an empty world with the given
    physics settings; returns the client id."""
    if cid is None or not p.isConnected(cid):
        cid = connect(gui)
    p.resetSimulation(physicsClientId=cid)
    # Contacts are kept from 1 mm apart (PyBullet's default is 20 mm): the swing foot clears the
    # ground by only 3-4 mm, so the default made its pads speculative contacts at every step.
    p.setPhysicsEngineParameter(fixedTimeStep=1.0 / physics_hz, numSolverIterations=solver_iterations,
                                numSubSteps=0, deterministicOverlappingPairs=1,
                                contactBreakingThreshold=CONTACT_BREAKING_M, physicsClientId=cid)
    p.setGravity(*map(float, gravity), physicsClientId=cid)
    return cid
