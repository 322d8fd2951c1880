# The comparison for synthetic_robot.yaml: one CrKR++ unit learning all 12 parameters from both
# slopes at once (no structure). Settings: Appendix B's shared ones with the same 1/10 scaling,
# and those of the 2-state steps (5.1) of the structure: varianceMultiplier 15, kernelStdDev 0.06,
# standardizePoolSize 45. samplesToStop 7920 is the structure's total (720+720+990+540+4*990);
# the benchmark (benchmarks/structure_vs_flat.py) instead caps both at the same rollout budget.
name: synthetic-robot-flat
seed: 1
task: {performer: synthetic_robot}
defaults:
  maximumCost: 1.804
  maximumCostStandardized: 10
  lambda: 150
  minimumVariance: 0.25
  kernelMultiplier: 1
  agingFactor: 2.5e-4
  maxAdmissibleDistanceToUseStandardizePool: 0.4
  lambdaForStandardizedCosts: 25
  numberTryoutsConsideredWhenStandardizing: 9
  rolloutsPerRun: 90
  checkpointEvery: 90
  testEvery: 90
primitives:
  walkSlope:
    states: [s_frontal, s_lateral]
    parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee,
                 C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch,
                 O_aRoll, A_balancingLeft, A_balancingRight]
steps:
  "1":
    learn: [walkSlope]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 15, kernelStdDev: 0.06, standardizePoolSize: 45, samplesToStop: 7920}
