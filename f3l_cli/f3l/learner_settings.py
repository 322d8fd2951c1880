"""Which learner trains a unit, and a peer's settings, from a structure's setting blocks.

``learner:`` (``crkr++`` by default, ``crkr``, ``creps``, ``ccmaes``) and the peers' blocks
(``creps: {...}``, ``ccmaes: {...}``) sit where the other settings do: ``defaults``, a step's
``settings``, ``units.NAME``; the last level that says wins, and blocks merge key by key. Every
block present is validated whatever learner runs, so switching learners is one key (``--set
defaults.learner=creps``); a peer ignores the CrKR settings, which stay validated too. The
dimensions and the features' state box come from the primitive and the step's ranges.
"""

from __future__ import annotations

from f3l_cli.crkr.learners import DEFAULT_LEARNER, LEARNERS, PEERS, SETTINGS
from f3l_cli.crkr.linear_gaussian import PeerSettings
from f3l_cli.crkr.settings import UNKNOWN_SETTING
from f3l_cli.errors import SettingsError
from f3l_cli.f3l.schema import LEARNER_KEY

FRAMEWORK_MSG = "set by the framework (from the primitive's mapping and the step's ranges); remove it"


def unit_learner(levels: list[tuple[tuple, dict]], ranges: list[tuple[float, float]], n_parameters: int,
                 step_path: tuple) -> tuple[str, PeerSettings | None, list[tuple[tuple, str]]]:
    """(learner, the peer's settings or None for CrKR's, problems as (key path, message))."""
    problems: list[tuple[tuple, str]] = []
    learner = DEFAULT_LEARNER
    for path, block in levels:
        if LEARNER_KEY in block:
            learner = block[LEARNER_KEY]
            if not isinstance(learner, str) or learner not in LEARNERS:
                problems.append((path + (LEARNER_KEY,), f"unknown learner {learner!r}; choose one of "
                                 f"{', '.join(LEARNERS)}"))
    box = {"numberStateVariables": len(ranges), "numberMetaParameters": n_parameters,
           "minStateValues": [lo for lo, _ in ranges], "maxStateValues": [hi for _, hi in ranges]}
    chosen = None
    for peer in PEERS:
        values, places, block_path = {}, {}, step_path
        for path, block in levels:
            sub = block.get(peer)
            if sub is None:
                continue
            block_path = path + (peer,)
            if not isinstance(sub, dict):
                problems.append((block_path, f"a mapping of {peer} settings, got {sub!r}"))
                continue
            for key, value in sub.items():
                if key in box:
                    problems.append((block_path + (key,), FRAMEWORK_MSG))
                else:
                    values[key], places[key] = value, block_path + (key,)
        try:
            settings = SETTINGS[peer](**values, **box)
        except SettingsError as exc:
            for key, message in exc.problems:
                if key in places:
                    if message == UNKNOWN_SETTING:
                        known = [f.alias or n for n, f in SETTINGS[peer].model_fields.items() if (f.alias or n) not in box]
                        message = f"unknown {peer} setting; they are: {', '.join(known)}"
                    problems.append((places[key], message))
                else:
                    problems.append((block_path, f"{key}: {message}" if key else message))
            continue
        if peer == learner:
            chosen = settings
    return learner, chosen, problems
