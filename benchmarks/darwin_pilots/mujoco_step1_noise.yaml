# Step 1 of the shipped structure (learning_structures/darwin_slopes_mujoco.yaml, run 16) alone,
# to measure which training noise transfers best (issue 24, item 3): the same step walked with
# 0.5 deg of servo and IMU noise (as shipped), without noise, and with 1 deg, each judged under
# the shipped 0.5 deg on a validation set of the frontal line that no other choice looked at
# (seed 4049: not the training seed 1, not the held-out seed 2027):
#
#   f3l run benchmarks/darwin_pilots/mujoco_step1_noise.yaml --workers 2  # (--reuse a run of the shipped structure, if one is at hand)
#   f3l run benchmarks/darwin_pilots/mujoco_step1_noise.yaml --workers 2 \
#     --set task.options.servo_noise=0 --set task.options.imu_noise=0
#   f3l run benchmarks/darwin_pilots/mujoco_step1_noise.yaml --workers 2 \
#     --set task.options.servo_noise=0.0175 --set task.options.imu_noise=0.0175
#   f3l evaluate RUN --random 30 --seed 4049 --repeats 3 --workers 2 \
#     --option servo_noise=0.0087 --option imu_noise=0.0087
#
# Step 1 has no `after` and its seeds come from the root seed and its id, so at 0.5 deg it is
# run 16's step 1 walk for walk (walked afresh on 2026-12-25: the same 2,355 rollouts and curve);
# the other two differ in the noise alone. Step 1 gave the largest drop of any line step (test
# cost 7.67 -> 0.25 in run 16). Results: notebook section 28 (0.5 deg stays; 1 deg fell more).
name: mujoco-step1-noise
seed: 1
task:
  performer: darwin_slopes
  options:
    engine: mujoco
    fade_s: 67
    hold_s: 33
    fall_penalty: 20.0
    controller: {eta_pitch: -0.375}  # -5x the retuned default: a heel-loaded sole turns its toes up
    servo_noise: 0.0087  # 0.5 deg (rad, std per servo target per control step)
    imu_noise: 0.0087    # 0.5 deg on the heading, 0.5 deg/s on its rate
evaluation:
  # the frontal line, where step 1 learns; the validation set is
  # `f3l evaluate RUN --random 30 --seed 4049 --repeats 3` (0.5 deg of noise, given on the command line)
  grid: {s_frontal: "-0.16:0.16:9", s_lateral: "0:0:1"}
states: [s_frontal, s_lateral]
parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee,
             C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch,
             O_aRoll, A_balancingLeft, A_balancingRight]
defaults:
  # Appendix B where the scale allows it: lambda, minimumVariance, kernel, standardization rule.
  lambda: 150
  minimumVariance: 0.25
  kernelMultiplier: 1
  kernelStdDev: 0.05
  maxAdmissibleDistanceToUseStandardizePool: 0.4
  lambdaForStandardizedCosts: 25
  numberTryoutsConsideredWhenStandardizing: 9
  maximumCostStandardized: 10
  # CrKR++ learns from walks that did not fall (a fall costs > 20) and cost below 4
  maximumCost: 4.0
  rolloutsPerRun: 40
  standardizePoolSize: 30
  # the thesis' 2.5e-5 scaled by its samples per step (~7200) over ours (~900)
  agingFactor: 2.0e-4
  batchSize: 2
  checkpointEvery: 10
  testEvery: 240  # a learning-curve point every 240 rollouts (run 15: 120)
  testStates: 5
  testRepeats: 3  # each learning-curve point: 3 noisy walks per test point (one flips on a late fall)
  testPlacement: centres  # the centres of testStates equal parts of each range, not its ends
  sampleRepeats: 3  # each CrKR++ sample: the mean of 3 noisy walks
  confirm: {states: 9, repeats: 3}  # the step keeps its sampling's end or start, whichever walks better
primitives:
  frontalA: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch]}
  frontalB: {states: [s_frontal], parameters: [A_flexHip, A_flexKnee]}
  lateralA: {states: [s_lateral], parameters: [C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch, O_aRoll]}
  lateralB: {states: [s_lateral], parameters: [A_balancingLeft, A_balancingRight]}
  omniA: {states: [s_frontal, s_lateral], parameters: [O_hPitch, O_kPitch, O_aPitch]}
  omniB: {states: [s_frontal, s_lateral], parameters: [A_flexHip, A_flexKnee]}
  omniC: {states: [s_frontal, s_lateral], parameters: [C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch, O_aRoll]}
  omniD: {states: [s_frontal, s_lateral], parameters: [A_balancingLeft, A_balancingRight]}
steps:
  "1":
    # the whole frontal line, as the thesis (its -0.16 end is the grid's steepest row); 9 search
    # points 0.045 apart (the kernel is 0.05 wide), 1,800 first walks of the five frontal
    # parameters in 4 rounds: each round at half the spread around each point's best walk so far,
    # unless its last round lowered that by less than 20 % (then wide around the mix again), and
    # three quarters of a round's walks where the best walks cost most (notebook section 18)
    learn: [frontalA, frontalB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: 0}
    settings:
      varianceMultiplier: 9
      samplesToStop: 100
      search: {rollouts: 1800, rounds: 4, narrowing: 0.5, restart: 0.2, focus: 0.75, states: 9,
               spread: {O_hPitch: 40.0, O_kPitch: 25.0, O_aPitch: 20.0, A_flexHip: 12.0, A_flexKnee: 20.0},
               finalists: 3, recheck: 2, recheckWithin: 0.0225, margin: 0.2, hintCost: 0.0002, checkBetween: 3}
