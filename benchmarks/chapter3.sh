#!/usr/bin/env bash
# The chapter-3 acceptance runs of the README (reports and plots under runs/bench/chapter3/).
set -euo pipefail
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
f3l=${F3L:-.venv/bin/f3l}
out=runs/bench/chapter3
mkdir -p "$out"
$f3l bench crkr --problem triangular --rollouts 12000 --split 300 --repeats 5 --json "$out/triangular_12000.json" --plots "$out/triangular_12000"
$f3l bench crkr --problem bivariate --rollouts 12000 --split 300 --repeats 5 --json "$out/bivariate_12000.json" --plots "$out/bivariate_12000"
for p in landscape triangular bivariate; do
  $f3l bench crkr --problem $p --rollouts 900 --repeats 12 --json "$out/${p}_900.json" --plots "$out/${p}_900"
done
.venv/bin/python benchmarks/crkr_timing.py
