"""The package's layers point one way (docs/architecture.md): a module imports only from its own
subpackage or from a lower layer, so no two subpackages import each other, and the framework
(`f3l`) can be read, used and tested without run directories, recordings, executors or the
command line. Every import counts, also one inside a function. Inside a subpackage, the
arrows between its modules point one way too: no import circle (module level, inside a function
or under `TYPE_CHECKING`, all alike; only the implicit import of a module's parent package does
not count). Inside the framework, the compiler's passes point one way: a module of a pass imports
from its own pass and earlier ones, never from a later one, and the framework's other modules
(the records and helpers the passes use) import none of the compiler."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "f3l_cli"

# lower number = lower layer; a subpackage (or top-level module) may import its own layer's
# members only when it is the same subpackage
LAYERS = {
    "errors": 0, "__init__": 0,
    "storage": 1,                 # atomic writes, npz + JSON, versioned headers
    "recording": 2, "crkr": 2,    # a generic MCAP layer; the algorithm
    "sim": 3,                     # the robot simulation (its telemetry is an MCAP recording)
    "tasks": 4,                   # the task protocol, one rollout, the tasks
    "f3l": 5, "execution": 5,
    "runs": 6,                    # run directories, the runner, the run's recording
    "bench": 6,                   # the benchmarks' code: a policy's walks need the framework's Policy
    "reports": 7,
    "commands": 8,
    "cli": 9, "__main__": 10,
}
TYPER_USERS = {"commands", "cli"}

# The compiler's passes in order (f3l_cli/f3l/compiler/): a module of a pass may import from its
# own pass or an earlier one, not from a later one. Before them all come the framework's other
# modules (plan records, schema, YAML source, grid, ...), which import no module of the compiler.
COMPILER = "f3l_cli.f3l.compiler"
PASSES = [
    ("problems", ("problems",)),                   # what every pass reports to
    ("read", ("read",)),                           # --set and --seed applied, the form checked
    ("names", ("task", "names")),                  # the task; states, parameters, primitives, the DAG
    ("settings", ("settings", "space")),           # step and unit settings; ranges, hints, the grid
    ("plan", ("versions", "steps", "assemble")),   # the steps, their versions, the result, the Plan
    ("compile", ("__init__",)),                    # compile_file, compile_source: the passes in order
]


def owner(parts: tuple[str, ...]) -> str:
    """The subpackage (or top-level module) a module path inside f3l_cli belongs to."""
    return parts[0].removesuffix(".py")


def imports(package: Path = PACKAGE) -> list[tuple[str, str, str]]:
    """(importing file, its subpackage, imported module) for every import in the package."""
    out = []
    for path in sorted(package.rglob("*.py")):
        rel = path.relative_to(package).parts
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            elif isinstance(node, ast.ImportFrom):
                raise AssertionError(f"{path}: relative import; write f3l_cli.… in full")
            out += [(str(path.relative_to(package)), owner(rel), n) for n in names]
    return out


def upward(package: Path = PACKAGE) -> list[str]:
    """The imports of the package that reach its own layer (another subpackage) or a higher one."""
    wrong = []
    for path, source, module in imports(package):
        parts = module.split(".")
        if parts[0] != "f3l_cli":
            continue
        target = parts[1] if len(parts) > 1 else "__init__"
        if target != source and LAYERS[target] >= LAYERS[source]:
            wrong.append(f"{path} ({source}, layer {LAYERS[source]}) imports {module} (layer {LAYERS[target]})")
    return wrong


def module_name(path: Path, package: Path = PACKAGE) -> str:
    """f3l_cli.sim.pybullet_sim for .../f3l_cli/sim/pybullet_sim.py; a package by its __init__."""
    parts = ("f3l_cli",) + path.relative_to(package).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def module_imports(package: Path = PACKAGE) -> dict[str, set[str]]:
    """Each module of the package and the package's modules it imports (`from P import m`, m a
    module of P, imports m; a name that is not a module imports P)."""
    paths = {module_name(p, package): p for p in sorted(package.rglob("*.py"))}
    graph: dict[str, set[str]] = {}
    for name, path in paths.items():
        out = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                out |= {a.name for a in node.names if a.name in paths}
            elif isinstance(node, ast.ImportFrom) and node.module:
                for a in node.names:
                    full = f"{node.module}.{a.name}"
                    if full in paths or node.module in paths:
                        out.add(full if full in paths else node.module)
        graph[name] = out - {name}
    return graph


def circles(package: Path = PACKAGE) -> list[list[str]]:
    """The import circles among the modules of one subpackage (its __init__ included), each as
    the modules on it, found as the strongly connected components of the import graph."""
    graph = module_imports(package)

    def room(module: str) -> str:
        return module.split(".")[1] if module.count(".") else ""

    inside = {m: {t for t in ts if room(t) == room(m) and t.count(".") and m.count(".")} for m, ts in graph.items()}
    order, low, stack, found = {}, {}, [], []

    def visit(m: str) -> None:  # Tarjan
        order[m] = low[m] = len(order)
        stack.append(m)
        for t in sorted(inside[m]):
            if t not in order:
                visit(t)
                low[m] = min(low[m], low[t])
            elif t in stack:
                low[m] = min(low[m], order[t])
        if low[m] == order[m]:
            component = []
            while True:
                t = stack.pop()
                component.append(t)
                if t == m:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for m in sorted(inside):
        if m not in order:
            visit(m)
    return found


def pass_rank(module: str) -> int | None:
    """0 for a framework module outside the compiler, 1 + the pass's index for a compiler
    module, None for a module of the compiler that no pass lists (or one outside the framework)."""
    if module != "f3l_cli.f3l" and not module.startswith("f3l_cli.f3l."):
        return None
    if module != COMPILER and not module.startswith(COMPILER + "."):
        return 0
    name = module.removeprefix(COMPILER).removeprefix(".") or "__init__"
    for rank, (_, modules) in enumerate(PASSES, start=1):
        if name in modules:
            return rank
    return None


def later_passes(package: Path = PACKAGE) -> list[str]:
    """The imports inside the framework that reach a later pass of the compiler."""
    wrong = []
    for module, targets in module_imports(package).items():
        rank = pass_rank(module)
        if rank is None:
            continue
        for target in sorted(targets):
            there = pass_rank(target)
            if there is not None and there > rank:
                wrong.append(f"{module} (pass {rank}) imports {target} (pass {there})")
    return wrong


def test_every_compiler_module_has_a_pass():
    modules = [module_name(p) for p in sorted((PACKAGE / "f3l" / "compiler").rglob("*.py"))]
    assert modules, "the compiler's modules moved: update PASSES"
    missing = [m for m in modules if pass_rank(m) is None]
    assert not missing, f"give these a pass in PASSES: {missing}"
    listed = {f"{COMPILER}.{m}" if m != "__init__" else COMPILER for _, ms in PASSES for m in ms}
    assert listed <= set(modules), f"PASSES lists modules that do not exist: {sorted(listed - set(modules))}"


def test_the_compiler_s_passes_point_back():
    wrong = later_passes()
    assert not wrong, "imports of a later pass (move the shared part into an earlier pass):\n" + "\n".join(wrong)


def test_every_module_is_short_and_says_its_job():
    """Each module of the package names its one job in its docstring and has at most 400 lines."""
    for path in sorted(PACKAGE.rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        if path.name == "__init__.py" and not text.strip():
            continue
        assert ast.get_docstring(ast.parse(text)), f"{path}: no module docstring naming its job"
        assert len(text.splitlines()) <= 400, f"{path}: {len(text.splitlines())} lines; split it"


def test_the_check_finds_imports_of_a_later_pass(tmp_path):
    """On a made-up package: the settings pass importing the plan pass (inside a function), and a
    framework record importing a pass, are found; the plan pass importing the names pass, and
    the entry point importing every pass, are not."""
    compiler = tmp_path / "f3l" / "compiler"
    compiler.mkdir(parents=True)
    (tmp_path / "f3l" / "plan.py").write_text("from f3l_cli.f3l.compiler.read import read\n")
    (compiler / "__init__.py").write_text("from f3l_cli.f3l.compiler import read, steps\n")
    (compiler / "read.py").write_text("import f3l_cli.f3l.plan\n")
    (compiler / "names.py").write_text("from f3l_cli.f3l.compiler.read import read\n")
    (compiler / "steps.py").write_text("from f3l_cli.f3l.compiler.names import Names\n")
    (compiler / "settings.py").write_text("def f():\n    from f3l_cli.f3l.compiler import steps\n")
    assert later_passes(tmp_path) == [
        "f3l_cli.f3l.compiler.settings (pass 4) imports f3l_cli.f3l.compiler.steps (pass 5)",
        "f3l_cli.f3l.plan (pass 0) imports f3l_cli.f3l.compiler.read (pass 2)"]


def test_every_subpackage_has_a_layer():
    found = {owner(p.relative_to(PACKAGE).parts) for p in PACKAGE.rglob("*.py")}
    assert found <= set(LAYERS), f"give these a layer in this test: {sorted(found - set(LAYERS))}"


def test_imports_point_down():
    wrong = upward()
    assert not wrong, "imports that run up or sideways:\n" + "\n".join(wrong)


def test_no_import_circle_inside_a_subpackage():
    found = circles()
    assert not found, "import circles (move the shared types into a module of their own):\n" + "\n".join(
        " <-> ".join(c) for c in found)


def test_crkr_imports_only_the_bottom_layer():
    ours = {m.split(".")[1] for _, s, m in imports() if s == "crkr" and m.startswith("f3l_cli.")}
    assert ours <= {"crkr", "errors", "storage"}, ours


def test_only_the_command_line_imports_typer():
    users = {s for _, s, m in imports() if m.split(".")[0] in ("typer", "click")}
    assert users <= TYPER_USERS, sorted(users - TYPER_USERS)


def test_the_check_finds_upward_and_sideways_imports(tmp_path):
    """On a made-up package: an import inside a function that runs up, and one between two
    subpackages of the same layer, are found; one that points down is not."""
    (tmp_path / "f3l").mkdir()
    (tmp_path / "execution").mkdir()
    (tmp_path / "f3l" / "step.py").write_text("import f3l_cli.crkr.unit\n"
                                              "def f():\n    from f3l_cli.runs.rundir import RunDir\n")
    (tmp_path / "execution" / "pool.py").write_text("from f3l_cli.f3l import step\n")
    found = upward(tmp_path)
    assert len(found) == 2
    assert "f3l_cli.runs.rundir" in found[1] and "f3l_cli.f3l" in found[0]


def test_the_check_finds_circles_inside_a_subpackage(tmp_path):
    """On a made-up package: a facade whose factory imports an engine (inside a function) that
    imports the facade's types is a circle; with the types in a module of their own it is not,
    and neither are imports between subpackages or of a package's own __init__."""
    sim = tmp_path / "sim"
    sim.mkdir()
    (sim / "__init__.py").write_text("")
    (sim / "facade.py").write_text("from f3l_cli.sim import readings\ndef open():\n    from f3l_cli.sim.engine import E\n")
    (sim / "engine.py").write_text("from f3l_cli.sim.facade import Sensed\nimport f3l_cli.sim\n")
    (tmp_path / "tasks.py").write_text("import f3l_cli.sim.facade\n")
    assert circles(tmp_path) == [["f3l_cli.sim.engine", "f3l_cli.sim.facade"]]
    (sim / "engine.py").write_text("from f3l_cli.sim.readings import Sensed\nimport f3l_cli.sim\n")
    (sim / "readings.py").write_text("import f3l_cli.tasks\n")
    assert circles(tmp_path) == []
