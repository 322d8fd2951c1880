# Step 3 of run 10's structure (darwin_slopes_mujoco.yaml at 1839f8d) alone, with one change:
# each CrKR++ sample after the search is walked 3 times (`sampleRepeats`) and the unit learns
# from the mean cost. Step 3 has no `after`, and its seeds come from the root seed and its id,
# so its search is run 10's walk for walk and only the samples differ.
#
#   f3l run benchmarks/darwin_pilots/mujoco_step3_sample_repeats.yaml --workers 2
#
# Why: in run 10 step 3's search kept the mix at all 9 points and its 100 single-walk samples
# moved the lateral end into falls (test cost 0.161 -> 2.843, 2 of 15 walks at s_lateral -0.18).
# Notebook section 21.
name: mujoco-step3-sample-repeats
seed: 1
task:
  performer: darwin_slopes
  options:
    engine: mujoco
    fade_s: 67
    hold_s: 33
    fall_penalty: 20.0
    controller:
      eta_pitch: -0.375
    servo_noise: 0.0087
    imu_noise: 0.0087
evaluation:
  grid:
    s_frontal: -0.16:0.16:9
    s_lateral: -0.16:0.16:9
states:
- s_frontal
- s_lateral
parameters:
- O_hPitch
- O_kPitch
- O_aPitch
- A_flexHip
- A_flexKnee
- C_left_hPitch
- C_left_kPitch
- C_right_hPitch
- C_right_kPitch
- O_aRoll
- A_balancingLeft
- A_balancingRight
defaults:
  lambda: 150
  minimumVariance: 0.25
  kernelMultiplier: 1
  kernelStdDev: 0.05
  maxAdmissibleDistanceToUseStandardizePool: 0.4
  lambdaForStandardizedCosts: 25
  numberTryoutsConsideredWhenStandardizing: 9
  maximumCostStandardized: 10
  maximumCost: 4.0
  rolloutsPerRun: 40
  standardizePoolSize: 30
  agingFactor: 0.0002
  batchSize: 2
  checkpointEvery: 10
  testEvery: 120
  testStates: 5
  testRepeats: 3
primitives:
  frontalA:
    states:
    - s_frontal
    parameters:
    - O_hPitch
    - O_kPitch
    - O_aPitch
  frontalB:
    states:
    - s_frontal
    parameters:
    - A_flexHip
    - A_flexKnee
  lateralA:
    states:
    - s_lateral
    parameters:
    - C_left_hPitch
    - C_left_kPitch
    - C_right_hPitch
    - C_right_kPitch
    - O_aRoll
  lateralB:
    states:
    - s_lateral
    parameters:
    - A_balancingLeft
    - A_balancingRight
  omniA:
    states:
    - s_frontal
    - s_lateral
    parameters:
    - O_hPitch
    - O_kPitch
    - O_aPitch
  omniB:
    states:
    - s_frontal
    - s_lateral
    parameters:
    - A_flexHip
    - A_flexKnee
  omniC:
    states:
    - s_frontal
    - s_lateral
    parameters:
    - C_left_hPitch
    - C_left_kPitch
    - C_right_hPitch
    - C_right_kPitch
    - O_aRoll
  omniD:
    states:
    - s_frontal
    - s_lateral
    parameters:
    - A_balancingLeft
    - A_balancingRight
steps:
  '3':
    learn:
    - lateralA
    ranges:
      s_frontal: 0
      s_lateral:
      - -0.18
      - 0.18
    settings:
      varianceMultiplier: 9
      samplesToStop: 100
      search:
        rollouts: 360
        states: 9
        spread: 10.0
        finalists: 3
        recheck: 2
        recheckWithin: 0.0225
        margin: 0.2
        hintCost: 0.002
      sampleRepeats: 3
