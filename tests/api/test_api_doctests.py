"""The examples in the engine's public docstrings run (`CrKRPlusPlus`, `UnitSettings`, the task
protocol `Task`, `Policy`): the API reference (`make docs`) shows only examples that work."""

import doctest
import importlib

import pytest

NAMES = {"f3l_cli.crkr.unit": "CrKRPlusPlus", "f3l_cli.crkr.settings": "UnitSettings",
         "f3l_cli.tasks.protocol": "Task", "f3l_cli.f3l.policy": "Policy"}


@pytest.mark.parametrize("module", sorted(NAMES))
def test_the_docstring_examples_run(module):
    mod = importlib.import_module(module)
    assert ">>>" in (getattr(mod, NAMES[module]).__doc__ or ""), f"{module}.{NAMES[module]} has no example"
    result = doctest.testmod(mod, optionflags=doctest.ELLIPSIS, report=True)
    assert result.attempted > 0 and result.failed == 0, result
