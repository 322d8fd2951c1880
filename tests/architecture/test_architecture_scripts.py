"""The benchmark scripts stand alone: none imports another script (or a `benchmarks` package), and
none puts a folder on `sys.path` to reach the project's code. What two scripts share lives in
`f3l_cli/bench/`, which imports wherever the package is installed (`pip install -e .`), from
any working directory and in a worker process alike."""

import ast
from pathlib import Path

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"
#: scripts that put a folder of optional third-party packages (named on their command line) on sys.path
THIRD_PARTY_FOLDERS = {"research/telemetry_schemas.py"}


def scripts() -> dict[str, ast.Module]:
    return {p.relative_to(BENCHMARKS).as_posix(): ast.parse(p.read_text(encoding="utf-8"))
            for p in sorted(BENCHMARKS.rglob("*.py"))}


def imported(tree: ast.Module) -> set[str]:
    """The top-level names a script imports ("." for a relative import), inside functions too."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            names.add("." if node.level else (node.module or "").split(".")[0])
    return names


def uses_sys_path(tree: ast.Module) -> bool:
    return any(isinstance(n, ast.Attribute) and n.attr == "path" and isinstance(n.value, ast.Name)
               and n.value.id == "sys" for n in ast.walk(tree))


def test_no_script_imports_another():
    others = {p.stem for p in BENCHMARKS.rglob("*.py")} | {"benchmarks", "research", "."}
    wrong = {path: sorted(imported(tree) & others) for path, tree in scripts().items() if imported(tree) & others}
    assert not wrong, f"scripts importing scripts (move what they share into f3l_cli/bench/): {wrong}"


def test_no_script_reaches_the_project_through_sys_path():
    wrong = sorted(path for path, tree in scripts().items() if uses_sys_path(tree) and path not in THIRD_PARTY_FOLDERS)
    assert not wrong, f"scripts editing sys.path (the installed package is importable as it is): {wrong}"
