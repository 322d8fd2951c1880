"""A learning step's global search before CrKR++ refines: the thesis' learning with hints, automated.

CrKR++ explores a few degrees around its mean; a gait that needs the hip 25° away is never
drawn (docs/darwin_learning.md). So a step may first walk candidates at a grid of its own
training states (``search: {rollouts, states, spread, ...}``, `SearchSettings`):

1. at each search point, the step's current mix itself (the incumbent), then mixes whose learned
   primitives' outputs are moved by draws uniform in ±spread per parameter (one spread, or one
   per parameter name: a hip may need to move 40° where a knee needs 10), each walked once;
   candidate k walks point k mod P with move number k div P, so every move is walked across the
   step's states and neighbouring points' winners tend to be one move (the policy between them
   then blends like gaits, not unlike ones);
2. with ``rounds`` above 1 the first walks come in rounds, and each later round draws its moves
   around each point's best first walk so far, at ``narrowing`` times the previous round's
   spread: an uphill gait is a narrow ridge that a wide draw rarely hits, but a fall ranks by
   how long the robot stayed up (``fall_penalty``), so the draws can climb towards it (notebook
   section 18); with ``restart``, a point whose last round did not lower its best by that
   fraction draws wide around the incumbent again; with ``focus``, that fraction of a later
   round's moves goes to the points in proportion to their best first walk's cost (the points
   where everything fell get most, those that already walk keep the rest, shared evenly);
3. the incumbent and the ``finalists`` best moves of each point are walked ``recheck`` times
   more (a single noisy walk ranks a lucky knife edge first, and a move replaces the current
   mix only by beating it over as many walks); with ``recheckWithin``, each recheck at a state
   drawn around the point, the same for all of the point's candidates (a gait that walks only at
   its point's slope, and falls a little up or down the slope, loses to one that walks there);
4. each point's rechecked candidate with the lowest mean cost becomes a hint of every learned
   unit (a candidate walked once never wins against rechecked ones: its one walk is the lucky
   draw the rechecks guard against); with a ``margin``, a move wins only if its mean is below
   (1 − margin) × the incumbent's, so that gains within the walks' noise keep the current gait
   (three walks cannot tell a gait that never falls from one that falls one time in three, and
   neighbouring points' different moves blend into gaits nobody walked);
5. with ``checkBetween`` K, the mix these hints make is judged where no search walk walked: at
   the centre of every cell of search points with a winning move among its corners, that mix,
   the current mix and each corner's winning move are walked K times each. Where one of the
   others has the lowest mean cost, it becomes a hint at the cell's centre too: neighbouring
   winners can be unlike gaits (step 1's uphill winners 0.045 apart moved the hip +21° and
   -9°), and their blend, which the policy walks between them, can fall where either of them
   walks (notebook section 23). The check is one pass: the mix between a cell's centre and its
   corners is again a blend nobody walked.

Every search rollout is one of the step's rollouts, drawn from the seed tree, recorded,
counted, checkpointed and replayed on resume like the others; the search's state is the costs
it has seen (the candidates are drawn again from their seeds).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable

import numpy as np

from f3l_cli.f3l.schema import SearchSettings


class Search:
    """The candidates, their walks and the winners of one step's search."""

    def __init__(self, settings: SearchSettings, points: np.ndarray, parameters: list[tuple[str, ...]],
                 seed_of: Callable[[int], np.random.SeedSequence], *, ranges: np.ndarray,
                 recheck_seed_of: Callable[[int], np.random.SeedSequence]):
        """``seed_of(move)`` draws a move; with ``recheckWithin``, ``recheck_seed_of(p · recheck + r)``
        draws where point p's recheck r walks, inside ``ranges`` ((low, high) per state)."""
        self.settings, self.points, self._seed_of = settings, points, seed_of
        self._ranges, self._recheck_seed_of = ranges, recheck_seed_of
        self.dims = [len(names) for names in parameters]
        spread = settings.spread
        #: each learned unit's half-widths, per parameter (one width for all where spread is a number)
        self._spreads: list[np.ndarray] | float = spread if not isinstance(spread, dict) else [
            np.array([spread[n] for n in names]) for names in parameters]
        self.costs = [[] for _ in range(settings.rollouts)]
        #: with ``checkBetween``, the centres of the cells the points span, and each cell's corners
        self.cells: np.ndarray = np.zeros((0, points.shape[1]))
        self._corners: list[list[int]] = []
        if settings.checkBetween:
            self.cells, self._corners = _cells(ranges, settings.states)
        #: what a cell's centre walks, by slot: the current mix, the hinted mix, corner j's winner
        self._per_cell = 2 + 2 ** sum(lo != hi for lo, hi in ranges)
        #: the walked costs of each cell's slots, cell by cell (`check_slot`)
        self.between: list[list[float]] = [[] for _ in range(self._per_cell * len(self.cells))]

    @property
    def costs(self) -> list[list[float]]:
        """Every candidate's walked costs (a failed walk leaves none), in candidate order."""
        return self._costs

    @costs.setter
    def costs(self, costs: list[list[float]]) -> None:
        self._costs = costs
        # what the first walks of earlier rounds decide, worked out once from these costs
        self._plans: dict[int, list[tuple[int, int]]] = {}  # a focused round's slots
        self._centres: dict[tuple[int, int], tuple[int, int]] = {}  # (point, round): centre, narrowings

    # -- the plan: which candidate each search rollout walks ------------------------------------
    def point(self, candidate: int) -> int:
        return self._slot(candidate)[0]

    def check_slot(self, candidate: int) -> tuple[int, int] | None:
        """(cell, slot) of a check between the points, numbered from ``rollouts`` on, cell by cell:
        slot 0 the current mix, 1 the hinted mix, 2 + j the winner of the cell's corner j; None
        for a move or an incumbent."""
        s = candidate - self.settings.rollouts
        return None if s < 0 else divmod(s, self._per_cell)

    def check_move(self, cell: int, slot: int) -> list[np.ndarray] | None:
        """A check's move from the current mix: none for the current mix, the winner's for a
        corner's, None for the hinted mix (its move is the hints', which the step works out)."""
        if slot == 1:
            return None
        if slot == 0:
            return [np.zeros(g) for g in self.dims]
        return self.residuals(self._winner_at()[self._corners[cell][slot - 2]])

    def _winner_at(self) -> dict[int, int]:
        """Each point's winning candidate (points without a walk have none)."""
        return {self.point(k): k for k, _ in self.winners()}

    def _slot(self, candidate: int) -> tuple[int, int]:
        """(point, move number) of a candidate: point k mod P with move k div P, except in a
        focused later round, whose moves are shared out by its plan (`_plan`)."""
        r = self.settings.round_of(candidate)
        if r == 0 or not self.settings.focus:
            return candidate % len(self.points), candidate // len(self.points)
        return self._plan(r)[candidate - self.settings.round_start(r)]

    def _plan(self, r: int) -> list[tuple[int, int]]:
        """A focused round's (point, move number) per candidate, from the first walks of the rounds
        before it: the even share of its moves and the focused share, in proportion to each point's
        best first walk so far (a point where none walked counts as the worst), each by largest
        remainders; point-local move j is move number start + j at every point (one draw)."""
        if r not in self._plans:
            start, points = self.settings.round_start(r), len(self.points)
            n = self.settings.round_start(r + 1) - start
            best = [self._first_walk(self._best_before(p, r)) for p in range(points)]
            known = [b for b in best if b is not None]
            weights = [b if b is not None else max(known, default=1.0) for b in best]
            focused = round(self.settings.focus * n)
            counts = [e + f for e, f in zip(_shares(n - focused, [1.0] * points), _shares(focused, weights))]
            self._plans[r] = [(p, start + j) for j in range(max(counts)) for p in range(points) if j < counts[p]]
        return self._plans[r]

    def _first_walk(self, candidate: int) -> float | None:
        return self.costs[candidate][0] if self.costs[candidate] else None

    def residuals(self, candidate: int) -> list[np.ndarray]:
        """Each learned unit's move from the current mix: its move number's draw (zeros, the
        incumbent, for the first P candidates); in a later round, drawn narrower around the point's
        best first walk of the earlier rounds (known once they are all told)."""
        point, move = self._slot(candidate)
        if move == 0:
            return [np.zeros(g) for g in self.dims]
        rng = np.random.default_rng(self._seed_of(move))
        r = self.settings.round_of(candidate)
        centre, level = self._centre(point, r)
        width = self.settings.narrowing ** level
        if isinstance(self._spreads, float):
            s = self._spreads * width
            draw = [rng.uniform(-s, s, g) for g in self.dims]
        else:
            draw = [rng.uniform(-s * width, s * width) for s in self._spreads]
        if centre == point:
            return draw
        return [d + c for d, c in zip(draw, self.residuals(centre))]

    def states(self, told: int, candidates: list[int]) -> np.ndarray:
        """Where the search rollouts from the `told`-th on walk these candidates: at their points,
        but a recheck with ``recheckWithin`` at its point's recheck state (`_recheck_state`; the
        rechecks come candidate by candidate, ``recheck`` in a row: `_finalists`), and a check
        between the points at its cell's centre."""
        first, each = self.settings.rollouts, self.settings.recheck
        rows = []
        for t, k in enumerate(candidates, told):
            if (check := self.check_slot(k)) is not None:
                rows.append(self.cells[check[0]])
                continue
            p = self.point(k)
            spread = t >= first and self.settings.recheckWithin
            rows.append(self._recheck_state(p, (t - first) % each) if spread else self.points[p])
        return np.array(rows, dtype=float).reshape(len(candidates), self.points.shape[1])

    def _recheck_state(self, point: int, r: int) -> np.ndarray:
        """Point p's recheck r: drawn within ± recheckWithin of the point per state variable (its own
        seed, so the incumbent and every finalist of the point walk there), clipped to the ranges."""
        rng = np.random.default_rng(self._recheck_seed_of(point * self.settings.recheck + r))
        w = self.settings.recheckWithin
        return np.clip(self.points[point] + rng.uniform(-w, w, self.points.shape[1]),
                       self._ranges[:, 0], self._ranges[:, 1])

    def _centre(self, point: int, r: int) -> tuple[int, int]:
        """The candidate a point's round r draws around, and how many times narrowed: its best
        first walk so far, one narrowing more than the round before; but with ``restart``, where
        the round before did not lower the point's best by that fraction (round 0: below the
        incumbent's walk), the incumbent at the full spread again (climbing has stalled on a
        ridge that does not lead on; fresh wide draws may find another)."""
        if r == 0:
            return point, 0
        if (point, r) not in self._centres:
            best = self._best_before(point, r)
            self._centres[point, r] = best, self._centre(point, r - 1)[1] + 1
            if self.settings.restart:
                before = self._best_before(point, r - 1) if r > 1 else point
                now, then = (self._first_walk(k) for k in (best, before))
                if now is None or (then is not None and now >= (1 - self.settings.restart) * then):
                    self._centres[point, r] = point, 0
        return self._centres[point, r]

    def _best_before(self, point: int, r: int) -> int:
        """The point's candidate with the lowest first walk in the rounds before r (the
        incumbent where none walked)."""
        told = [(self.costs[k][0], k) for k in range(self.settings.round_start(r)) if self.costs[k] and self.point(k) == point]
        return min(told)[1] if told else point

    def _ranked(self, point: int) -> list[tuple[float, int]]:
        """(mean cost, candidate) of the point's candidates that walked, best first."""
        return sorted((float(np.mean(c)), k) for k, c in enumerate(self.costs) if c and self.point(k) == point)

    def _finalists_of(self, point: int) -> list[int]:
        """The point's incumbent (if it walked) and its `finalists` best moves by their first walk,
        in that order: fixed once the first walks are told, so the rechecks already told never
        reorder the ones to come."""
        first = sorted((c[0], k) for k, c in enumerate(self.costs) if c and self.point(k) == point)
        moves = [k for _, k in first if k != point][: self.settings.finalists]
        return [k for _, k in first if k == point] + moves

    def _finalists(self) -> list[int]:
        best = [k for p in range(len(self.points)) for k in self._finalists_of(p)]
        return [k for k in best for _ in range(self.settings.recheck)]

    def _checks(self) -> list[int]:
        """The checks between the points, in walking order: cell by cell, ``checkBetween`` times
        the current mix, the hinted mix and each corner's winning move in turn (a move once,
        where corners share it); only cells with a winning move at a corner (elsewhere the hints
        are the current mix)."""
        winner, first = self._winner_at(), self.settings.rollouts
        out = []
        for c, corners in enumerate(self._corners):
            moves: dict[tuple, int] = {}  # a winning move and its first corner: one slot per move
            for j, p in enumerate(corners):
                if p in winner and self._slot(winner[p])[1]:
                    moves.setdefault(tuple(np.concatenate(self.residuals(winner[p]))), j)
            if moves:
                slots = [0, 1] + [2 + j for j in moves.values()]
                out += [first + c * self._per_cell + j for _ in range(self.settings.checkBetween) for j in slots]
        return out

    def schedule(self, told: int) -> list[int]:
        """The candidates of the search rollouts from the `told`-th on, as far as they are known:
        a round's first walks once the rounds before it are told, the rechecks once every first
        walk is told, the checks between the points once every recheck is (they walk the winners'
        hints)."""
        first = self.settings.rollouts
        if told < first:
            return list(range(told, min(first, self.settings.round_start(self.settings.round_of(told) + 1))))
        rechecks = self._finalists()
        if told < first + len(rechecks):
            return rechecks[told - first:]
        return self._checks()[told - first - len(rechecks):]

    @property
    def size(self) -> int:
        """The most rollouts the search takes: its first walks, all the rechecks and checks."""
        return self.settings.most_walks(self._ranges)

    def total(self, told: int) -> int | None:
        """How many rollouts the search takes (None until its first walks are all told, and with
        ``checkBetween`` until its rechecks are)."""
        first = self.settings.rollouts
        if told < first:
            return None
        rechecked = first + len(self._finalists())
        if not self.settings.checkBetween:
            return rechecked
        return None if told < rechecked else rechecked + len(self._checks())

    # -- results ---------------------------------------------------------------------------------
    def tell(self, candidate: int, cost: float | None) -> None:
        if cost is not None:
            check = self.check_slot(candidate)
            walks = self.costs[candidate] if check is None else self.between[candidate - self.settings.rollouts]
            walks.append(float(cost))

    def between_winners(self) -> list[tuple[int, int, float]]:
        """(cell, slot, mean cost) of each checked cell where another walk than the hinted mix's
        had the lowest mean cost (the hinted mix wins ties; a cell whose hinted mix did not walk
        keeps it): that walk becomes a hint at the cell's centre."""
        out = []
        for c in range(len(self.cells)):
            slots = self.between[c * self._per_cell:(c + 1) * self._per_cell]
            if not slots[1]:
                continue
            means = [(float(np.mean(w)), j) for j, w in enumerate(slots) if w]
            best = min(means, key=lambda m: (m[0], m[1] != 1))
            if best[1] != 1:
                out.append((c, best[1], best[0]))
        return out

    def winners(self) -> list[tuple[int, float]]:
        """(candidate, mean cost) of each point that had a walk: the lowest mean cost there, among
        its rechecked candidates when there are rechecks, unless it is a move within the margin
        of the incumbent (then the incumbent)."""
        out = []
        for p in range(len(self.points)):
            ranked = self._ranked(p)
            if self.settings.recheck:
                final = set(self._finalists_of(p))
                ranked = [(c, k) for c, k in ranked if k in final]
            if not ranked:
                continue
            cost, best = ranked[0]
            incumbent = [c for c, k in ranked if k == p]
            if incumbent and cost >= (1 - self.settings.margin) * incumbent[0]:
                cost, best = incumbent[0], p
            out.append((best, cost))
        return out


def _cells(ranges: np.ndarray, n: int) -> tuple[np.ndarray, list[list[int]]]:
    """The centres of the cells that a grid of n points per free state variable spans (a pinned
    state stays at its value), in the grid's product order, and each cell's corners (indices of
    the grid's points)."""
    free = [lo != hi for lo, hi in ranges]
    axes = [lo + (np.arange(n - 1) + 0.5) * (hi - lo) / (n - 1) if f else np.array([lo])
            for (lo, hi), f in zip(ranges, free)]
    shape = [n if f else 1 for f in free]
    centres, corners = [], []
    for index in itertools.product(*(range(len(a)) for a in axes)):
        centres.append([a[i] for a, i in zip(axes, index)])
        around = itertools.product(*((i, i + 1) if f else (i,) for i, f in zip(index, free)))
        corners.append([int(np.ravel_multi_index(c, shape)) for c in around])
    return np.array(centres, dtype=float).reshape(-1, len(ranges)), corners


def _shares(n: int, weights: list[float]) -> list[int]:
    """n split in proportion to the weights by largest remainders (ties to the lower index)."""
    total = sum(weights)
    quotas = [n * w / total for w in weights] if total > 0 else [n / len(weights)] * len(weights)
    counts = [int(q) for q in quotas]
    for i in sorted(range(len(weights)), key=lambda i: (counts[i] - quotas[i], i))[: n - sum(counts)]:
        counts[i] += 1
    return counts
