# The robot's learning structure (thesis section 5.3.5, Figs. 5.9-5.12) on the synthetic
# robot-shaped task, so it runs in well under a minute.
#
#   gamma_walkSlope = (gamma_frontal + (omniA || omniB)) || (gamma_lateral + (omniC || omniD))
#
# which is what the default combining function (oplus) computes from the eight primitives.
# Settings are Appendix B's, with the count-based ones scaled by 1/10 so it runs fast:
# samplesToStop, rolloutsPerRun and standardizePoolSize divided by 10, agingFactor (which
# multiplies the sample count) multiplied by 10. Everything else is as in the thesis.
# The state ranges are not given in the thesis; its evaluation grids reach +-0.16 rad, so the
# steps train a little wider, on +-0.18. Steps 1-4 train on one slope (the other pinned at 0);
# steps 5-6 on both. The last two samplesToStop values are unreadable in the source: 9900 (here
# 990) is used, as for 5.1 and 5.2.
name: synthetic-robot
seed: 1
task: {performer: synthetic_robot}
states: [s_frontal, s_lateral]
parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee,
             C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch,
             O_aRoll, A_balancingLeft, A_balancingRight]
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
  kernelStdDev: 0.05
  standardizePoolSize: 30
  checkpointEvery: 90
  testEvery: 90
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
    settings: {varianceMultiplier: 25, samplesToStop: 720}
  "2":
    after: ["1"]
    learn: [frontalB]
    fixed: [frontalA]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: 0}
    settings: {varianceMultiplier: 15, samplesToStop: 720}
  "3":
    learn: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 25, samplesToStop: 990}
  "4":
    after: ["3"]
    learn: [lateralB]
    fixed: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 12, samplesToStop: 540}
  "5.1":
    after: ["2", "4"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 15, kernelStdDev: 0.06, standardizePoolSize: 45, samplesToStop: 990}
  "5.2":
    after: ["5.1"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 9, kernelStdDev: 0.06, standardizePoolSize: 45, samplesToStop: 990}
  "6.1":
    after: ["5.2"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 15, kernelStdDev: 0.06, standardizePoolSize: 45, samplesToStop: 990}
  "6.2":
    after: ["6.1"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 7.5, kernelStdDev: 0.06, standardizePoolSize: 45, samplesToStop: 990}
