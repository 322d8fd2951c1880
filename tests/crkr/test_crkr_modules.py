"""The engine's modules (issue 28): each small and naming its job; every learner implements the
one interface (`Unit`) instead of borrowing another learner's methods; expansions have one
stored form, the same in a unit's saved state, a peer's and a stored primitive."""

import ast
import inspect
from pathlib import Path

import numpy as np
import pytest

import f3l_cli.crkr
from f3l_cli.crkr import (
    LEARNERS,
    Baseline,
    CCmaEsSettings,
    CRepsSettings,
    Expansion,
    GaussianKernel,
    Unit,
    UnitSettings,
    unit_from_state_dict,
)
from f3l_cli.crkr.expansions import expansions_from_arrays
from f3l_cli.errors import StoredFileError
from f3l_cli.f3l.primitive import Primitive

ENGINE = Path(f3l_cli.crkr.__file__).parent
MODULES = sorted(ENGINE.glob("*.py"))
SETTINGS = {"crkr++": UnitSettings(numberStateVariables=2, numberMetaParameters=3, rolloutsPerRun=8),
            "crkr": UnitSettings(numberStateVariables=2, numberMetaParameters=3),
            "creps": CRepsSettings(numberStateVariables=2, numberMetaParameters=3, windowSize=10, updateEvery=5),
            "ccmaes": CCmaEsSettings(numberStateVariables=2, numberMetaParameters=3, populationSize=6)}


@pytest.mark.parametrize("path", MODULES, ids=[p.stem for p in MODULES])
def test_an_engine_module_is_at_most_400_lines_and_names_its_job(path):
    text = path.read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 400
    assert ast.get_docstring(ast.parse(text)), f"{path.name} has no module docstring"


@pytest.mark.parametrize("kind", sorted(LEARNERS))
def test_a_learner_implements_the_interface_and_borrows_no_method(kind):
    cls = LEARNERS[kind]
    assert issubclass(cls, Unit) and not inspect.isabstract(cls)
    for klass in cls.__mro__:
        for name, value in vars(klass).items():
            func = getattr(value, "__func__", value)
            if inspect.isfunction(func):
                assert func.__qualname__.split(".")[0] == klass.__name__, f"{klass.__name__}.{name} is borrowed"


def _trained(kind, baseline=None):
    unit = LEARNERS[kind](SETTINGS[kind], seed=1, baseline=baseline)
    rng = np.random.default_rng(2)
    for _ in range(12):
        s = rng.uniform(-1, 1, 2)
        unit.train(s, unit.sample(s), float(1 + rng.uniform()))
    return unit


@pytest.mark.parametrize("kind", sorted(LEARNERS))
def test_expansions_are_stored_alike_by_units_peers_and_primitives(kind):
    start = Expansion(GaussianKernel(0.5, 1.0), np.array([[0.1, 0.2], [-0.3, 0.4]]), np.arange(6.0).reshape(2, 3))
    unit = _trained(kind, Baseline((start,), n_samples=4))
    arrays, meta = unit.state_dict()
    restored = expansions_from_arrays(arrays, meta["expansion_kernels"])
    assert len(restored) == 1
    np.testing.assert_array_equal(restored[0].weights, start.weights)
    again = unit_from_state_dict(arrays, meta)
    S = np.array([[0.0, 0.5], [0.3, -0.2]])
    np.testing.assert_array_equal(again.mean(S), unit.mean(S))
    primitive = Primitive("p", ("a", "b"), ("x", "y", "z"), unit.baseline())
    p_arrays, p_meta = primitive.arrays()
    stored = expansions_from_arrays(p_arrays, p_meta["kernels"], (2, 3), "primitive p")
    np.testing.assert_array_equal(Baseline(stored).mean(S), unit.baseline().mean(S))
    assert {k for k in arrays if k.startswith("expansion")} <= set(p_arrays)


def test_a_damaged_stored_expansion_is_named():
    kernel = GaussianKernel(0.5, 1.0).to_dict()
    arrays = {"expansion0_centres": np.zeros((2, 2)), "expansion0_weights": np.zeros((3, 1))}
    with pytest.raises(StoredFileError, match="primitive q: damaged .*2 centres give 2 kernel values"):
        expansions_from_arrays(arrays, [kernel], (2, 1), "primitive q")
    with pytest.raises(StoredFileError, match="expansion0_weights is missing"):
        expansions_from_arrays({"expansion0_centres": np.zeros((2, 2))}, [kernel], (2, 1), "primitive q")
