# Pilot E: does a gait walk up an uphill diagonal? C-CMA-ES at one cell, (-0.12, +0.12), over the
# frontal and lateral offsets together, from the defaults with a wide search (6 deg per parameter).
#   .venv/bin/f3l run benchmarks/darwin_pilots/e_diagonal_cmaes.yaml --workers 2
name: pilot-diagonal-cmaes
seed: 1
task: {performer: darwin_slopes, options: {fade_s: 33.5, hold_s: 16.5, normalized_cost: true, fall_penalty: 2.0}}
evaluation:
  options: {fade_s: 67, hold_s: 33}
  grid: {s_frontal: "-0.12:-0.12:1", s_lateral: "0.12:0.12:1"}
states: [s_frontal, s_lateral]
parameters: [O_hPitch, O_kPitch, O_aPitch, C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch, O_aRoll]
defaults:
  learner: ccmaes
  ccmaes: {features: linear, initialStdDev: 6.0}
  maximumCost: 4.0
  lambda: 150
  kernelStdDev: 0.05
  batchSize: 2
  checkpointEvery: 10
  testEvery: 50
  testStates: 1
primitives:
  diagonal: {states: [s_frontal, s_lateral], parameters: [O_hPitch, O_kPitch, O_aPitch, C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch, O_aRoll]}
steps:
  "1":
    learn: [diagonal]
    ranges: {s_frontal: -0.12, s_lateral: 0.12}
    settings: {samplesToStop: 300}
