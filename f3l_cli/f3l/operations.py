"""The F3L operations of section 4.2 as functions on data.

Learning from zero or from baseline builds a unit; branch and merge are manipulations that
learn nothing; mutual and partial learning are how a step runs its mix (see
:mod:`f3l_cli.f3l.step`); hints are trained into a unit before its first rollout.
"""

from __future__ import annotations

import numpy as np

from f3l_cli.crkr import Baseline, Expansion, learner_class
from f3l_cli.errors import StructureError
from f3l_cli.f3l.mix import OPLUS
from f3l_cli.f3l.plan import Learned
from f3l_cli.f3l.primitive import Primitive


def new_unit(learned: Learned, start: Primitive | None, rng: np.random.Generator):
    """Learn from zero (``start`` None) or from baseline (continue ``start``), then add the hints.

    The unit is of the step's learner (CrKR++ unless ``learner:`` says otherwise)."""
    if start is not None and not start.learnable:
        raise StructureError(f"{learned.primitive!r} was merged by {start.combine!r} from primitives "
                             "that read different states or through a user function; it can be fixed "
                             "or evaluated but not learned further (learn it 'from: zero' instead)")
    unit = learner_class(learned.learner)(learned.settings, rng=rng,
                                          baseline=None if start is None else start.baseline)
    if learned.hints is not None:
        unit.train_hints(*learned.hints)
    return unit


def branch(source: Primitive, into: dict[str, tuple[int, ...]], parameters: dict[str, tuple[str, ...]]
           ) -> dict[str, Primitive]:
    """Split a primitive into column groups (or copy it whole); each keeps the source's last round,
    pool and sample count so it can be learned from baseline."""
    out = {}
    for name, cols in into.items():
        if source.baseline is not None:
            b = source.baseline
            idx = list(cols)
            new = Baseline(tuple(e.columns(idx) for e in b.expansions), b.last_states, b.last_costs,
                           b.pool_states, b.pool_costs, b.n_samples)
            out[name] = Primitive(name, source.states, parameters[name], new)
        else:
            # a composite: keep it whole and select the columns on evaluation
            out[name] = Primitive(name, source.states, parameters[name], None, (source,), columns=tuple(cols))
    return out


def merge(sources: list[Primitive], into: str, states: tuple[str, ...], parameters: tuple[str, ...],
          combine: str) -> Primitive:
    """Combine primitives into one.

    ⊕ over primitives that read the same states is exact and stays learnable: the union of their
    kernel blocks, each block's weights placed in the merged parameter columns (zeros elsewhere),
    with the sources' last rounds and pools concatenated and their sample counts added. Anything
    else keeps the parts and the combining function.
    """
    same_states = all(set(p.states) == set(states) and p.learnable for p in sources)
    if combine != OPLUS or not same_states:
        return Primitive(into, states, parameters, None, tuple(sources), combine)
    exps = []
    for p in sources:
        order = [p.states.index(s) for s in states]
        cols = [parameters.index(q) for q in p.parameters]
        for e in p.baseline.expansions:
            weights = np.zeros((e.weights.shape[0], len(parameters)))
            weights[:, cols] = e.weights
            exps.append(Expansion(e.kernel, np.asarray(e.centres)[:, order], weights))

    def stack(key, order_states):
        values = [getattr(p.baseline, key) for p in sources]
        values = [v if not order_states else np.asarray(v)[:, [p.states.index(s) for s in states]]
                  for v, p in zip(values, sources) if v is not None and len(v)]
        return np.concatenate(values) if values else None

    b = Baseline(tuple(exps), stack("last_states", True), stack("last_costs", False),
                 stack("pool_states", True), stack("pool_costs", False),
                 sum(p.baseline.n_samples for p in sources))
    return Primitive(into, states, parameters, b)
