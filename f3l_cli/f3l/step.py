"""One learning step in ask/tell form: the thesis' PrimitiveMixTrainingLoop.

Per rollout (``batchSize`` of them per ask, all from the same policy):

1. draw the state uniformly inside the step's ranges, from the seed tree (`f3l.seeds`: the
   rollout's own stream, as the task's generator and each learning-curve test point have);
2. each learning unit draws its residual on its own states (mutual learning when several), each
   fixed primitive answers deterministically (partial learning); combine, add the task defaults;
3. (the executor runs the rollouts);
4. tell: in index order, every learning unit is trained with its own residual and the same cost;
   a failed rollout trains nobody.

The step ends at a batch boundary once every unit has ``samplesToStop`` new samples (or after
``maxRollouts``); its units then close their rounds and become stored primitives.
"""

from __future__ import annotations

import itertools

import numpy as np

from f3l_cli.crkr import unit_from_state_dict
from f3l_cli.errors import TaskError
from f3l_cli.f3l import seeds as seed_tree
from f3l_cli.f3l.batch import Batch, RolloutRecord, UnitVerdict, verdict
from f3l_cli.f3l.confirm import END, Confirm
from f3l_cli.f3l.curve import CurvePoint, curve_points
from f3l_cli.f3l.frame import TaskFrame
from f3l_cli.f3l.mix import combine_outputs
from f3l_cli.f3l.operations import new_unit
from f3l_cli.f3l.plan import LearnStep, Plan
from f3l_cli.f3l.primitive import Primitive
from f3l_cli.f3l.search import Search
from f3l_cli.storage import check_header
from f3l_cli.tasks.rollout import Outcome

CHECKPOINT_FORMAT = "f3l-step-checkpoint"
CHECKPOINT_VERSION = 1


def test_grid(plan: Plan, step: LearnStep, points: int, *, centres: bool = False) -> np.ndarray:
    """A fixed grid inside the step's ranges (pinned states stay pinned): end to end, or at the
    centres of ``points`` equal parts of each range (``testPlacement: centres``)."""
    def axis(lo: float, hi: float) -> np.ndarray:
        if lo == hi:
            return np.array([lo])
        return lo + (np.arange(points) + 0.5) * ((hi - lo) / points) if centres else np.linspace(lo, hi, points)
    axes = [axis(lo, hi) for lo, hi in step.ranges]
    return np.array(list(itertools.product(*axes)), dtype=float)


class RolloutLoop:
    """The rollout loop of one learning step; all its state is in ``state_dict``."""

    def __init__(self, plan: Plan, step: LearnStep, inputs: dict[str, Primitive], frame: TaskFrame,
                 restore: tuple[dict, dict] | None = None):
        self.plan, self.step, self.frame = plan, step, frame
        self.settings = step.settings
        self.fixed = [inputs[name] for name, _ in step.fixed]
        self.test_states = test_grid(plan, step, self.settings.testStates,
                                     centres=self.settings.testPlacement == "centres")
        self._state_cols = [[plan.states.index(s) for s in self._signature(u.primitive)[0]] for u in step.learn]
        self._outstanding_rng: list[dict] | None = None
        self.search: Search | None = None
        self._hinted: list | None = None  # the units as the search's winners would leave them (checkBetween)
        self.searched, self.search_over = 0, True
        if self.settings.search is not None:
            self.search = Search(self.settings.search, test_grid(plan, step, self.settings.search.states),
                                 [self._signature(u.primitive)[1] for u in step.learn],
                                 lambda k: self._seed(seed_tree.SEARCH_STREAM, k),
                                 ranges=np.array(step.ranges, dtype=float),
                                 recheck_seed_of=lambda j: self._seed(seed_tree.RECHECK_STREAM, j))
            self.search_over = False
        confirm = self.settings.confirm
        self.confirm = None if confirm is None else Confirm(
            confirm, np.array(step.ranges, dtype=float), self._seed(seed_tree.CONFIRM_STREAM, 0))
        self.start_units: list | None = None  # the units as the sampling began, for the confirmation
        # the default hard stop is the sampling's and comes on top of the search (a search cut
        # short trains no hints at all) and the confirmation
        self.max_rollouts = self.settings.maxRollouts or (
            10 * self.settings.samplesToStop * self.settings.sampleRepeats + (self.search.size if self.search else 0)
            + (confirm.walks if confirm else 0))
        if restore is None:
            self.units: list = [  # CrKR++ units, or another learner's (``learner:``)
                new_unit(u, inputs.get(u.primitive) if u.source else None,
                         np.random.default_rng(self._seed(seed_tree.UNIT_STREAM, i)))
                for i, u in enumerate(step.learn)]
            self.rollouts = self.failed = self.rejected = 0
            self.start_samples = [u.n_samples for u in self.units]
            self.curve: list[CurvePoint] = []
            self.next_test = 0 if self.settings.testEvery else None
            if self.search is None:
                self._keep_start()
        else:
            self._restore(*restore)

    def _seed(self, stream: int, index: int) -> np.random.SeedSequence:
        return seed_tree.seed_sequence(self.plan.seed, self.step.id, stream, index)

    def _signature(self, name: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
        sig = self.plan.primitives[name]
        return tuple(self.plan.states[i] for i in sig.states), tuple(self.plan.parameters[i] for i in sig.parameters)

    # -- progress ----------------------------------------------------------------------------
    @property
    def new_samples(self) -> int:
        return min(u.n_samples - s0 for u, s0 in zip(self.units, self.start_samples))

    @property
    def sampled(self) -> bool:
        """The sampling is over: every unit has its new samples, or only the confirmation's
        rollouts are left of the hard stop."""
        left = self.max_rollouts - self.rollouts - (self.settings.confirm.walks if self.confirm else 0)
        return self.search_over and (left <= 0 or self.new_samples >= self.settings.samplesToStop)

    @property
    def done(self) -> bool:
        if self.rollouts >= self.max_rollouts:
            return True
        return self.confirm.over if self.confirm is not None else self.sampled

    @property
    def test_due(self) -> bool:
        return self.next_test is not None and (self.rollouts >= self.next_test or
                                               (self.done and (not self.curve or self.curve[-1].rollouts != self.rollouts)))

    # -- ask ---------------------------------------------------------------------------------
    def _mix(self, states: np.ndarray, residuals: list[np.ndarray] | None, around_mean: bool = False,
             units: list | None = None) -> np.ndarray:
        """The combined offsets: each learned unit's deterministic mean (``residuals`` None), its
        finished rounds plus the drawn residuals, or (``around_mean``) its mean plus moves; of
        ``units`` in place of the step's own where given."""
        outputs, mappings = [], []
        for u, learned, cols in zip(units or self.units, self.step.learn, self._state_cols):
            s = states[:, cols]
            out = u.mean(s) if residuals is None or around_mean else u.accumulated_mean(s)
            outputs.append(out)
            mappings.append(self._signature(learned.primitive)[1])
        if residuals is not None:
            outputs = [o + r for o, r in zip(outputs, residuals)]
        for p in self.fixed:
            outputs.append(p(states, self.plan.states))
            mappings.append(p.parameters)
        return combine_outputs(self.step.combine, outputs, mappings, self.plan.parameters)

    def ask(self) -> Batch:
        """The next batch of rollouts (call only when not done)."""
        if not self.search_over:
            return self._ask_search()
        if self.confirm is not None and self.sampled:
            return self._ask_confirm()
        k = self.settings.sampleRepeats
        b = min(self.settings.batchSize, -(-(self.max_rollouts - self.rollouts) // k))
        indices = tuple(range(self.rollouts, self.rollouts + b * k))
        # a sample's state is drawn with its first rollout's index: one walk each is the thesis' loop
        states = np.array([self._draw_state(i) for i in indices[::k]])
        self._outstanding_rng = [u.rng.bit_generator.state for u in self.units]
        residuals = [u.sample_many(states[:, cols]) for u, cols in zip(self.units, self._state_cols)]
        offsets = self._mix(states, residuals)
        states, offsets = np.repeat(states, k, axis=0), np.repeat(offsets, k, axis=0)
        residuals = [np.repeat(r, k, axis=0) for r in residuals]
        seeds = tuple(seed_tree.task_seed(self.plan.seed, self.step.id, seed_tree.TASK_STREAM, i) for i in indices)
        return Batch(indices, states, tuple(residuals), offsets, self.frame.jobs(states, offsets), seeds,
                     repeats=k)

    def _ask_search(self) -> Batch:
        """The search's next candidates: as many of the known ones as a batch holds."""
        search = self.search
        candidates = search.schedule(self.searched)[: min(self.settings.batchSize, self.max_rollouts - self.rollouts)]
        indices = tuple(range(self.rollouts, self.rollouts + len(candidates)))
        states = search.states(self.searched, candidates)
        moves = [self._move(k, s) for k, s in zip(candidates, states)]
        residuals = [np.array([m[u] for m in moves]) for u in range(len(self.units))]
        offsets = self._mix(states, residuals, around_mean=True)
        seeds = tuple(seed_tree.task_seed(self.plan.seed, self.step.id, seed_tree.TASK_STREAM, i) for i in indices)
        return Batch(indices, states, tuple(residuals), offsets, self.frame.jobs(states, offsets), seeds,
                     search=tuple(candidates))

    def _ask_confirm(self) -> Batch:
        """The confirmation's next walks (`f3l.confirm`): the end mix's, then the start's; each
        unit's residual is its move from the end's mean (zero for the end's own walks)."""
        c = self.confirm
        told = len(c.costs)
        walks = range(told, min(told + self.settings.batchSize, c.settings.walks,
                                told + self.max_rollouts - self.rollouts))
        mixes, js, rs = zip(*(c.walk(k) for k in walks))
        states = c.states[list(js)]
        ends, starts = self._mix(states, None), self._mix(states, None, units=self.start_units)
        is_end = np.array(mixes) == END
        residuals = tuple(np.where(is_end[:, None], 0.0, s.mean(states[:, cols]) - u.mean(states[:, cols]))
                          for u, s, cols in zip(self.units, self.start_units, self._state_cols))
        offsets = np.where(is_end[:, None], ends, starts)
        seeds = tuple(seed_tree.task_seed(self.plan.seed, self.step.id, seed_tree.CONFIRM_TASK_STREAM, j, r)
                      for j, r in zip(js, rs))
        indices = tuple(range(self.rollouts, self.rollouts + len(walks)))
        return Batch(indices, states, residuals, offsets, self.frame.jobs(states, offsets), seeds,
                     confirm=tuple(walks))

    def _move(self, candidate: int, state: np.ndarray) -> list[np.ndarray]:
        """Each learned unit's move from its mean for a search candidate: the candidate's own, or
        for a check between the points its own (`Search.check_move`) or the hinted mix's."""
        check = self.search.check_slot(candidate)
        if check is None:
            return self.search.residuals(candidate)
        move = self.search.check_move(*check)
        if move is not None:
            return move
        if self._hinted is None:
            self._hinted = [unit_from_state_dict(*u.state_dict()) for u in self.units]
            self._train_hints(self._hinted, self._winner_hints())
        s = state[None, :]
        return [(h.mean(s[:, cols]) - u.mean(s[:, cols]))[0]
                for u, h, cols in zip(self.units, self._hinted, self._state_cols)]

    def _winner_hints(self) -> list[tuple[np.ndarray, list[np.ndarray], float]]:
        """(state, each unit's move, cost) of each point's winner: its move at the point."""
        search = self.search
        return [(search.points[search.point(k)], search.residuals(k), search.settings.hintCost or cost)
                for k, cost in search.winners()]

    def _train_hints(self, units: list, hints: list[tuple[np.ndarray, list[np.ndarray], float]]) -> None:
        """Each hint trains every unit: the unit's mean at the hint's state plus the hint's move."""
        if not hints:
            return
        states = np.array([h[0] for h in hints])
        costs = np.array([h[2] for h in hints])
        for i, (u, cols) in enumerate(zip(units, self._state_cols)):
            s = states[:, cols]
            u.train_hints(s, u.mean(s) + np.array([h[1][i] for h in hints]), costs)

    def _end_search(self) -> None:
        """Each point's winner becomes a hint of every learned unit: the unit's mean there plus
        the winner's move, at the winner's mean cost (or ``hintCost``); with ``checkBetween``, at
        each cell's centre where another walk than the hinted mix's walked best, that one too."""
        search = self.search
        between = [(search.cells[c], search.check_move(c, j), search.settings.hintCost or cost)
                   for c, j, cost in search.between_winners()]
        self._train_hints(self.units, self._winner_hints() + between)
        self._hinted = None
        self.start_samples = [u.n_samples for u in self.units]  # samplesToStop counts the sampled rollouts
        self.search_over = True
        self._keep_start()

    def _keep_start(self) -> None:
        """With a confirmation, a copy of the units as the sampling begins."""
        if self.confirm is not None:
            self.start_units = [unit_from_state_dict(*u.state_dict()) for u in self.units]

    def _draw_state(self, index: int) -> np.ndarray:
        rng = np.random.default_rng(self._seed(seed_tree.ROLLOUT_STREAM, index))
        lows = np.array([lo for lo, _ in self.step.ranges])
        highs = np.array([hi for _, hi in self.step.ranges])
        return lows + (highs - lows) * rng.random(len(lows))

    def test_batch(self) -> Batch:
        """The deterministic mix on the fixed test grid (a learning-curve point), every grid point
        ``testRepeats`` times (repeat by repeat). Each grid point and repeat keeps its task
        generator from one curve point to the next (common random numbers: the curve moves with
        the policy, not with the noise); the first repeat's is the one a single walk has."""
        n, repeats = len(self.test_states), self.settings.testRepeats
        states = np.tile(self.test_states, (repeats, 1))
        offsets = np.tile(self._mix(self.test_states, None), (repeats, 1))  # the mix once: bit for bit
        seeds = tuple(seed_tree.task_seed(self.plan.seed, self.step.id, seed_tree.TEST_STREAM, j, *([r] if r else []))
                      for r in range(repeats) for j in range(n))
        return Batch(tuple(range(n * repeats)), states, (), offsets, self.frame.jobs(states, offsets), seeds,
                     test=True)

    # -- tell --------------------------------------------------------------------------------
    def tell(self, batch: Batch, outcomes: list[Outcome]) -> list[RolloutRecord]:
        """Train on a batch in index order, each sample on the mean cost of its walks; returns one
        record per rollout (a sample's walks share its status and verdicts)."""
        self._outstanding_rng = None
        if batch.search:
            return self._tell_search(batch, outcomes)
        if batch.confirm:
            return self._tell_confirm(batch, outcomes)
        records, k = [], batch.repeats
        for first in range(0, len(outcomes), k):
            walks = outcomes[first:first + k]
            verdicts_of = [verdict(o) for o in walks]
            failed = sum(not usable for _, usable in verdicts_of)
            verdicts = {}
            if failed:
                self.failed += failed
                if failed < len(walks):
                    reason = f"{failed} of the sample's {len(walks)} walks failed"
                    verdicts = {u.primitive: UnitVerdict(False, reason, None) for u in self.step.learn}
                statuses = ["failed" if not usable else "rejected" for _, usable in verdicts_of]
            else:
                cost = float(np.mean([o.cost for o in walks]))
                rejected = False
                for u, learned, cols, res in zip(self.units, self.step.learn, self._state_cols, batch.residuals):
                    r = u.train(batch.states[first, cols], res[first], cost)
                    verdicts[learned.primitive] = UnitVerdict(r.accepted, r.reason, r.standardized)
                    rejected |= not r.accepted
                statuses = ["rejected" if rejected else "accepted"] * len(walks)
            self.rejected += statuses.count("rejected")
            for index, outcome, (error, _), status in zip(batch.indices[first:first + k], walks, verdicts_of,
                                                           statuses):
                records.append(RolloutRecord(index, outcome.cost, error, status, verdicts))
                self.rollouts += 1
        return records

    def _walks(self, batch: Batch, outcomes: list[Outcome], status: str) -> tuple[list[RolloutRecord], list]:
        """Records and costs (None where one failed) of walks that train no unit: a search's, a confirmation's."""
        verdicts = [verdict(o) for o in outcomes]
        self.failed += sum(not ok for _, ok in verdicts)
        self.rollouts += len(outcomes)
        return ([RolloutRecord(i, o.cost, e, status if ok else "failed", {})
                 for i, o, (e, ok) in zip(batch.indices, outcomes, verdicts)],
                [o.cost if ok else None for o, (_, ok) in zip(outcomes, verdicts)])

    def _tell_search(self, batch: Batch, outcomes: list[Outcome]) -> list[RolloutRecord]:
        records, costs = self._walks(batch, outcomes, "searched")
        for candidate, cost in zip(batch.search, costs):
            self.search.tell(candidate, cost)
        self.searched += len(costs)
        total = self.search.total(self.searched)
        if total is not None and self.searched >= total:
            self._end_search()
        return records

    def _tell_confirm(self, batch: Batch, outcomes: list[Outcome]) -> list[RolloutRecord]:
        """Keep the confirmation's costs; once all are in, the step keeps the better mix."""
        records, costs = self._walks(batch, outcomes, "confirmed")
        self.confirm.costs += costs
        if self.confirm.over and self.confirm.keeps_start():
            self.units = self.start_units
        return records

    def check_failures(self, records: list[RolloutRecord]) -> None:
        """Stop the step once more rollouts failed than ``maxFailedRollouts`` allows; called
        after a batch's records are kept, so the rollouts that tipped it are recorded too."""
        if self.failed > self.settings.maxFailedRollouts:
            last = next((r.error for r in reversed(records) if r.error), "")
            raise TaskError(f"step {self.step.id}: {self.failed} rollouts failed (more than "
                            f"maxFailedRollouts={self.settings.maxFailedRollouts}); last: {last}")

    def tell_test(self, outcomes: list[Outcome]) -> None:
        costs = [o.cost for o in outcomes if o.cost is not None]
        mean = float(np.mean(costs)) if costs else float("nan")
        self.curve.append(CurvePoint(self.rollouts, mean, len(outcomes) - len(costs)))
        every = self.settings.testEvery
        self.next_test = (self.rollouts // every + 1) * every

    # -- results and checkpoints -------------------------------------------------------------
    def finish(self) -> dict[str, Primitive]:
        out = {}
        for u, learned in zip(self.units, self.step.learn):
            u.close_round()
            states, params = self._signature(learned.primitive)
            out[learned.primitive] = Primitive(learned.primitive, states, params, u.baseline())
        return out

    def state_dict(self) -> tuple[dict[str, np.ndarray], dict]:
        """Units and counters; if a batch is in flight, as of before it was asked."""
        arrays, metas = {}, []
        for i, u in enumerate(self.units):
            now = u.rng.bit_generator.state
            if self._outstanding_rng is not None:
                u.rng.bit_generator.state = self._outstanding_rng[i]
            a, m = u.state_dict()
            u.rng.bit_generator.state = now
            arrays.update({f"unit{i}/{k}": v for k, v in a.items()})
            metas.append(m)
        meta = {"format": CHECKPOINT_FORMAT, "version": CHECKPOINT_VERSION, "step": self.step.id,
                "units": metas, "rollouts": self.rollouts, "failed": self.failed, "rejected": self.rejected,
                "start_samples": self.start_samples, "curve": self.curve, "next_test": self.next_test}
        if self.search is not None:
            meta["search"] = {"costs": self.search.costs, "told": self.searched, "over": self.search_over,
                              "between": self.search.between}
        if self.confirm is not None:
            starts = []
            for i, u in enumerate(self.start_units or []):
                a, m = u.state_dict()
                arrays.update({f"start{i}/{k}": v for k, v in a.items()})
                starts.append(m)
            meta["confirm"] = {"costs": self.confirm.costs, "start": starts if self.start_units else None}
        return arrays, meta

    def _restore(self, arrays: dict, meta: dict) -> None:
        check_header(meta, CHECKPOINT_FORMAT, CHECKPOINT_VERSION, f"checkpoint of step {self.step.id}")
        def units(prefix: str, metas: list) -> list:
            return [unit_from_state_dict({k[len(f"{prefix}{i}/"):]: v for k, v in arrays.items()
                                          if k.startswith(f"{prefix}{i}/")}, m) for i, m in enumerate(metas)]
        self.units = units("unit", meta["units"])
        self.rollouts, self.failed, self.rejected = meta["rollouts"], meta["failed"], meta["rejected"]
        self.start_samples, self.next_test = meta["start_samples"], meta["next_test"]
        self.curve = curve_points(meta["curve"])
        if self.search is not None:
            saved = meta["search"]
            self.search.costs = [[float(c) for c in costs] for costs in saved["costs"]]
            if "between" in saved:  # a checkpoint from before checkBetween has none
                self.search.between = [[float(c) for c in costs] for costs in saved["between"]]
            self.searched, self.search_over = int(saved["told"]), bool(saved["over"])
        if self.confirm is not None:
            saved = meta["confirm"]
            self.confirm.costs = [None if c is None else float(c) for c in saved["costs"]]
            self.start_units = units("start", saved["start"]) if saved["start"] else None
