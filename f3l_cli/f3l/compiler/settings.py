"""Pass 3 of the compiler, settings: a learning step's and each of its units' settings built from
the levels that set them (``defaults``, the step's ``settings``, ``units.NAME``; the last that
says wins), with every problem placed at the level that set the key; the unit's learner; the
step's test grid and search checked against its ranges. The plan pass calls it step by step, so
that problems stay in the file's order."""

from __future__ import annotations

from typing import Literal

from pydantic import ValidationError

from f3l_cli.crkr import UnitSettings
from f3l_cli.crkr.linear_gaussian import PeerSettings
from f3l_cli.crkr.settings import UNKNOWN_SETTING
from f3l_cli.errors import SettingsError
from f3l_cli.f3l.compiler.problems import Problems, pydantic_message
from f3l_cli.f3l.grid import MAX_GRID_CELLS
from f3l_cli.f3l.learner_settings import unit_learner
from f3l_cli.f3l.plan import Signature
from f3l_cli.f3l.schema import FRAMEWORK_UNIT_KEYS, LEARNER_KEYS, STEP_SETTING_KEYS, StepSettings, StructureSpec


class StepSettingsPass:
    """The settings of one structure's learning steps and units."""

    def __init__(self, spec: StructureSpec, problems: Problems):
        self.spec, self.p = spec, problems

    def place(self, key: str, sid: str, unit: str | None = None) -> tuple:
        """The key path of the level that set ``key`` for step ``sid`` (and its unit)."""
        st = self.spec.steps[sid]
        if unit is not None and key in st.units.get(unit, {}):
            return ("steps", sid, "units", unit, key)
        if key in st.settings:
            return ("steps", sid, "settings", key)
        return ("defaults", key)

    def step_settings(self, merged: dict, sid: str, ranges, learned: list[str]) -> StepSettings | None:
        """The step's own settings (None: refused), its test grid and search checked against
        its ranges and the parameters it learns (`learned`)."""
        values = {k: v for k, v in merged.items() if k in STEP_SETTING_KEYS}
        try:
            settings = StepSettings.model_validate(values)
        except ValidationError as exc:
            for err in exc.errors():
                inner = ".".join(map(str, err["loc"][1:]))  # a key inside a nested setting (search)
                self.p.add(self.place(str(err["loc"][0]), sid), f"{inner}: {pydantic_message(err)}" if inner
                           else pydantic_message(err))
            return None
        self._check_test_grid(settings.testStates, ranges, sid)
        search = settings.search
        if search is not None and ranges:
            points = search.points(ranges)
            if search.rollouts <= search.rounds * points:
                self.p.add(self.place("search", sid), (
                    f"rollouts: {search.rollouts} walks only the incumbents of the {points} search points; "
                    f"give more than {points}, or fewer states") if search.rounds == 1 else (
                    f"rollouts: {search.rollouts} in {search.rounds} rounds leaves a round without a move at "
                    f"each of the {points} search points; give more than {search.rounds * points}, or fewer "
                    "states or rounds"))
        for key in ("focus", "restart"):  # both act on the rounds after the first
            if search is not None and getattr(search, key) and search.rounds == 1:
                self.p.add(self.place("search", sid), f"{key}: {getattr(search, key):g} acts on the rounds after "
                           f"the first, and this search has one round; give rounds: 2 or more, or leave {key} out")
        if search is not None and isinstance(search.spread, dict):
            missing, unknown = [p for p in learned if p not in search.spread], sorted(set(search.spread) - set(learned))
            if missing or unknown:
                self.p.add(self.place("search", sid), "spread: name a half-width for each parameter the step "
                           f"learns, {', '.join(learned)}" + (f"; missing {', '.join(missing)}" if missing else "")
                           + (f"; not learned here: {', '.join(unknown)}" if unknown else ""))
        return settings

    def unit_settings(self, merged: dict, sig: Signature, sid: str, name: str) -> UnitSettings | None:
        """A CrKR unit's settings (None: refused); the dimensions come from its signature."""
        values = {}
        for k, v in merged.items():
            if k in STEP_SETTING_KEYS or k in LEARNER_KEYS:
                continue
            if k in FRAMEWORK_UNIT_KEYS:
                self.p.add(self.place(k, sid, name), "set by the framework (from the primitive's "
                           "mapping and the step's ranges); remove it")
                continue
            values[k] = v
        values["numberStateVariables"] = len(sig.states)
        values["numberMetaParameters"] = len(sig.parameters)
        try:
            return UnitSettings.typed(**values)
        except SettingsError as exc:
            for key, msg in exc.problems:
                if key is not None and key in values:
                    if msg == UNKNOWN_SETTING:
                        msg = ("unknown setting; unit settings use the thesis' names (lambda, "
                               "varianceMultiplier, kernelStdDev, ...) and step keys are "
                               f"{', '.join(sorted(STEP_SETTING_KEYS))}")
                    self.p.add(self.place(key, sid, name), msg)
                else:
                    self.p.add(("steps", sid, "settings"), f"{key}: {msg}" if key else msg)
            return None

    def learner(self, sid: str, name: str, sig: Signature,
                ranges) -> tuple[str, PeerSettings | None | Literal[False]]:
        """The unit's learner and a peer's settings (None: it takes UnitSettings; False: refused)."""
        st = self.spec.steps[sid]
        levels = [(("defaults",), self.spec.defaults), (("steps", sid, "settings"), st.settings),
                  (("steps", sid, "units", name), st.units.get(name, {}))]
        learner, peer, problems = unit_learner(levels, [ranges[i] for i in sig.states], len(sig.parameters),
                                               ("steps", sid))
        for path, message in problems:
            self.p.add(path, message)
        return learner, (False if problems else peer)

    def _check_test_grid(self, points: int, ranges, sid: str) -> None:
        """The step's test grid has testStates points per free state: bounded as an evaluation's grid."""
        free = sum(lo != hi for lo, hi in ranges)
        if points ** free > MAX_GRID_CELLS:
            most = int(MAX_GRID_CELLS ** (1 / free))
            while (most + 1) ** free <= MAX_GRID_CELLS:  # the float root may fall short by one
                most += 1
            self.p.add(self.place("testStates", sid), f"{points} points on each of step {sid}'s {free} free "
                       f"states make a test grid of {points ** free} points, more than an evaluation's grid "
                       f"may have ({MAX_GRID_CELLS}): give testStates at most {most}")

