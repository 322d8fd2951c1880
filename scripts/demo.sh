#!/usr/bin/env bash
# The main job of `make demo`: the DARwIn-OP on MuJoCo with its default gait against the policy
# darwin_slopes_mujoco.yaml learned by itself (learning_structures/policies/darwin_slopes_mujoco.npz),
# on the steepest uphill and a steep lateral slope, under the 0.5 deg of servo and IMU noise it
# was trained and judged with; then the robot-shaped F3L structure learned and evaluated on the
# synthetic task, and a short chapter-3 run.
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
f3l=.venv/bin/f3l
out=runs/demo
policy=learning_structures/policies/darwin_slopes_mujoco.npz
mkdir -p "$out"

echo "== 1. DARwIn-OP (MuJoCo, 0.5 deg servo and IMU noise): defaults vs the learned policy, the thesis' episode (67 s fade + 33 s hold)" >&2
walk() {  # name, slope options: both walks of one slope, plot side by side, JSON, MCAP of the policy's walk
  local name=$1; shift
  $f3l walk --policy "$policy" --compare --servo-noise 0.0087 --imu-noise 0.0087 --noise-seed 1 "$@" --plot "$out/$name.png" --json "$out/$name.json" \
    --record "$out/$name.mcap" > /dev/null 2> "$out/$name.log"
}
walk uphill --s-frontal -0.16 &
walk lateral --s-lateral 0.16 &
wait
for name in uphill lateral; do
  .venv/bin/python - "$out/$name.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
def line(s):
    return f"cost {s['cost']:.3f}, {'fell at %.0f s' % s['fall_time'] if s['fell'] else 'no fall'}, {s['distance_forward']:.2f} m forward, heading error {s['final_heading_error_deg']:+.0f} deg"
print(f"   slope ({d['s_frontal']:+.2f}, {d['s_lateral']:+.2f}): defaults {line(d['defaults'])}", file=sys.stderr)
print(f"   {'':20}learned  {line(d)}", file=sys.stderr)
EOF
done
echo "== 2. F3L: learn the robot-shaped structure on the synthetic task (8 steps, mutual and partial learning)" >&2
run=$($f3l run learning_structures/synthetic_robot.yaml --out "$out")
echo "== 3. evaluate the learned mix against the task's defaults on a 9x9 slope grid" >&2
$f3l evaluate "$run" --out "$run/report" > /dev/null
echo "== 4. CrKR vs CrKR++ on the triangular wave (thesis chapter 3)" >&2
$f3l bench crkr --problem triangular --rollouts 900 --split none --split 300 --repeats 2 \
  --json "$out/bench_triangular.json" --plots "$out/bench" > /dev/null

echo "Results:"
echo "  robot, uphill       $out/uphill.png (both walks), $out/uphill.json, $out/uphill.mcap (open in Foxglove)"
echo "  robot, lateral      $out/lateral.png, $out/lateral.json, $out/lateral.mcap"
echo "  run directory       $run"
echo "  evaluation report   $run/report/report.html"
echo "  chapter-3 figures   $out/bench/"
