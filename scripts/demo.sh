#!/usr/bin/env bash
# The main job of `make demo`: the robot-shaped F3L structure (Figs. 5.9-5.12) learned and
# evaluated against its baseline, one DARwIn-OP episode on a slope, and a short chapter-3 run.
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
f3l=.venv/bin/f3l
out=runs/demo
mkdir -p "$out"

echo "== 1. F3L: learn the robot-shaped structure (8 steps, mutual and partial learning)" >&2
run=$($f3l run learning_structures/synthetic_robot.yaml --out "$out")
echo "== 2. evaluate the learned mix against the baseline on a 9x9 slope grid" >&2
$f3l evaluate "$run" --out "$run/report" > /dev/null
echo "== 3. DARwIn-OP, default gait (no learning): 40 s onto a 0.06 rad uphill slope, where it falls" >&2
$f3l walk --s-frontal -0.06 --fade 25 --hold 15 --plot "$out/walk.png" --record "$out/walk.mcap" \
  --json "$out/walk.json" > /dev/null
echo "== 4. CrKR vs CrKR++ on the triangular wave (thesis chapter 3)" >&2
$f3l bench crkr --problem triangular --rollouts 900 --split none --split 300 --repeats 2 \
  --json "$out/bench_triangular.json" --plots "$out/bench" > /dev/null

echo "Results:"
echo "  run directory       $run"
echo "  evaluation report   $run/report/report.html"
echo "  robot episode       $out/walk.json, $out/walk.png, $out/walk.mcap (open in Foxglove)"
echo "  chapter-3 figures   $out/bench/"
