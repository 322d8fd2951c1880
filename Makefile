# The two commands of the README: `make demo` (sets up, runs the main job) and `make test`.
PYTHON ?= python3.11
VENV := .venv
# One BLAS thread: threaded OpenBLAS slows worker processes and makes results irreproducible.
export OPENBLAS_NUM_THREADS := 1
export OMP_NUM_THREADS := 1

$(VENV)/.installed: pyproject.toml
	test -x $(VENV)/bin/python || $(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install -q --upgrade pip
	$(VENV)/bin/python -m pip install -q -e '.[dev,ray]'
	touch $@

.PHONY: setup test test-thorough test-portable lint docs demo bench
setup: $(VENV)/.installed

# One pytest worker per core; a test file stays on one worker (its module fixtures are built once).
PYTEST := $(VENV)/bin/python -m pytest -q -n auto --dist loadfile
test: $(VENV)/.installed
	$(PYTEST)

# The numerics-sensitive tests again with OpenBLAS forced to other kernels (another CPU's rounding):
# a test that holds only on the CPU it was recorded on fails here.
PORTABLE := tests/execution/test_execution_golden.py tests/crkr tests/bench/test_bench_chapter3.py \
	tests/bench/test_bench_peers.py tests/f3l/test_f3l_search.py tests/sim/test_sim_mujoco.py \
	tests/sim/test_sim_pybullet_pinned.py
test-portable: $(VENV)/.installed
	OPENBLAS_CORETYPE=Prescott $(PYTEST) $(PORTABLE)

# The checks the default suite makes once, at more moments, engines and executors (kill/resume, Ray, MuJoCo)
test-thorough: $(VENV)/.installed
	$(PYTEST) -m thorough

# ruff (style, imports, likely bugs) and mypy (types) at the settings in pyproject.toml
lint: $(VENV)/.installed
	$(VENV)/bin/ruff check .
	$(VENV)/bin/mypy

# The API reference of the f3l_cli package from its docstrings (pdoc: it imports the package and reads
# the docstrings and type hints as they are, no configuration) into docs/api/ (git-ignored); any
# warning fails it (-W error). PDOC_ALLOW_EXEC=1: importing mujoco runs glfw's version check in a subprocess.
docs: $(VENV)/.installed
	rm -rf docs/api
	PDOC_ALLOW_EXEC=1 $(VENV)/bin/python -W error -m pdoc f3l_cli -o docs/api

demo: $(VENV)/.installed
	scripts/demo.sh

bench: $(VENV)/.installed
	benchmarks/chapter3.sh
