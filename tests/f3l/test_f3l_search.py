"""A step's global search (`search:` in a step's settings): candidates at the step's training
states, walked inside the run; each point's best becomes a hint. Checked against independent
computations on the synthetic task, and by killing a real `f3l run` in the middle of a search."""

import json
import signal
import subprocess
import time

import numpy as np
import pytest
from f3l_process import ENV, F3L, f3l

from f3l_cli.crkr import CrKRPlusPlus
from f3l_cli.f3l.compiler import compile_source
from f3l_cli.f3l.frame import TaskFrame
from f3l_cli.f3l.step import RolloutLoop
from f3l_cli.f3l.yaml_source import load_text
from f3l_cli.tasks.synthetic_robot import SyntheticRobot

STRUCTURE = """
name: search
seed: 3
task: {performer: synthetic_robot}
parameters: [O_hPitch, O_kPitch, O_aPitch, O_aRoll]
defaults: {lambda: 20, kernelStdDev: 0.08, varianceMultiplier: 4, minimumVariance: 0.01, maximumCost: 100,
           rolloutsPerRun: 30, standardizePoolSize: 0, agingFactor: 0, checkpointEvery: 7, testEvery: 40,
           testStates: 3, batchSize: 3}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch]}
  lateral: {states: [s_lateral], parameters: [O_aRoll]}
steps:
  "1":
    learn: [frontal, lateral]
    ranges: {s_frontal: [-0.15, 0.15], s_lateral: [-0.1, 0.1]}
    settings:
      samplesToStop: 60
      search: {rollouts: 64, states: 3, spread: 4.0, finalists: 2, recheck: 2, hintCost: 0.001}
"""


def plan_of(text=STRUCTURE):
    return compile_source(load_text(text, "search.yaml"))


def drive(loop, until_search_over=False):
    """Ask, walk (the synthetic task's cost) and tell, as the runner does, without tests."""
    task = SyntheticRobot()
    told = []
    while not loop.done and not (until_search_over and loop.search_over):
        batch = loop.ask()
        costs = [task.cost(np.array(s), np.array(p)) for s, p in batch.jobs]
        from f3l_cli.tasks.rollout import Outcome
        loop.tell(batch, [Outcome(c, None, 0.0) for c in costs])
        told.append((batch, costs))
    return told


def test_the_search_walks_incumbents_and_draws_then_rechecks_the_finalists():
    plan = plan_of()
    step = plan.step("1")
    loop = RolloutLoop(plan, step, {}, TaskFrame(plan))
    search = loop.search
    assert len(search.points) == 9  # 3 x 3 over the two free states
    told = drive(loop, until_search_over=True)
    candidates = [k for batch, _ in told for k in batch.search]
    first, rechecks = candidates[:64], candidates[64:]
    assert first == list(range(64)) and len(rechecks) == 9 * 3 * 2 and loop.rollouts == 64 + 54
    for k in range(9):  # each point's incumbent: the mix unmoved
        assert all(np.all(r == 0) for r in search.residuals(k))
    moves = np.concatenate([np.concatenate(search.residuals(k)) for k in range(9, 64)])
    assert np.abs(moves).max() <= 4.0 and np.abs(moves).max() > 3.5
    for k in (20, 27, 63):  # move k div 9 is walked at every point
        assert all(np.array_equal(a, b) for a, b in zip(search.residuals(k), search.residuals(9 * (k // 9))))
    assert not np.array_equal(search.residuals(18)[0], search.residuals(27)[0])
    # the rechecks are each point's incumbent and its two best moves' first walks, twice each
    costs = {}
    for batch, cs in told:
        for k, c in zip(batch.search, cs):
            costs.setdefault(k, []).append(c)
    for p in range(9):
        mine = sorted((costs[k][0], k) for k in range(p + 9, 64, 9))
        assert sorted(k for k in rechecks if k % 9 == p) == sorted([p, mine[0][1], mine[1][1]] * 2)
    # the winner of each point has the lowest mean among its rechecked candidates (three walks
    # each), so it is never worse than the incumbent over as many walks
    winners = dict((k % 9, (k, c)) for k, c in search.winners())
    for p in range(9):
        best = min((np.mean(v), k) for k, v in costs.items() if k % 9 == p and len(v) == 3)
        assert winners[p] == (best[1], pytest.approx(best[0]))
        assert best[0] <= np.mean(costs[p]) and len(costs[p]) == 3
    assert sum(k >= 9 for k, _ in winners.values()) >= 5  # most points found a better mix


def test_rechecks_that_come_out_worse_do_not_reorder_the_rechecks_to_come():
    """A noisy task: every walk after a candidate's first costs 5 more. The rechecks are still the
    incumbent and the two best first walks of each point, twice each, and the winner the lowest
    mean among them (a candidate walked once never wins, though its one walk costs least)."""
    plan = plan_of()
    loop = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan))
    task, walked, told = SyntheticRobot(), {}, []
    from f3l_cli.tasks.rollout import Outcome
    while not loop.search_over:
        batch = loop.ask()
        costs = []
        for k, (s, p) in zip(batch.search, batch.jobs):
            costs.append(task.cost(np.array(s), np.array(p)) + 5.0 * (k in walked))
            walked.setdefault(k, []).append(costs[-1])
        loop.tell(batch, [Outcome(c, None, 0.0) for c in costs])
        told += batch.search
    rechecks = told[64:]
    assert len(rechecks) == 9 * 3 * 2
    for p in range(9):
        best = sorted((walked[k][0], k) for k in range(p + 9, 64, 9))[:2]
        assert sorted(k for k in rechecks if k % 9 == p) == sorted([p, best[0][1], best[1][1]] * 2)
        rechecked = {k: np.mean(walked[k]) for k in (p, best[0][1], best[1][1])}
        winner = dict((k % 9, k) for k, _ in loop.search.winners())[p]
        assert winner == min(rechecked, key=rechecked.get) and len(walked[winner]) == 3


def test_a_margin_keeps_the_incumbent_unless_a_move_beats_it_by_that_fraction():
    """The same walks judged with margins: a point's best rechecked move wins only where its mean
    is below (1 - margin) x the incumbent's mean; elsewhere the incumbent (the unmoved mix) does."""
    from f3l_cli.f3l.search import Search
    plan = plan_of()
    loop = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan))
    drive(loop, until_search_over=True)
    walked = loop.search
    best = {p: min((np.mean(walked.costs[k]), k) for k in walked._finalists_of(p)) for p in range(9)}
    ratios = sorted(best[p][0] / np.mean(walked.costs[p]) for p in range(9) if best[p][1] != p)
    assert len(ratios) >= 3
    margin = 1 - ratios[len(ratios) // 2]  # half of the moved points keep their move, the others not
    judged = Search(walked.settings.model_copy(update={"margin": margin}), walked.points,
                    [("O_hPitch", "O_kPitch", "O_aPitch"), ("O_aRoll",)], loop.search._seed_of,
                    ranges=loop.search._ranges, recheck_seed_of=loop.search._recheck_seed_of)
    judged.costs = walked.costs
    winners = dict((k % 9, (k, c)) for k, c in judged.winners())
    kept = 0
    for p in range(9):
        incumbent = np.mean(walked.costs[p])
        if best[p][0] < (1 - margin) * incumbent:
            assert winners[p] == (best[p][1], pytest.approx(best[p][0]))
        else:
            assert winners[p] == (p, pytest.approx(incumbent))
            kept += best[p][1] != p
    assert 1 <= kept < len(ratios)


def searched_in_rounds(settings: str):
    """A step's search with these settings, walked to its end on the synthetic task: the search
    and each candidate's first walk."""
    plan = plan_of(STRUCTURE.replace("search: {rollouts: 64,", "search: {" + settings))
    loop = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan))
    first = {}
    for batch, costs in drive(loop, until_search_over=True):
        for k, c in zip(batch.search, costs):
            first.setdefault(k, c)
    return loop.search, first


def test_later_rounds_draw_narrower_around_each_points_best_first_walk():
    """Rounds: the first walks of round r are known only once the rounds before it are told;
    each of its moves is the same draw at every point, at narrowing^r of the spread, added to
    that point's move with the lowest first walk so far (independently recomputed here)."""
    text = STRUCTURE.replace("search: {rollouts: 64,", "search: {rollouts: 63, rounds: 3, narrowing: 0.25,")
    plan = plan_of(text)
    loop = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan))
    search = loop.search
    assert [search.settings.round_of(k) for k in (0, 20, 21, 41, 42, 62)] == [0, 0, 1, 1, 2, 2]
    assert search.schedule(0) == list(range(21)) and search.schedule(30) == list(range(30, 42))
    told = drive(loop, until_search_over=True)
    first, walked = {}, 0
    for batch, cs in told:
        for k, c in zip(batch.search, cs):
            first.setdefault(k, c)
        if walked < 63:  # a batch of first walks never spans two rounds
            assert len({search.settings.round_of(k) for k in batch.search}) == 1
        walked += len(batch.search)
    plain = [np.random.default_rng(search._seed_of(k // 9)).uniform(-4.0, 4.0, 3) for k in range(63)]
    for k in range(9, 63):
        r, p = k * 3 // 63, k % 9
        best = min((first[j], j) for j in range(p, 21 * r, 9))[1] if r else None
        expected = plain[k] * 0.25 ** r + (search.residuals(best)[0] if r else 0)
        assert np.allclose(search.residuals(k)[0], expected, rtol=0, atol=1e-12)
        if r:  # the same draw at every point: the moves of one number differ by their centres only
            assert np.allclose(search.residuals(k)[0] - search.residuals(best)[0], plain[k] * 0.25 ** r)
    widths = [np.abs(np.concatenate([search.residuals(k)[0] - search.residuals(
        min((first[j], j) for j in range(k % 9, 21 * (k * 3 // 63), 9))[1])[0] for k in range(lo, hi)])).max()
        for lo, hi in ((21, 42), (42, 63))]
    assert 0.5 < widths[0] <= 1.0 and 0.125 < widths[1] <= 0.25
    # the later rounds found lower first walks than the first round at most points
    assert sum(min(first[j] for j in range(42 + (p - 42) % 9, 63, 9)) < min(first[j] for j in range(p + 9, 21, 9))
               for p in range(9)) >= 6


def test_a_focused_round_gives_the_points_moves_in_proportion_to_their_best_first_walk():
    """focus 0.6: 60 % of each later round's moves go to the points in proportion to their best
    first walk so far, the rest evenly (shares by largest remainders, recomputed here); point-local
    move j is one draw at every point, around each point's best, at the round's width."""
    search, first = searched_in_rounds("rollouts: 90, rounds: 3, focus: 0.6,")
    assert sorted(first) == list(range(90)) and [search.point(k) for k in range(30)] == [k % 9 for k in range(30)]

    def shares(n, w):
        q = np.array(w, float) * n / np.sum(w)
        c = np.floor(q).astype(int)
        for i in sorted(range(len(w)), key=lambda i: (c[i] - q[i], i))[: n - c.sum()]:
            c[i] += 1
        return c

    for r, (lo, hi) in enumerate(((30, 60), (60, 90)), start=1):
        best = [min(first[k] for k in range(lo) if search.point(k) == p) for p in range(9)]
        expected = shares(12, [1.0] * 9) + shares(18, best)  # 30 moves: 12 even, 18 focused
        got = np.bincount([search.point(k) for k in range(lo, hi)], minlength=9)
        assert list(got) == list(expected) and got.max() > got.min()
        local = {}
        for k in range(lo, hi):
            p = search.point(k)
            j = local.setdefault(p, 0)
            local[p] += 1
            centre = min((first[c], c) for c in range(lo) if search.point(c) == p)[1]
            draw = np.random.default_rng(search._seed_of(lo + j)).uniform(-4.0 * 0.5 ** r, 4.0 * 0.5 ** r, 3)
            assert np.allclose(search.residuals(k)[0], draw + search.residuals(centre)[0], rtol=0, atol=1e-12)


def test_a_point_whose_round_did_not_lower_its_best_enough_draws_wide_around_the_incumbent_again():
    """restart 0.05: each point's round r > 0 draws around its best first walk so far, one halving
    narrower than its round before, unless the round before did not lower its best by 5 % (round
    1: below the incumbent's walk); then around the incumbent, at the full spread. The rule is
    recomputed here from the first walks and checked against every candidate's move."""
    search, first = searched_in_rounds("rollouts: 180, rounds: 4, restart: 0.05,")
    starts = [0, 45, 90, 135, 180]

    def best(p, r):  # the point's candidate with the lowest first walk in the rounds before r
        return min((first[k], k) for k in range(p, starts[r], 9))[1]

    restarted = narrowed = 0
    for p in range(9):
        level = 0
        for r in (1, 2, 3):
            before = p if r == 1 else best(p, r - 1)
            if first[best(p, r)] < 0.95 * first[before]:
                centre, level = best(p, r), level + 1
                narrowed += 1
            else:
                centre, level = p, 0
                restarted += 1
            for k in range(starts[r] + (p - starts[r]) % 9, starts[r + 1], 9):
                draw = np.random.default_rng(search._seed_of(k // 9)).uniform(-4.0 * 0.5 ** level, 4.0 * 0.5 ** level, 3)
                expected = draw + (search.residuals(centre)[0] if centre != p else 0)
                assert np.allclose(search.residuals(k)[0], expected, rtol=0, atol=1e-12)
    assert restarted and narrowed  # both branches of the rule were taken


def test_rechecks_within_a_radius_walk_around_their_point_each_candidate_at_the_same_states():
    """recheckWithin: a point's first walks at the point, its rechecks at states drawn within the
    radius of it and inside the step's ranges, recheck r of the incumbent and of every finalist at
    the same state; the winners, and the hints, are still the points'."""
    w = 0.04
    plan = plan_of(STRUCTURE.replace("recheck: 2,", f"recheck: 2, recheckWithin: {w},"))
    loop = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan))
    search, walked = loop.search, {}
    for batch, _ in drive(loop, until_search_over=True):
        for t, (k, state) in enumerate(zip(batch.search, batch.states), batch.indices[0]):
            walked.setdefault(k, []).append((t, state))
    lows, highs = np.array([-0.15, -0.1]), np.array([0.15, 0.1])
    at = {}
    for k, walks in walked.items():
        point = search.points[search.point(k)]
        (t0, first), rechecks = walks[0], walks[1:]
        assert t0 < 64 and np.array_equal(first, point)
        for r, (t, state) in enumerate(rechecks):
            assert t >= 64 and np.all(np.abs(state - point) <= w + 1e-12)
            assert np.all(state >= lows) and np.all(state <= highs)
            at.setdefault((search.point(k), r), set()).add(tuple(state))
    assert len(at) == 9 * 2 and all(len(states) == 1 for states in at.values())
    moved = [np.abs(next(iter(s)) - search.points[p]) for (p, _), s in at.items()]
    assert max(m.max() for m in moved) > w / 2  # drawn across the radius, not pinned at the point
    assert any(next(iter(s))[0] == -0.15 for (p, _), s in at.items() if search.points[p][0] == -0.15)  # clipped
    assert len({next(iter(at[p, 0])) for p in range(9)} | {next(iter(at[p, 1])) for p in range(9)}) == 18
    # the same first walks as without the radius (the draws do not depend on it), rechecked elsewhere
    plain = RolloutLoop(plan_of(), plan_of().step("1"), {}, TaskFrame(plan_of()))
    drive(plain, until_search_over=True)
    assert [c[0] for c in plain.search.costs] == [c[0] for c in search.costs]
    assert [c[1:] for c in plain.search.costs] != [c[1:] for c in search.costs]


def test_the_default_hard_stop_comes_on_top_of_the_search():
    """A search larger than 10 x samplesToStop still ends and hints its winners: the default
    maxRollouts is the sampling's (a run's step 1 once stopped at 1,000 of its 1,800 search walks
    and learned nothing)."""
    plan = plan_of(STRUCTURE.replace("samplesToStop: 60", "samplesToStop: 5"))
    loop = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan))
    assert loop.search.size == 64 + 9 * 3 * 2 and loop.max_rollouts == 50 + loop.search.size
    drive(loop, until_search_over=True)
    assert loop.search_over and loop.rollouts == loop.search.size and not loop.done
    assert loop.units[0].n_samples > 0  # the winners are its hints
    drive(loop)
    assert loop.done and loop.new_samples >= 5


def test_the_winners_become_hints_of_every_learned_unit():
    plan = plan_of()
    step = plan.step("1")
    loop = RolloutLoop(plan, step, {}, TaskFrame(plan))
    drive(loop, until_search_over=True)
    search = loop.search
    winners = search.winners()
    points = search.points[[k % 9 for k, _ in winners]]
    for i, (learned, cols) in enumerate(zip(step.learn, ([0], [1]))):
        fresh = CrKRPlusPlus(learned.settings, seed=0)  # an independent unit told the same hints
        moves = np.array([search.residuals(k)[i] for k, _ in winners])
        fresh.train_hints(points[:, cols], moves, np.full(len(winners), 0.001))
        np.testing.assert_allclose(loop.units[i].mean(points[:, cols]), fresh.mean(points[:, cols]), atol=1e-12)
    assert loop.new_samples == 0 and not loop.done  # the hints do not count toward samplesToStop
    drive(loop)
    assert loop.new_samples >= 60 and loop.done


CENTRES = [(-0.075, -0.05), (-0.075, 0.05), (0.075, -0.05), (0.075, 0.05)]  # the 3 x 3 grid's cells
CORNERS = [[0, 1, 3, 4], [1, 2, 4, 5], [3, 4, 6, 7], [4, 5, 7, 8]]  # their points, s_frontal-major


def penalty(search, state, offsets) -> float:
    """What the synthetic task adds at the cells' centres in these tests: at (-0.075, -0.05) 5 to
    every moved mix (the current mix, the defaults, walks best), at (-0.075, 0.05) 5 to the
    hinted mix alone (a move that is no search candidate's)."""
    if not np.any(offsets != 0) or not np.allclose(state[0], -0.075, rtol=0, atol=1e-12):
        return 0.0
    if state[1] < 0:
        return 5.0
    moves = [np.concatenate(search.residuals(k)) for k, _ in search.winners()]
    return 5.0 * (not any(np.allclose(offsets, m, rtol=0, atol=1e-12) for m in moves))


def checked_between(penalised=True, whole_step=False, restore_at: int | None = None):
    """A search with checkBetween 2 on the synthetic task (`penalty` added where penalised),
    walked to the end of the search or of the step, in a loop restored from a checkpoint taken at
    the `restore_at`-th search walk if given. The loop and the search walks told: (state,
    offsets, cost)."""
    plan = plan_of(STRUCTURE.replace("hintCost: 0.001}", "hintCost: 0.001, checkBetween: 2}"))
    loop = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan))
    task, walks = SyntheticRobot(), []
    from f3l_cli.tasks.rollout import Outcome
    while not (loop.done if whole_step else loop.search_over):
        if loop.searched == restore_at and not loop.search_over:
            arrays, meta = loop.state_dict()
            meta = json.loads(json.dumps(meta, default=lambda v: v.to_json() if hasattr(v, "to_json") else list(v)))
            loop, restore_at = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan), restore=(arrays, meta)), None
        batch = loop.ask()
        costs = [task.cost(np.array(s), np.array(p)) + (penalised and penalty(loop.search, np.array(s), o))
                 for (s, p), o in zip(batch.jobs, batch.offsets)]
        walks += [(batch.states[i].copy(), batch.offsets[i].copy(), c) for i, c in enumerate(costs) if batch.search]
        loop.tell(batch, [Outcome(c, None, 0.0) for c in costs])
    return loop, walks


def test_checks_between_walk_the_mixes_and_the_corners_moves_at_the_centres_and_hint_the_best():
    """After the rechecks, each cell with a winning move at a corner walks at its centre, twice
    each, the current mix (the defaults), the mix the winners' hints make (an independent unit told
    the same hints) and each corner's winning move; where another than the hinted mix walked best,
    it is hinted at the cell's centre too (the units' end recomputed here with fresh units)."""
    loop, walks = checked_between()
    search = loop.search
    winners = search.winners()
    np.testing.assert_allclose(search.cells, CENTRES, atol=1e-15)
    winner_at = {k % 9: k for k, _ in winners}
    corner_moves = [{tuple(np.concatenate(search.residuals(winner_at[p]))) for p in CORNERS[c]
                     if p in winner_at and winner_at[p] >= 9} for c in range(4)]
    checked = [c for c in range(4) if corner_moves[c]]
    assert len(walks) == 64 + 54 + 2 * sum(2 + len(corner_moves[c]) for c in checked)
    assert search.size == 64 + 54 + 2 * 4 * (2 + 4)  # at most: every cell, its corners all moved
    checks = walks[64 + 54:]
    points = search.points[[k % 9 for k, _ in winners]]
    fresh = []
    for i, (learned, cols) in enumerate(zip(plan_of().step("1").learn, ([0], [1]))):
        unit = CrKRPlusPlus(learned.settings, seed=0)
        unit.train_hints(points[:, cols], np.array([search.residuals(k)[i] for k, _ in winners]),
                         np.full(len(winners), 0.001))
        fresh.append((unit, cols))
    expected_hints = []
    for c in checked:
        state = np.array([CENTRES[c]])
        hinted = tuple(np.concatenate([u.mean(state[:, cols])[0] for u, cols in fresh]))
        walked: dict[tuple, list[float]] = {}
        for s, o, cost in checks:
            if np.allclose(s, CENTRES[c], rtol=0, atol=1e-12):
                key = next((m for m in [hinted, *corner_moves[c]] if np.allclose(o, m, rtol=0, atol=1e-12)),
                           tuple(o))
                walked.setdefault(key, []).append(cost)
        zero = (0.0,) * 4
        assert sorted(walked) == sorted([zero, hinted, *corner_moves[c]]) and all(len(w) == 2 for w in walked.values())
        best = min(walked, key=lambda m: (np.mean(walked[m]), m != hinted))
        if best != hinted:
            expected_hints.append((c, np.array(best)))
    got = {c: j for c, j, _ in search.between_winners()}
    assert sorted(got) == [c for c, _ in expected_hints]
    cells = dict(expected_hints)
    assert 0 in cells and not np.any(cells[0])  # the current mix walked best where moves cost 5 more
    assert 1 in cells and np.any(cells[1])  # a corner's move where the hinted mix alone cost 5 more
    states = np.array([[f, s] for f in np.linspace(-0.15, 0.15, 7) for s in np.linspace(-0.1, 0.1, 5)])
    for i, (unit, cols) in enumerate(fresh):  # the units end with the winners' hints and the cells'
        again = CrKRPlusPlus(unit.settings, seed=0)
        hints = np.vstack([points, np.array(CENTRES)[[c for c, _ in expected_hints]]])
        part = slice(0, 3) if i == 0 else slice(3, 4)
        moves = np.vstack([np.array([search.residuals(k)[i] for k, _ in winners]),
                           np.array([m[part] for _, m in expected_hints])])
        again.train_hints(hints[:, cols], moves, np.full(len(hints), 0.001))
        np.testing.assert_allclose(loop.units[i].mean(states[:, cols]), again.mean(states[:, cols]), atol=1e-12)
        assert not np.allclose(again.mean(states[:, cols]), unit.mean(states[:, cols]), atol=1e-6)


def test_a_search_checked_between_its_points_resumes_from_its_checkpoint_as_if_never_stopped():
    """A checkpoint taken in the middle of the checks, restored into a new loop, ends the step
    with the units of a loop that was never stopped (the hinted mix is worked out again from the
    saved costs, and the walks already told are not walked again)."""
    whole, walks = checked_between(whole_step=True)
    resumed, again = checked_between(whole_step=True, restore_at=64 + 54 + 3)
    assert len(walks) > 64 + 54 + 3 and len(again) == len(walks)
    states = np.array([[f, s] for f in np.linspace(-0.15, 0.15, 7) for s in np.linspace(-0.1, 0.1, 5)])
    for a, b, cols in zip(whole.units, resumed.units, ([0], [1])):
        np.testing.assert_array_equal(a.mean(states[:, cols]), b.mean(states[:, cols]))
    assert resumed.rollouts == whole.rollouts and resumed.done


def test_a_spread_per_parameter_draws_each_parameter_within_its_own_half_width():
    widths = {"O_hPitch": 12.0, "O_kPitch": 0.5, "O_aPitch": 4.0, "O_aRoll": 2.0}
    per_name = plan_of(STRUCTURE.replace("spread: 4.0,", "spread: " + json.dumps(widths) + ","))
    loop = RolloutLoop(per_name, per_name.step("1"), {}, TaskFrame(per_name))
    moves = np.array([np.concatenate(loop.search.residuals(k)) for k in range(9, 9 * 400, 9)])
    assert np.all(np.abs(moves) <= list(widths.values()))
    np.testing.assert_allclose(np.abs(moves).max(axis=0), list(widths.values()), rtol=0.02)
    # the same widths for all parameters draw what one spread draws
    same = plan_of(STRUCTURE.replace("spread: 4.0,", "spread: " + json.dumps(dict.fromkeys(widths, 4.0)) + ","))
    one, many = (RolloutLoop(p, p.step("1"), {}, TaskFrame(p)).search for p in (plan_of(), same))
    for k in (9, 20, 63):
        assert all(np.array_equal(a, b) for a, b in zip(one.residuals(k), many.residuals(k)))


@pytest.mark.parametrize("change, fragment", [
    ("search: {rollouts: 64, states: 3, spred: 1,", "settings.search: spred: unknown key"),
    ("search: {rollouts: 64, states: 3, spread: {O_hPitch: 4, O_kPitch: 1, O_aPitch: 1},",
     "search: spread: name a half-width for each parameter the step learns, O_hPitch, O_kPitch, O_aPitch, "
     "O_aRoll; missing O_aRoll"),
    ("search: {rollouts: 64, states: 3, spread: {O_hPitch: 4, O_kPitch: 1, O_aPitch: 1, O_aRoll: 1, A_turn: 2},",
     "not learned here: A_turn"),
    ("search: {rollouts: 64, states: 3, spread: {O_hPitch: 0, O_kPitch: 1, O_aPitch: 1, O_aRoll: 1},",
     "search: spread: "),
    ("search: {rollouts: 9, states: 3,", "search: rollouts: 9 walks only the incumbents of the 9 search points"),
    ("search: {rollouts: 64, states: 3, spread: -4.0,", "search: spread: "),
    ("search: {rollouts: 64, states: 3, margin: 1.0,", "search: margin: "),
    ("search: {rollouts: 36, rounds: 4, states: 3,",
     "search: rollouts: 36 in 4 rounds leaves a round without a move at each of the 9 search points"),
    ("search: {rollouts: 64, rounds: 2, narrowing: 0, states: 3,", "search: narrowing: "),
    ("search: {rollouts: 64, focus: 0.5, states: 3,", "search: focus: 0.5 acts on the rounds after the first"),
    ("search: {rollouts: 64, restart: 0.2, states: 3,", "search: restart: 0.2 acts on the rounds after the first"),
    ("search: {rollouts: 64, rounds: 2, focus: 1.0, states: 3,", "search: focus: "),
    ("search: {rollouts: 64, rounds: 2, restart: -0.1, states: 3,", "search: restart: "),
    ("search: {rollouts: 64, states: 3, recheck: 0, recheckWithin: 0.02}  #",
     "recheckWithin 0.02 places rechecks around their points, but recheck is 0"),
    ("search: {rollouts: 64, recheckWithin: -0.02, states: 3,", "search: recheckWithin: "),
    ("search: {rollouts: 64, states: 1, checkBetween: 2,",
     "checkBetween 2 walks between search points, but states is 1"),
    ("search: {rollouts: 64, states: 3, checkBetween: -1,", "search: checkBetween: "),
])
def test_a_search_that_cannot_be_meant_is_refused_by_validate(one_error_line, tmp_path, change, fragment):
    text = STRUCTURE.replace("search: {rollouts: 64, states: 3, spread: 4.0,", change)
    assert text != STRUCTURE
    (tmp_path / "bad.yaml").write_text(text)
    done = subprocess.run([*F3L, "validate", tmp_path / "bad.yaml"], capture_output=True, text=True)
    one_error_line(done, fragment)


def fingerprints(run_dir):
    info = json.loads(f3l("inspect", run_dir, "--json", check=True).stdout)
    return {name: p["sha256"] for name, p in info["primitives"].items()}, info


def test_a_run_killed_in_its_search_resumes_bit_identically(tmp_path):
    (tmp_path / "s.yaml").write_text(STRUCTURE.replace("samplesToStop: 60", "samplesToStop: 400")
                                     .replace("recheck: 2,", "recheck: 2, recheckWithin: 0.03,"))
    reference = tmp_path / "ref"
    f3l("run", tmp_path / "s.yaml", "--run-dir", reference, check=True)
    expected, info = fingerprints(reference)
    from f3l_cli.recording.mcap_io import read_messages
    statuses = [m["status"] for _, _, m in read_messages(reference / "recording.mcap", ["/f3l/rollout"])]
    assert statuses[:118].count("searched") == 118 and "searched" not in statuses[118:]
    run_dir = tmp_path / "run"
    proc = subprocess.Popen([*F3L, "run", tmp_path / "s.yaml", "--run-dir", run_dir],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV)
    end = time.time() + 60
    while not (run_dir / "steps" / "1" / "checkpoint.npz").exists() and time.time() < end and proc.poll() is None:
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=60)
    from f3l_cli.storage import read_npz
    _, meta = read_npz(run_dir / "steps" / "1" / "checkpoint.npz")
    assert not meta["search"]["over"] and meta["search"]["told"] > 0  # killed while searching
    told = meta["search"]["told"]
    shown = f"searching: {told} of 64 first walks" if told < 64 else f"searching: {told - 64} of at most 54 rechecks"
    assert shown in f3l("inspect", run_dir, check=True).stdout  # inspect says how far the search is
    f3l("resume", run_dir, check=True)
    got, info = fingerprints(run_dir)
    assert got == expected and info["status"] == "COMPLETED"


def test_a_run_with_checks_between_records_them_as_search_rollouts_and_inspect_counts_them(tmp_path):
    (tmp_path / "s.yaml").write_text(STRUCTURE.replace("hintCost: 0.001}", "hintCost: 0.001, checkBetween: 2}"))
    f3l("run", tmp_path / "s.yaml", "--run-dir", tmp_path / "run", check=True)
    from f3l_cli.recording.mcap_io import read_messages
    statuses = [m["status"] for _, _, m in read_messages(tmp_path / "run" / "recording.mcap", ["/f3l/rollout"])]
    loop, walks = checked_between(penalised=False)  # the same search, driven in process
    searched = len(walks)
    assert searched > 64 + 54 and statuses[:searched].count("searched") == searched
    assert "searched" not in statuses[searched:]
    shown = f3l("inspect", tmp_path / "run", check=True).stdout
    assert "a search of 64 walks and 54 rechecks and at most 48 checks between its points first" in shown

