# The thesis' learning structure for DARwIn-OP walking on slopes (section 5.3.5, Figs. 5.9-5.12)
# with the settings of Appendix B, unscaled. This is the real thing: ~64,000 accepted rollouts of
# 100 simulated seconds each; it takes days on 2 cores. For a quick look, scale it down, e.g.
#   f3l run learning_structures/darwin_slopes.yaml --workers 2 --set steps.1.settings.samplesToStop=90 ...
# or run learning_structures/synthetic_robot.yaml (the same structure on a fast synthetic task).
#
#   gamma_walkSlope = (gamma_frontal + (omniA || omniB)) || (gamma_lateral + (omniC || omniD))
#
# The thesis gives no state ranges; its evaluation grids reach +-0.16 rad, so the steps train a
# little wider, on +-0.18. Steps 1-4 train on one slope (the other pinned at 0), steps 5-6 on both.
# samplesToStop of steps 6.1 and 6.2 is unreadable in Appendix B; 9900 is used, as for 5.1/5.2.
name: darwin-slopes
seed: 1
task: {performer: darwin_slopes, options: {fade_s: 67, hold_s: 33}}
states: [s_frontal, s_lateral]
parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee,
             C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch,
             O_aRoll, A_balancingLeft, A_balancingRight]
defaults:                       # Appendix B, shared by all steps
  maximumCost: 1.804
  maximumCostStandardized: 10
  lambda: 150
  minimumVariance: 0.25
  kernelMultiplier: 1
  agingFactor: 2.5e-5
  maxAdmissibleDistanceToUseStandardizePool: 0.4
  lambdaForStandardizedCosts: 25
  numberTryoutsConsideredWhenStandardizing: 9
  rolloutsPerRun: 900
  kernelStdDev: 0.05
  standardizePoolSize: 300
  checkpointEvery: 10          # rollouts are expensive: checkpoint often
  testEvery: 90                # as Fig. 5.16: the policy's mean cost every 90 rollouts
  testStates: 5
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
    learn: [frontalA]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: 0}
    settings: {varianceMultiplier: 25, samplesToStop: 7200}
  "2":
    after: ["1"]
    learn: [frontalB]
    fixed: [frontalA]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: 0}
    settings: {varianceMultiplier: 15, samplesToStop: 7200}
  "3":
    learn: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 25, samplesToStop: 9900}
  "4":
    after: ["3"]
    learn: [lateralB]
    fixed: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 12, samplesToStop: 5400}
  "5.1":
    after: ["2", "4"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 15, kernelStdDev: 0.06, standardizePoolSize: 450, samplesToStop: 9900}
  "5.2":
    after: ["5.1"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 9, kernelStdDev: 0.06, standardizePoolSize: 450, samplesToStop: 9900}
  "6.1":
    after: ["5.2"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 15, kernelStdDev: 0.06, standardizePoolSize: 450, samplesToStop: 9900}
  "6.2":
    after: ["6.1"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 7.5, kernelStdDev: 0.06, standardizePoolSize: 450, samplesToStop: 9900}
