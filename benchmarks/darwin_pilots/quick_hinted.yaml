# The thesis' learning structure for DARwIn-OP walking on slopes (section 5.3.5, Figs. 5.9-5.12),
# scaled to finish in under 2 hours with --workers 2 on this project's 2-core machine:
#
#   f3l run learning_structures/darwin_slopes_quick.yaml --workers 2
#
#   gamma_walkSlope = (gamma_frontal + (omniA || omniB)) || (gamma_lateral + (omniC || omniD))
#
# The same eight primitives and eight steps as darwin_slopes.yaml (partial learning in steps 2
# and 4, mutual learning in 5.x and 6.x, 5.2 and 6.2 learning from 5.1's and 6.1's baselines),
# with the changes below; each is measured in docs/darwin_learning.md (experiment numbers in
# brackets). The frontal and lateral chains are independent, so they run side by side.
name: darwin-slopes-quick
seed: 1
task:
  performer: darwin_slopes
  options:
    # [3] 50 s episodes with the thesis' proportions (a 33.5 s fade, 16.5 s hold): half the
    # thesis' time per rollout; with straight-walking gaits their costs match the 100 s ones.
    fade_s: 33.5
    hold_s: 16.5
    # [0] the cost of a 50 s walk on the 100 s scale, and a fall costs 2 more than its walk:
    # every fall ranks behind every walk, later falls before earlier ones.
    normalized_cost: true
    fall_penalty: 2.0
evaluation:
  # judged as the thesis does: its 67 s + 33 s episode on the 9x9 grid over +-0.16 rad
  options: {fade_s: 67, hold_s: 33}
  grid: {s_frontal: "-0.16:0.16:9", s_lateral: "-0.16:0.16:9"}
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
  # [0] accepts a walk of any quality and a fall late enough (walk cost < 2); rejects early falls.
  maximumCost: 4.0
  # [5] rounds of 40 (thesis 900): several rounds per step, each one a step of the policy.
  rolloutsPerRun: 40
  # [5] the pool must fill within a step, or standardization never acts (thesis 300 / 450).
  standardizePoolSize: 30
  # the thesis' 2.5e-5 scaled by its sample counts (~7200) over ours (~450)
  agingFactor: 4.0e-4
  batchSize: 2
  checkpointEvery: 10
  testEvery: 80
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
    # [4] uphill needs the hip flexed 20-35 deg more than the defaults; CrKR++ from zero never
    # went that way in the budget [5], so frontalA starts from hints: the best walking gaits of
    # the scan (benchmarks/darwin_scan.py, experiment 4), trusted (cost 0.002), then refined.
    # Downhill needs nothing (the defaults cost 0.09-0.10 there): the range stops at +0.02; it
    # reaches -0.20 so that -0.16, the grid's steepest row, is not at its edge [5].
    # 314 new samples + the 6 hints = 8 full rounds of 40: the step ends on a round's update,
    # the policy its last test walked (320 closed a 6-sample round at the finish, untested).
    learn: [frontalA]
    ranges: {s_frontal: [-0.20, 0.02], s_lateral: 0}
    settings: {varianceMultiplier: 16, samplesToStop: 314}
    hints:
      frontalA:
        - {state: {s_frontal: -0.16}, parameters: {O_hPitch: -35, O_kPitch: -5, O_aPitch: 2}, cost: 0.002}
        - {state: {s_frontal: -0.12}, parameters: {O_hPitch: -35, O_kPitch: 0, O_aPitch: -1}, cost: 0.002}
        - {state: {s_frontal: -0.08}, parameters: {O_hPitch: -27, O_kPitch: -5, O_aPitch: -4}, cost: 0.002}
        - {state: {s_frontal: -0.04}, parameters: {O_hPitch: -20, O_kPitch: -5, O_aPitch: -4}, cost: 0.002}
        - {state: {s_frontal: 0.0}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: 0.04}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
  "2":
    after: ["1"]
    learn: [frontalB]
    fixed: [frontalA]
    ranges: {s_frontal: [-0.20, 0.02], s_lateral: 0}
    settings: {varianceMultiplier: 6, samplesToStop: 160}
  "3":
    learn: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 9, samplesToStop: 240}
  "4":
    after: ["3"]
    learn: [lateralB]
    fixed: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 4, samplesToStop: 160}
  "5.1":
    after: ["2", "4"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 6, kernelStdDev: 0.06, samplesToStop: 240, testStates: 3}
    # [7] On the uphill diagonals no scanned gait walks up (every walking one turns round), and
    # frontalA's hip lean, learned at s_lateral = 0, makes the robot fall there: omniA starts from
    # hints that cancel frontalA's change where, in the training episode, the full change falls and
    # none of it does not (the values: minus frontalA at that s_frontal, as step 1 learns it), and
    # from zero hints (keep frontalA) on the uphill column, the cells where the full change walks
    # and the rows s_frontal = -0.04 and 0, so that the cancelling does not spread there through
    # the kernel (26 hints; 150 x 0.002 regularizes them as in step 1).
    hints:
      omniA:
        - {state: {s_frontal: -0.16, s_lateral: -0.16}, parameters: {O_hPitch: 38.1, O_kPitch: 7.1, O_aPitch: 0.6}, cost: 0.002}
        - {state: {s_frontal: -0.16, s_lateral: -0.08}, parameters: {O_hPitch: 38.1, O_kPitch: 7.1, O_aPitch: 0.6}, cost: 0.002}
        - {state: {s_frontal: -0.16, s_lateral: +0.08}, parameters: {O_hPitch: 38.1, O_kPitch: 7.1, O_aPitch: 0.6}, cost: 0.002}
        - {state: {s_frontal: -0.16, s_lateral: +0.16}, parameters: {O_hPitch: 38.1, O_kPitch: 7.1, O_aPitch: 0.6}, cost: 0.002}
        - {state: {s_frontal: -0.12, s_lateral: -0.16}, parameters: {O_hPitch: 37.7, O_kPitch: 6.4, O_aPitch: 3.6}, cost: 0.002}
        - {state: {s_frontal: -0.12, s_lateral: -0.08}, parameters: {O_hPitch: 37.7, O_kPitch: 6.4, O_aPitch: 3.6}, cost: 0.002}
        - {state: {s_frontal: -0.12, s_lateral: +0.08}, parameters: {O_hPitch: 37.7, O_kPitch: 6.4, O_aPitch: 3.6}, cost: 0.002}
        - {state: {s_frontal: -0.12, s_lateral: +0.16}, parameters: {O_hPitch: 37.7, O_kPitch: 6.4, O_aPitch: 3.6}, cost: 0.002}
        - {state: {s_frontal: -0.08, s_lateral: -0.16}, parameters: {O_hPitch: 28.3, O_kPitch: 6.9, O_aPitch: 5.7}, cost: 0.002}
        - {state: {s_frontal: -0.08, s_lateral: +0.16}, parameters: {O_hPitch: 28.3, O_kPitch: 6.9, O_aPitch: 5.7}, cost: 0.002}
        - {state: {s_frontal: -0.16, s_lateral: +0.00}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: -0.12, s_lateral: +0.00}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: -0.08, s_lateral: +0.00}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: -0.08, s_lateral: -0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: -0.08, s_lateral: +0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: -0.04, s_lateral: +0.00}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: -0.04, s_lateral: -0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: -0.04, s_lateral: +0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: -0.04, s_lateral: -0.16}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: -0.04, s_lateral: +0.16}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: 0.00, s_lateral: +0.00}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: 0.00, s_lateral: -0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: 0.00, s_lateral: +0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: 0.00, s_lateral: -0.16}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
        - {state: {s_frontal: 0.00, s_lateral: +0.16}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.002}
  "5.2":
    after: ["5.1"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 3.5, kernelStdDev: 0.06, samplesToStop: 160, testStates: 3}
  "6.1":
    after: ["5.2"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 6, kernelStdDev: 0.06, samplesToStop: 240, testStates: 3}
  "6.2":
    after: ["6.1"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 3, kernelStdDev: 0.06, samplesToStop: 160, testStates: 3}
