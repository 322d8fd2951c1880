"""The YAML language of learning structures, as frozen pydantic models.

These models check form only (keys, types, signs); :mod:`f3l_cli.f3l.compiler` checks meaning
(names, the DAG, ranges against the task). Unit settings keep the thesis' camelCase names and
are validated by the engine's :class:`~f3l_cli.crkr.UnitSettings`; the step keys below are the
framework's own and share the ``defaults``/``settings`` blocks with them.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, field_validator, model_validator
from pydantic_core import PydanticCustomError

from f3l_cli.crkr.learners import PEERS

#: the longest rolloutTimeout, in seconds (a day): the executor waits on deadlines computed from
#: it, which a value such as 1e300 overflows
MAX_ROLLOUT_TIMEOUT = 86_400.0


def _as_name(value: Any) -> Any:
    """Step ids may be written 1 or "1"; both name the same step."""
    return str(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else value


Name = Annotated[str, BeforeValidator(_as_name), Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.\-]*$")]


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True, strict=True)


class SearchSettings(_Model):
    """A global search before CrKR++ refines (`f3l.search`): the thesis' learning with hints, automated."""

    rollouts: int = Field(ge=2, le=100_000, description="Candidates walked once each at the search points "
                          "(the first one at each point is the step's current mix itself).")
    states: int = Field(5, ge=1, le=50, description="Search points per free state variable (a grid over the "
                        "step's ranges, as the test grid).")
    spread: float | dict[str, float] = Field(10.0, description="Half-width of the uniform draw around the "
                                             "current mix, for every parameter of the learned primitives, or "
                                             "one per parameter name (the parameters' units).")
    finalists: int = Field(3, ge=1, description="The best moves of each point that are walked again, "
                           "beside the point's incumbent.")
    recheck: int = Field(2, ge=0, description="Extra walks of the incumbent and of each finalist; the lowest "
                         "mean cost among them wins.")
    margin: float = Field(0.0, ge=0, lt=1, description="A move replaces the incumbent at a point only if its "
                          "mean cost is below (1 - margin) times the incumbent's (0: any lower mean).")
    rounds: int = Field(1, ge=1, le=20, description="Rounds the first walks come in; each later round "
                        "draws around each point's best first walk so far.")
    narrowing: float = Field(0.5, gt=0, le=1, allow_inf_nan=False, description="Each round's spread "
                             "relative to the round before it.")
    restart: float = Field(0.0, ge=0, lt=1, allow_inf_nan=False, description="A point whose round did "
                           "not lower its best first walk by this fraction draws its next round around the "
                           "incumbent at the full spread again; 0: never.")
    focus: float = Field(0.0, ge=0, lt=1, allow_inf_nan=False, description="The fraction of a later "
                         "round's moves shared out in proportion to each point's best first walk's cost "
                         "so far (the rest evenly); 0: every point the same.")
    recheckWithin: float = Field(0.0, ge=0, allow_inf_nan=False, description="Each recheck walks at a state "
                                 "drawn uniformly within ± this of its point, per state variable, inside the "
                                 "step's ranges (a point's incumbent and finalists at the same states): a "
                                 "winner must walk around its point, not at it alone; 0: at the point.")
    hintCost: float | None = Field(None, gt=0, allow_inf_nan=False, description="The cost each winner is "
                                   "trained with as a hint (default: its mean measured cost). Lower is "
                                   "trusted more: a hint moves the mean by about 1 / (1 + lambda · cost).")
    checkBetween: int = Field(0, ge=0, le=20, description="Walks of the hinted mix, the current mix and "
                              "each corner's winning move, at the centre of every cell of search points "
                              "beside a winning move, once the winners are known; where another than the "
                              "hinted mix walks best, it becomes a hint there too (0: no check).")

    @model_validator(mode="after")
    def _consistent(self):
        if self.recheckWithin and not self.recheck:
            raise PydanticCustomError(
                "recheck_within_without_rechecks", "recheckWithin {within} places rechecks around their "
                "points, but recheck is 0; set recheck to 1 or more, or drop recheckWithin",
                {"within": f"{self.recheckWithin:g}"})
        if self.checkBetween and self.states < 2:
            raise PydanticCustomError(
                "check_between_one_point", "checkBetween {k} walks between search points, but states is 1; "
                "set states to 2 or more, or drop checkBetween", {"k": self.checkBetween})
        return self

    def points(self, ranges) -> int:
        """Search points over a step's ranges ((low, high) per state; a pinned state has one)."""
        return self.states ** sum(lo != hi for lo, hi in ranges)

    def rechecks(self, points: int) -> int:
        """The most rechecks the search walks at so many points: each point's incumbent and
        finalists, ``recheck`` times each."""
        return points * (self.finalists + 1) * self.recheck

    def checks(self, ranges) -> int:
        """The most walks ``checkBetween`` adds over a step's ranges: at every cell's centre the
        hinted and the current mix and each corner's winner, ``checkBetween`` times each."""
        free = sum(lo != hi for lo, hi in ranges)
        return (2 + 2 ** free) * self.checkBetween * (self.states - 1) ** free

    def most_walks(self, ranges) -> int:
        """The most rollouts the search takes over a step's ranges: its first walks, every
        recheck and every check between its points."""
        return self.rollouts + self.rechecks(self.points(ranges)) + self.checks(ranges)

    def round_of(self, candidate: int) -> int:
        """The round of the first walks a candidate belongs to (0 with one round)."""
        return min(candidate * self.rounds // self.rollouts, self.rounds - 1)

    def round_start(self, r: int) -> int:
        """The first candidate of round r (`rollouts` for the round after the last)."""
        return -(-r * self.rollouts // self.rounds)

    @field_validator("spread")
    @classmethod
    def _positive_spreads(cls, v):
        widths = v.values() if isinstance(v, dict) else [v]
        if not widths or not all(math.isfinite(w) and w > 0 for w in widths):
            raise ValueError(f"a half-width is a finite number > 0, or a mapping of parameter names to such "
                             f"numbers; got {v!r}")
        return v


class ConfirmSettings(_Model):
    """The step's end against the mix its sampling started from (`f3l.confirm`): samples of noisy
    walks can move a gait the search found the wrong way, and the step keeps whichever walks better."""

    states: int = Field(9, ge=1, le=400, description="Training states drawn uniformly in the step's ranges "
                        "(their own generator) where both mixes walk.")
    repeats: int = Field(3, ge=1, le=20, description="Noisy walks of each mix at each state, the two mixes "
                         "with the same task generators; the lower mean cost wins (the end on a tie).")

    @property
    def walks(self) -> int:
        """The rollouts the confirmation takes: both mixes at every state, ``repeats`` times."""
        return 2 * self.states * self.repeats


class StepSettings(_Model):
    """How a step runs (not how its units learn)."""

    samplesToStop: int = Field(1000, ge=1, description="The step ends once every learning unit has "
                               "this many new samples (accepted rollouts).")
    maxRollouts: int | None = Field(None, ge=1, description="Hard stop in rollouts, accepted or not, search "
                                    "and confirmation included (default 10 × samplesToStop × sampleRepeats plus the "
                                    "search's and the confirmation's rollouts), so a "
                                    "step that rejects everything ends.")
    batchSize: int = Field(1, ge=1, description="Rollouts drawn from one policy and evaluated in "
                           "parallel before training in order; 1 is the thesis.")
    checkpointEvery: int = Field(100, ge=1, description="Rollouts between checkpoints (at batch boundaries).")
    testEvery: int = Field(100, ge=0, description="Rollouts between learning-curve points: the mix's "
                           "deterministic cost on a fixed test grid (0: no curve).")
    testStates: int = Field(5, ge=1, description="Test-grid points per free state variable (the grid "
                            "has at most an evaluation's 40 000 points).")
    testPlacement: Literal["ends", "centres"] = Field("ends", description="Where the test grid's points "
                                                      "lie on each free state's range: 'ends' spans it end to end "
                                                      "(the thesis' grid), 'centres' puts each point at the centre of "
                                                      "one of testStates equal parts, so the curve weighs the range "
                                                      "as the step's uniform draws do (an end point has samples on "
                                                      "one side only).")
    testRepeats: int = Field(1, ge=1, le=100, description="Walks of each test-grid point per curve point, "
                             "each with its own generator (a task that takes rng), the same ones at every "
                             "curve point; the curve is their mean (one noisy walk flips on a late fall).")
    sampleRepeats: int = Field(1, ge=1, le=100, description="Walks of each sample drawn after the search, "
                               "each a rollout with its own generator; the units learn from their mean "
                               "cost, so a gait that walks one noisy episode and falls in another costs "
                               "what its falls add (1: one walk, the thesis).")
    maxFailedRollouts: int = Field(50, ge=0, description="Failed rollouts (task raised, NaN, "
                                   "non-positive cost) tolerated in a step before the run stops.")
    rolloutTimeout: float | None = Field(None, gt=0, allow_inf_nan=False, description="Seconds a rollout "
                                         "may run; one that runs longer is stopped (its worker "
                                         "replaced) and recorded as failed (at most a day; default: no limit).")
    search: SearchSettings | None = Field(None, description="A global search at the step's training states "
                                          "whose winners become hints before CrKR++ samples (default: none).")
    confirm: ConfirmSettings | None = Field(None, description="Once the sampling has ended, the units' "
                                            "mix and the mix the sampling started from (after the search) walk "
                                            "at training states; the step keeps the better (default: none, "
                                            "the sampling's end stands).")

    @field_validator("rolloutTimeout")
    @classmethod
    def _timeout_within_a_day(cls, value: float | None) -> float | None:
        if value is not None and value > MAX_ROLLOUT_TIMEOUT:
            raise PydanticCustomError(
                "rollout_timeout_too_large", "{value} s is longer than a rollout may be given "
                "(at most {most} s, a day); leave rolloutTimeout out for no limit",
                {"value": f"{value:g}", "most": f"{MAX_ROLLOUT_TIMEOUT:g}"})
        return value


STEP_SETTING_KEYS = frozenset(StepSettings.model_fields)
# Set by the framework from a primitive's mapping and the step's ranges, never by hand.
FRAMEWORK_UNIT_KEYS = frozenset({"numberStateVariables", "numberMetaParameters", "minStateValues",
                                 "maxStateValues"})
# Which learner trains a unit ("crkr++" by default, "crkr", "creps", "ccmaes"), and the peers' own
# settings blocks ({creps: {...}}, {ccmaes: {...}}); like the other keys, in defaults, a step's
# settings or units.NAME, merged key by key. The CrKR settings stay validated whatever the learner.
LEARNER_KEY = "learner"
LEARNER_KEYS = frozenset({LEARNER_KEY, *PEERS})


class TaskSpec(_Model):
    performer: str = Field(description="A built-in task name or 'package.module:Class'.")
    options: dict[str, Any] = Field(default_factory=dict, description="Keyword arguments of the task's constructor.")


class PrimitiveSpec(_Model):
    states: list[str] = Field(min_length=1, description="statesWrapperMapping: the states it reads.")
    parameters: list[str] = Field(min_length=1, description="parametersWrapperMapping: the parameters it outputs.")


class Hint(_Model):
    state: dict[str, float] = Field(description="A value for each of the primitive's states.")
    parameters: dict[str, float] = Field(description="The primitive's output (offsets from the task "
                                         "defaults) for each of its parameters.")
    cost: float = Field(gt=0, allow_inf_nan=False, description="The artificial cost: lower = trusted more.")


class BranchSpec(_Model):
    source: Name = Field(description="The primitive to branch.")
    into: dict[Name, Union[Literal["all"], list[str]]] = Field(
        min_length=1, description="New primitive -> its parameters (a column subset) or 'all' (a copy).")


class MergeSpec(_Model):
    sources: list[Name] = Field(min_length=2, description="Primitives to merge.")
    into: Name = Field(description="The merged primitive.")
    combine: str = Field("oplus", description="'oplus' (concatenate, add shared parameters) or "
                         "'module:function'.")


Range = Union[float, list[float]]


class StepSpec(_Model):
    after: list[Name] = Field(default_factory=list, description="Steps that must finish first; "
                              "only their results are visible here.")
    learn: list[Name] = Field(default_factory=list, description="Primitives learned (mutually if several).")
    fixed: list[Name] = Field(default_factory=list, description="Primitives that take part without "
                              "learning (partial learning).")
    from_: dict[Name, Name] = Field(default_factory=dict, alias="from", description="Where a learned "
                                    "primitive starts: 'zero', or the id of an ancestor step whose "
                                    "version to continue (default: the latest in the ancestry, or zero).")
    hints: dict[Name, list[Hint]] = Field(default_factory=dict, description="Given examples per learned primitive.")
    ranges: dict[str, Range] = Field(default_factory=dict, description="State -> [low, high] drawn "
                                     "uniformly, or a value it is pinned to (default: the task's range).")
    settings: dict[str, Any] = Field(default_factory=dict, description="Unit settings and step keys "
                                     "that override 'defaults' for this step.")
    units: dict[Name, dict[str, Any]] = Field(default_factory=dict, description="Per learned primitive, "
                                              "unit settings that override the step's.")
    branch: BranchSpec | None = None
    merge: MergeSpec | None = None
    description: str = ""


class EvaluationSpec(_Model):
    """How `f3l evaluate` judges the structure's policy when the command line does not say."""

    options: dict[str, Any] = Field(default_factory=dict, description="Task options that replace "
                                    "task.options when a policy is evaluated (e.g. the thesis' 100 s "
                                    "episode for a structure that trains on shorter ones).")
    grid: dict[str, str] = Field(default_factory=dict, description="State -> 'LO:HI:N', as "
                                 "`f3l evaluate --grid` (default: the training ranges, 9 points).")


class StructureSpec(_Model):
    name: Name | None = None
    description: str = ""
    seed: int = Field(0, ge=0, description="Root seed; every step, unit and rollout seed derives from it.")
    task: TaskSpec
    states: list[str] | None = Field(None, description="State variables used (default: the task's).")
    parameters: list[str] | None = Field(None, description="Parameters learned (default: the task's); "
                                         "others stay at their defaults.")
    defaults: dict[str, Any] = Field(default_factory=dict, description="Settings shared by all steps.")
    primitives: dict[Name, PrimitiveSpec] = Field(default_factory=dict)
    combine: str = Field("oplus", description="How a step's mix combines outputs: 'oplus' or 'module:function'.")
    steps: dict[Name, StepSpec] = Field(min_length=1)
    result: list[Name] | None = Field(None, description="Primitives forming the final policy "
                                      "(default: the mix of the last step).")
    evaluation: EvaluationSpec = Field(default_factory=EvaluationSpec)
