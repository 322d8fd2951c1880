"""The learners a unit can be, by name: what ``learner:`` in a structure and ``--learner`` choose.

``crkr++`` (the default) and ``crkr`` take :class:`~f3l_cli.crkr.UnitSettings`; the peers
``creps`` and ``ccmaes`` take their own settings. All answer the same ask/tell calls and
save to the same kind of file, so a saved unit is rebuilt by :func:`unit_from_state_dict`
whatever it is.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import BaseModel

from f3l_cli.crkr.base import Unit
from f3l_cli.crkr.ccmaes import CCmaEs, CCmaEsSettings
from f3l_cli.crkr.creps import CReps, CRepsSettings
from f3l_cli.crkr.settings import UnitSettings
from f3l_cli.crkr.unit import CrKR, CrKRPlusPlus
from f3l_cli.errors import InputError, SettingsError

DEFAULT_LEARNER = "crkr++"
Learner = type[Unit]
LEARNERS: dict[str, Learner] = {"crkr++": CrKRPlusPlus, "crkr": CrKR, "creps": CReps, "ccmaes": CCmaEs}
SETTINGS: dict[str, type[BaseModel]] = {"crkr++": UnitSettings, "crkr": UnitSettings, "creps": CRepsSettings,
                             "ccmaes": CCmaEsSettings}
PEERS = ("creps", "ccmaes")


def learner_class(name: str) -> type:
    if name not in LEARNERS:
        raise SettingsError(f"unknown learner {name!r}; choose one of {', '.join(LEARNERS)}")
    return LEARNERS[name]


def unit_from_state_dict(arrays: dict[str, np.ndarray], meta: dict[str, Any]):
    """Rebuild a saved unit of any learner (its kind is in the meta)."""
    kind = meta.get("kind")
    if kind not in LEARNERS:
        raise InputError(f"unit state of unknown kind {kind!r}")
    return LEARNERS[kind].from_state_dict(arrays, meta)
