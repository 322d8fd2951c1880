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
    # [10] 100 samples in 5.1 and 6.1, 60 in 5.2 and 6.2 (were 240 and 160): the hints carry the
    # omni steps' change, their curves moved within their noise [6, 8, 9], and the run must fit
    # two hours. In every omni step standardized costs up to 1000 are accepted (was 10) [9].
    settings: {varianceMultiplier: 6, kernelStdDev: 0.06, samplesToStop: 100, testStates: 3,
               maximumCostStandardized: 1000}
    # [10] On the uphill rows frontalA's lean walks straight up at a few cells and falls at the
    # others, and where it is cancelled the other primitives' 1-3 deg still make the robot fall
    # where the defaults turn round and walk down without a fall [9]. So every omni unit starts
    # from a hint at every cell of the rows s_frontal = -0.16 ... 0: on the rows -0.16, -0.12
    # and -0.08 minus what frontalA, frontalB, lateralA and lateralB give there (omniA and omniB
    # here, omniC and omniD in 6.1), which makes the mix the defaults, except at the four cells
    # where the lean fell in at most one of four nudged training walks [9]: (-0.12, 0), (-0.08,
    # -0.04), (-0.08, 0), (-0.08, +0.04); zero there and on the rows -0.04 and 0. Kernels of
    # 0.02 and hints at cost 0.0005, so that each cell keeps its own value [9].
    units: {omniA: {kernelStdDev: 0.02}, omniB: {kernelStdDev: 0.02}}
    hints:
      omniA:
        - {state: {s_frontal: -0.16, s_lateral: -0.16}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.12}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.08}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.04}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.00}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.04}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.08}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.12}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.16}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.16}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.12}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.08}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.04}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.00}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.04}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.08}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.12}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.16}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.16}, parameters: {O_hPitch: 28.28, O_kPitch: 6.94, O_aPitch: 5.68}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.12}, parameters: {O_hPitch: 28.28, O_kPitch: 6.94, O_aPitch: 5.68}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.08}, parameters: {O_hPitch: 28.28, O_kPitch: 6.94, O_aPitch: 5.68}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.04}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.00}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.04}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.08}, parameters: {O_hPitch: 28.28, O_kPitch: 6.94, O_aPitch: 5.68}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.12}, parameters: {O_hPitch: 28.28, O_kPitch: 6.94, O_aPitch: 5.68}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.16}, parameters: {O_hPitch: 28.28, O_kPitch: 6.94, O_aPitch: 5.68}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.16}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.12}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.04}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.00}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.04}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.12}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.16}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.16}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.12}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.04}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.00}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.04}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.08}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.12}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.16}, parameters: {O_hPitch: 0, O_kPitch: 0, O_aPitch: 0}, cost: 0.0005}
      omniB:
        - {state: {s_frontal: -0.16, s_lateral: -0.16}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.12}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.08}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.04}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.00}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.04}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.08}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.12}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.16}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.16}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.12}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.08}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.04}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.00}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.04}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.08}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.12}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.16}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.16}, parameters: {A_flexHip: -1.64, A_flexKnee: 0.47}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.12}, parameters: {A_flexHip: -1.64, A_flexKnee: 0.47}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.08}, parameters: {A_flexHip: -1.64, A_flexKnee: 0.47}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.04}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.00}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.04}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.08}, parameters: {A_flexHip: -1.64, A_flexKnee: 0.47}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.12}, parameters: {A_flexHip: -1.64, A_flexKnee: 0.47}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.16}, parameters: {A_flexHip: -1.64, A_flexKnee: 0.47}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.16}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.12}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.08}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.04}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.00}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.04}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.08}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.12}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.16}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.16}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.12}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.08}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.04}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.00}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.04}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.08}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.12}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.16}, parameters: {A_flexHip: 0, A_flexKnee: 0}, cost: 0.0005}
  "5.2":
    after: ["5.1"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 3.5, kernelStdDev: 0.06, samplesToStop: 60, testStates: 3,
               maximumCostStandardized: 1000}
    units: {omniA: {kernelStdDev: 0.02}, omniB: {kernelStdDev: 0.02}}
  "6.1":
    after: ["5.2"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 6, kernelStdDev: 0.06, samplesToStop: 100, testStates: 3,
               maximumCostStandardized: 1000}
    # [10] omniC and omniD: the hints of 5.1's comment (minus lateralA and lateralB).
    units: {omniC: {kernelStdDev: 0.02}, omniD: {kernelStdDev: 0.02}}
    hints:
      omniC:
        - {state: {s_frontal: -0.16, s_lateral: -0.16}, parameters: {C_left_hPitch: 1.05, C_left_kPitch: 1.63, C_right_hPitch: 0.83, C_right_kPitch: 0.06, O_aRoll: -0.30}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.12}, parameters: {C_left_hPitch: 0.72, C_left_kPitch: 2.32, C_right_hPitch: 0.38, C_right_kPitch: 0.28, O_aRoll: -0.78}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.08}, parameters: {C_left_hPitch: 0.40, C_left_kPitch: 1.72, C_right_hPitch: -0.01, C_right_kPitch: 0.38, O_aRoll: -1.10}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.04}, parameters: {C_left_hPitch: 0.66, C_left_kPitch: 0.37, C_right_hPitch: -0.23, C_right_kPitch: 0.27, O_aRoll: -1.34}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.00}, parameters: {C_left_hPitch: 0.97, C_left_kPitch: -0.55, C_right_hPitch: -0.31, C_right_kPitch: 0.16, O_aRoll: -1.59}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.04}, parameters: {C_left_hPitch: 1.14, C_left_kPitch: -0.56, C_right_hPitch: -0.02, C_right_kPitch: 0.43, O_aRoll: -1.62}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.08}, parameters: {C_left_hPitch: 1.64, C_left_kPitch: 0.08, C_right_hPitch: 0.52, C_right_kPitch: 1.11, O_aRoll: -1.37}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.12}, parameters: {C_left_hPitch: 2.16, C_left_kPitch: 0.71, C_right_hPitch: 0.94, C_right_kPitch: 1.49, O_aRoll: -1.06}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.16}, parameters: {C_left_hPitch: 1.98, C_left_kPitch: 0.74, C_right_hPitch: 1.00, C_right_kPitch: 1.19, O_aRoll: -0.77}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.16}, parameters: {C_left_hPitch: 1.05, C_left_kPitch: 1.63, C_right_hPitch: 0.83, C_right_kPitch: 0.06, O_aRoll: -0.30}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.12}, parameters: {C_left_hPitch: 0.72, C_left_kPitch: 2.32, C_right_hPitch: 0.38, C_right_kPitch: 0.28, O_aRoll: -0.78}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.08}, parameters: {C_left_hPitch: 0.40, C_left_kPitch: 1.72, C_right_hPitch: -0.01, C_right_kPitch: 0.38, O_aRoll: -1.10}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.04}, parameters: {C_left_hPitch: 0.66, C_left_kPitch: 0.37, C_right_hPitch: -0.23, C_right_kPitch: 0.27, O_aRoll: -1.34}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.00}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.04}, parameters: {C_left_hPitch: 1.14, C_left_kPitch: -0.56, C_right_hPitch: -0.02, C_right_kPitch: 0.43, O_aRoll: -1.62}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.08}, parameters: {C_left_hPitch: 1.64, C_left_kPitch: 0.08, C_right_hPitch: 0.52, C_right_kPitch: 1.11, O_aRoll: -1.37}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.12}, parameters: {C_left_hPitch: 2.16, C_left_kPitch: 0.71, C_right_hPitch: 0.94, C_right_kPitch: 1.49, O_aRoll: -1.06}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.16}, parameters: {C_left_hPitch: 1.98, C_left_kPitch: 0.74, C_right_hPitch: 1.00, C_right_kPitch: 1.19, O_aRoll: -0.77}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.16}, parameters: {C_left_hPitch: 1.05, C_left_kPitch: 1.63, C_right_hPitch: 0.83, C_right_kPitch: 0.06, O_aRoll: -0.30}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.12}, parameters: {C_left_hPitch: 0.72, C_left_kPitch: 2.32, C_right_hPitch: 0.38, C_right_kPitch: 0.28, O_aRoll: -0.78}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.08}, parameters: {C_left_hPitch: 0.40, C_left_kPitch: 1.72, C_right_hPitch: -0.01, C_right_kPitch: 0.38, O_aRoll: -1.10}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.04}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.00}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.04}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.08}, parameters: {C_left_hPitch: 1.64, C_left_kPitch: 0.08, C_right_hPitch: 0.52, C_right_kPitch: 1.11, O_aRoll: -1.37}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.12}, parameters: {C_left_hPitch: 2.16, C_left_kPitch: 0.71, C_right_hPitch: 0.94, C_right_kPitch: 1.49, O_aRoll: -1.06}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.16}, parameters: {C_left_hPitch: 1.98, C_left_kPitch: 0.74, C_right_hPitch: 1.00, C_right_kPitch: 1.19, O_aRoll: -0.77}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.16}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.12}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.08}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.04}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.00}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.04}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.08}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.12}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.16}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.16}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.12}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.08}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.04}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.00}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.04}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.08}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.12}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.16}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0, C_right_kPitch: 0, O_aRoll: 0}, cost: 0.0005}
      omniD:
        - {state: {s_frontal: -0.16, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.26, A_balancingRight: -0.25}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.50, A_balancingRight: -0.46}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.91, A_balancingRight: -0.53}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: -0.04}, parameters: {A_balancingLeft: -1.71, A_balancingRight: -0.61}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.00}, parameters: {A_balancingLeft: -2.58, A_balancingRight: -0.77}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.04}, parameters: {A_balancingLeft: -2.54, A_balancingRight: -0.53}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.08}, parameters: {A_balancingLeft: -1.61, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.12}, parameters: {A_balancingLeft: -0.68, A_balancingRight: 0.24}, cost: 0.0005}
        - {state: {s_frontal: -0.16, s_lateral: +0.16}, parameters: {A_balancingLeft: -0.14, A_balancingRight: 0.20}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.26, A_balancingRight: -0.25}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.50, A_balancingRight: -0.46}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.91, A_balancingRight: -0.53}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: -0.04}, parameters: {A_balancingLeft: -1.71, A_balancingRight: -0.61}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.00}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.04}, parameters: {A_balancingLeft: -2.54, A_balancingRight: -0.53}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.08}, parameters: {A_balancingLeft: -1.61, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.12}, parameters: {A_balancingLeft: -0.68, A_balancingRight: 0.24}, cost: 0.0005}
        - {state: {s_frontal: -0.12, s_lateral: +0.16}, parameters: {A_balancingLeft: -0.14, A_balancingRight: 0.20}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.26, A_balancingRight: -0.25}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.50, A_balancingRight: -0.46}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.91, A_balancingRight: -0.53}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: -0.04}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.00}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.04}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.08}, parameters: {A_balancingLeft: -1.61, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.12}, parameters: {A_balancingLeft: -0.68, A_balancingRight: 0.24}, cost: 0.0005}
        - {state: {s_frontal: -0.08, s_lateral: +0.16}, parameters: {A_balancingLeft: -0.14, A_balancingRight: 0.20}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.16}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.12}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.08}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: -0.04}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.00}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.04}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.08}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.12}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: -0.04, s_lateral: +0.16}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.16}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.12}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.08}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: -0.04}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.00}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.04}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.08}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.12}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
        - {state: {s_frontal: +0.00, s_lateral: +0.16}, parameters: {A_balancingLeft: 0, A_balancingRight: 0}, cost: 0.0005}
  "6.2":
    after: ["6.1"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 3, kernelStdDev: 0.06, samplesToStop: 60, testStates: 3,
               maximumCostStandardized: 1000}
    units: {omniC: {kernelStdDev: 0.02}, omniD: {kernelStdDev: 0.02}}
