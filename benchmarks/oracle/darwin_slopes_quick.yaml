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
    # two hours.
    # [12] one round for the whole step (81 hints + 100 samples < 200): the hints are fitted
    # together, not split across rounds of 40 that each undo part of the round before [11].
    settings: {varianceMultiplier: 6, kernelStdDev: 0.06, samplesToStop: 100, testStates: 3, rolloutsPerRun: 200}
    # [11-14] Every cell of the 9x9 grid is set on its own to one gait: on the three uphill rows
    # the gait with the lowest mean cost, a fall costing 2, over four nudged training episodes at
    # the cell and, on the rows -0.16 and -0.12, four or more nudged thesis episodes [13, 14]; of
    # the mix an earlier run of this structure learned (section 8's policy), the defaults, the
    # mix of steps 1-4 (the lean), at (-0.16, 0) eleven lean gaits of a scan, at eleven cells of
    # the rows -0.16 and -0.12 the defaults with other balancing amplitudes [12], at ten the lean
    # with larger ones [13] and at four the lean with the higher side's much larger [14];
    # elsewhere the earlier run's mix, which fell nowhere there. Each omni unit's hint (omniA and
    # omniB here, omniC and omniD in 6.1) is the cell's gait minus what steps 1-4 give there (the
    # values: benchmarks/cell_hints.py). Kernels of 0.02 and hints at cost 1e-5 put every cell
    # within 0.05 deg of its gait in one fit [11]; the hints stay out of the standardization
    # pool, where such cheap costs would refuse every rollout near them [9, 10].
    units: {omniA: {kernelStdDev: 0.02, hintsInStandardizePool: false},
            omniB: {kernelStdDev: 0.02, hintsInStandardizePool: false}}
    hints:
      omniA:
        - {state: {s_frontal: -0.16, s_lateral: -0.16}, parameters: {O_hPitch: 35.15, O_kPitch: 6.39, O_aPitch: 1.15}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.12}, parameters: {O_hPitch: 40.69, O_kPitch: 7.40, O_aPitch: 1.30}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.08}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.04}, parameters: {O_hPitch: 0.00, O_kPitch: 0.00, O_aPitch: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.00}, parameters: {O_hPitch: 0.00, O_kPitch: 0.00, O_aPitch: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.04}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.08}, parameters: {O_hPitch: 38.11, O_kPitch: 7.06, O_aPitch: 0.56}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.12}, parameters: {O_hPitch: 40.77, O_kPitch: 7.22, O_aPitch: 1.40}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.16}, parameters: {O_hPitch: 35.19, O_kPitch: 6.32, O_aPitch: 1.23}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.16}, parameters: {O_hPitch: 35.43, O_kPitch: 6.81, O_aPitch: 3.19}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.12}, parameters: {O_hPitch: 37.31, O_kPitch: 7.00, O_aPitch: 2.86}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.08}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.04}, parameters: {O_hPitch: 0.00, O_kPitch: 0.00, O_aPitch: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.00}, parameters: {O_hPitch: 0.00, O_kPitch: 0.00, O_aPitch: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.04}, parameters: {O_hPitch: 0.00, O_kPitch: 0.00, O_aPitch: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.08}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.12}, parameters: {O_hPitch: 37.73, O_kPitch: 6.36, O_aPitch: 3.61}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.16}, parameters: {O_hPitch: 35.52, O_kPitch: 6.62, O_aPitch: 3.38}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.16}, parameters: {O_hPitch: 21.25, O_kPitch: 4.79, O_aPitch: 3.11}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.12}, parameters: {O_hPitch: 18.58, O_kPitch: 4.11, O_aPitch: 2.31}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.08}, parameters: {O_hPitch: 10.39, O_kPitch: 2.22, O_aPitch: 0.95}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.04}, parameters: {O_hPitch: 0.00, O_kPitch: 0.00, O_aPitch: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.00}, parameters: {O_hPitch: 0.00, O_kPitch: 0.00, O_aPitch: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.04}, parameters: {O_hPitch: 0.00, O_kPitch: 0.00, O_aPitch: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.08}, parameters: {O_hPitch: 28.28, O_kPitch: 6.94, O_aPitch: 5.68}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.12}, parameters: {O_hPitch: 18.90, O_kPitch: 3.43, O_aPitch: 2.69}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.16}, parameters: {O_hPitch: 21.50, O_kPitch: 4.44, O_aPitch: 3.42}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.16}, parameters: {O_hPitch: 5.13, O_kPitch: 1.90, O_aPitch: 0.92}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.12}, parameters: {O_hPitch: 2.17, O_kPitch: 1.36, O_aPitch: 0.33}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.08}, parameters: {O_hPitch: -0.97, O_kPitch: 0.40, O_aPitch: -0.27}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.04}, parameters: {O_hPitch: -1.61, O_kPitch: -0.32, O_aPitch: -0.39}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.00}, parameters: {O_hPitch: -1.12, O_kPitch: -0.80, O_aPitch: -0.26}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.04}, parameters: {O_hPitch: -1.24, O_kPitch: -1.03, O_aPitch: -0.19}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.08}, parameters: {O_hPitch: -0.38, O_kPitch: -0.55, O_aPitch: 0.05}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.12}, parameters: {O_hPitch: 2.80, O_kPitch: 0.64, O_aPitch: 0.70}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.16}, parameters: {O_hPitch: 5.66, O_kPitch: 1.54, O_aPitch: 1.25}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.16}, parameters: {O_hPitch: -1.64, O_kPitch: 0.33, O_aPitch: -0.75}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.12}, parameters: {O_hPitch: -2.08, O_kPitch: 0.41, O_aPitch: -0.82}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.08}, parameters: {O_hPitch: -1.42, O_kPitch: 0.28, O_aPitch: -0.70}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.04}, parameters: {O_hPitch: 0.33, O_kPitch: -0.01, O_aPitch: -0.49}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.00}, parameters: {O_hPitch: 1.51, O_kPitch: -0.34, O_aPitch: -0.34}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.04}, parameters: {O_hPitch: 0.85, O_kPitch: -0.48, O_aPitch: -0.39}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.08}, parameters: {O_hPitch: -0.58, O_kPitch: -0.26, O_aPitch: -0.54}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.12}, parameters: {O_hPitch: -1.16, O_kPitch: 0.08, O_aPitch: -0.62}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.16}, parameters: {O_hPitch: -0.84, O_kPitch: 0.23, O_aPitch: -0.54}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.16}, parameters: {O_hPitch: -1.04, O_kPitch: 0.23, O_aPitch: -1.02}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.12}, parameters: {O_hPitch: -0.15, O_kPitch: 0.53, O_aPitch: -0.98}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.08}, parameters: {O_hPitch: 1.14, O_kPitch: 0.62, O_aPitch: -0.88}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.04}, parameters: {O_hPitch: 2.16, O_kPitch: 0.40, O_aPitch: -0.86}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.00}, parameters: {O_hPitch: 2.66, O_kPitch: 0.16, O_aPitch: -0.81}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.04}, parameters: {O_hPitch: 2.58, O_kPitch: 0.29, O_aPitch: -0.72}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.08}, parameters: {O_hPitch: 1.87, O_kPitch: 0.68, O_aPitch: -0.75}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.12}, parameters: {O_hPitch: 0.68, O_kPitch: 0.82, O_aPitch: -0.92}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.16}, parameters: {O_hPitch: -0.32, O_kPitch: 0.55, O_aPitch: -0.97}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.16}, parameters: {O_hPitch: 0.40, O_kPitch: 0.45, O_aPitch: -0.94}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.12}, parameters: {O_hPitch: 1.18, O_kPitch: 0.66, O_aPitch: -1.17}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.08}, parameters: {O_hPitch: 1.85, O_kPitch: 0.74, O_aPitch: -1.45}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.04}, parameters: {O_hPitch: 2.08, O_kPitch: 0.67, O_aPitch: -1.70}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.00}, parameters: {O_hPitch: 2.09, O_kPitch: 0.60, O_aPitch: -1.67}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.04}, parameters: {O_hPitch: 2.14, O_kPitch: 0.75, O_aPitch: -1.39}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.08}, parameters: {O_hPitch: 2.04, O_kPitch: 1.11, O_aPitch: -1.15}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.12}, parameters: {O_hPitch: 1.49, O_kPitch: 1.30, O_aPitch: -1.08}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.16}, parameters: {O_hPitch: 0.72, O_kPitch: 1.07, O_aPitch: -0.95}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.16}, parameters: {O_hPitch: 0.70, O_kPitch: 0.45, O_aPitch: -0.94}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.12}, parameters: {O_hPitch: 1.11, O_kPitch: 0.55, O_aPitch: -1.42}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.08}, parameters: {O_hPitch: 1.35, O_kPitch: 0.68, O_aPitch: -1.98}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.04}, parameters: {O_hPitch: 1.36, O_kPitch: 0.80, O_aPitch: -2.41}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.00}, parameters: {O_hPitch: 1.22, O_kPitch: 0.82, O_aPitch: -2.40}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.04}, parameters: {O_hPitch: 1.12, O_kPitch: 0.83, O_aPitch: -2.01}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.08}, parameters: {O_hPitch: 1.10, O_kPitch: 1.00, O_aPitch: -1.58}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.12}, parameters: {O_hPitch: 0.98, O_kPitch: 1.21, O_aPitch: -1.25}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.16}, parameters: {O_hPitch: 0.69, O_kPitch: 1.17, O_aPitch: -0.94}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.16}, parameters: {O_hPitch: 0.50, O_kPitch: 0.28, O_aPitch: -0.80}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.12}, parameters: {O_hPitch: 0.66, O_kPitch: 0.33, O_aPitch: -1.30}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.08}, parameters: {O_hPitch: 0.70, O_kPitch: 0.46, O_aPitch: -1.91}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.04}, parameters: {O_hPitch: 0.63, O_kPitch: 0.62, O_aPitch: -2.39}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.00}, parameters: {O_hPitch: 0.48, O_kPitch: 0.65, O_aPitch: -2.46}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.04}, parameters: {O_hPitch: 0.37, O_kPitch: 0.58, O_aPitch: -2.11}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.08}, parameters: {O_hPitch: 0.40, O_kPitch: 0.64, O_aPitch: -1.61}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.12}, parameters: {O_hPitch: 0.47, O_kPitch: 0.87, O_aPitch: -1.16}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.16}, parameters: {O_hPitch: 0.42, O_kPitch: 0.95, O_aPitch: -0.78}, cost: 1e-05}
      omniB:
        - {state: {s_frontal: -0.16, s_lateral: -0.16}, parameters: {A_flexHip: 0.20, A_flexKnee: -0.49}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.12}, parameters: {A_flexHip: 0.16, A_flexKnee: -0.39}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.08}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.04}, parameters: {A_flexHip: 0.00, A_flexKnee: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.00}, parameters: {A_flexHip: 0.00, A_flexKnee: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.04}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.08}, parameters: {A_flexHip: -0.93, A_flexKnee: 1.39}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.12}, parameters: {A_flexHip: -0.68, A_flexKnee: -0.11}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.16}, parameters: {A_flexHip: -0.82, A_flexKnee: -0.26}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.16}, parameters: {A_flexHip: 0.10, A_flexKnee: -0.87}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.12}, parameters: {A_flexHip: 0.04, A_flexKnee: -0.72}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.08}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.04}, parameters: {A_flexHip: 0.00, A_flexKnee: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.00}, parameters: {A_flexHip: 0.00, A_flexKnee: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.04}, parameters: {A_flexHip: 0.00, A_flexKnee: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.08}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.12}, parameters: {A_flexHip: -1.18, A_flexKnee: 1.15}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.16}, parameters: {A_flexHip: -0.88, A_flexKnee: -0.45}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.16}, parameters: {A_flexHip: -0.17, A_flexKnee: -0.92}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.12}, parameters: {A_flexHip: -0.23, A_flexKnee: -0.76}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.08}, parameters: {A_flexHip: -0.12, A_flexKnee: -0.14}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.04}, parameters: {A_flexHip: 0.00, A_flexKnee: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.00}, parameters: {A_flexHip: 0.00, A_flexKnee: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.04}, parameters: {A_flexHip: 0.00, A_flexKnee: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.08}, parameters: {A_flexHip: -1.64, A_flexKnee: 0.47}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.12}, parameters: {A_flexHip: -0.28, A_flexKnee: -0.16}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.16}, parameters: {A_flexHip: -0.62, A_flexKnee: -0.32}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.16}, parameters: {A_flexHip: -0.51, A_flexKnee: -0.54}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.12}, parameters: {A_flexHip: -0.51, A_flexKnee: -0.41}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.08}, parameters: {A_flexHip: -0.28, A_flexKnee: -0.04}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.04}, parameters: {A_flexHip: 0.20, A_flexKnee: 0.32}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.00}, parameters: {A_flexHip: 0.75, A_flexKnee: 0.53}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.04}, parameters: {A_flexHip: 0.95, A_flexKnee: 0.51}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.08}, parameters: {A_flexHip: 0.64, A_flexKnee: 0.33}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.12}, parameters: {A_flexHip: 0.10, A_flexKnee: 0.17}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.16}, parameters: {A_flexHip: -0.26, A_flexKnee: 0.10}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.16}, parameters: {A_flexHip: -0.69, A_flexKnee: -0.10}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.12}, parameters: {A_flexHip: -0.61, A_flexKnee: -0.08}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.08}, parameters: {A_flexHip: -0.32, A_flexKnee: -0.05}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.04}, parameters: {A_flexHip: 0.11, A_flexKnee: 0.05}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.00}, parameters: {A_flexHip: 0.58, A_flexKnee: 0.21}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.04}, parameters: {A_flexHip: 0.81, A_flexKnee: 0.31}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.08}, parameters: {A_flexHip: 0.60, A_flexKnee: 0.33}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.12}, parameters: {A_flexHip: 0.18, A_flexKnee: 0.41}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.16}, parameters: {A_flexHip: -0.08, A_flexKnee: 0.44}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.16}, parameters: {A_flexHip: -0.53, A_flexKnee: 0.04}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.12}, parameters: {A_flexHip: -0.41, A_flexKnee: -0.13}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.08}, parameters: {A_flexHip: -0.15, A_flexKnee: -0.38}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.04}, parameters: {A_flexHip: 0.04, A_flexKnee: -0.47}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.00}, parameters: {A_flexHip: 0.22, A_flexKnee: -0.33}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.04}, parameters: {A_flexHip: 0.38, A_flexKnee: -0.15}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.08}, parameters: {A_flexHip: 0.34, A_flexKnee: 0.03}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.12}, parameters: {A_flexHip: 0.13, A_flexKnee: 0.29}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.16}, parameters: {A_flexHip: 0.00, A_flexKnee: 0.49}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.16}, parameters: {A_flexHip: -0.13, A_flexKnee: -0.15}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.12}, parameters: {A_flexHip: 0.03, A_flexKnee: -0.52}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.08}, parameters: {A_flexHip: 0.19, A_flexKnee: -0.92}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.04}, parameters: {A_flexHip: 0.05, A_flexKnee: -1.07}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.00}, parameters: {A_flexHip: -0.19, A_flexKnee: -0.89}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.04}, parameters: {A_flexHip: -0.14, A_flexKnee: -0.59}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.08}, parameters: {A_flexHip: 0.10, A_flexKnee: -0.29}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.12}, parameters: {A_flexHip: 0.22, A_flexKnee: 0.09}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.16}, parameters: {A_flexHip: 0.22, A_flexKnee: 0.41}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.16}, parameters: {A_flexHip: 0.24, A_flexKnee: -0.43}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.12}, parameters: {A_flexHip: 0.45, A_flexKnee: -0.94}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.08}, parameters: {A_flexHip: 0.51, A_flexKnee: -1.38}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.04}, parameters: {A_flexHip: 0.07, A_flexKnee: -1.44}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.00}, parameters: {A_flexHip: -0.53, A_flexKnee: -1.09}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.04}, parameters: {A_flexHip: -0.59, A_flexKnee: -0.62}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.08}, parameters: {A_flexHip: -0.11, A_flexKnee: -0.24}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.12}, parameters: {A_flexHip: 0.32, A_flexKnee: 0.11}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.16}, parameters: {A_flexHip: 0.45, A_flexKnee: 0.38}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.16}, parameters: {A_flexHip: 0.39, A_flexKnee: -0.52}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.12}, parameters: {A_flexHip: 0.60, A_flexKnee: -1.03}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.08}, parameters: {A_flexHip: 0.58, A_flexKnee: -1.43}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.04}, parameters: {A_flexHip: 0.06, A_flexKnee: -1.40}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.00}, parameters: {A_flexHip: -0.62, A_flexKnee: -0.94}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.04}, parameters: {A_flexHip: -0.75, A_flexKnee: -0.37}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.08}, parameters: {A_flexHip: -0.29, A_flexKnee: -0.01}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.12}, parameters: {A_flexHip: 0.22, A_flexKnee: 0.21}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.16}, parameters: {A_flexHip: 0.41, A_flexKnee: 0.35}, cost: 1e-05}
  "5.2":
    after: ["5.1"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 3.5, kernelStdDev: 0.06, samplesToStop: 60, testStates: 3}
    units: {omniA: {kernelStdDev: 0.02}, omniB: {kernelStdDev: 0.02}}
  "6.1":
    after: ["5.2"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 6, kernelStdDev: 0.06, samplesToStop: 100, testStates: 3, rolloutsPerRun: 200}
    # [11, 12] omniC and omniD: the hints and the one round of 5.1's comments (minus lateralA and
    # lateralB).
    units: {omniC: {kernelStdDev: 0.02, hintsInStandardizePool: false},
            omniD: {kernelStdDev: 0.02, hintsInStandardizePool: false}}
    hints:
      omniC:
        - {state: {s_frontal: -0.16, s_lateral: -0.16}, parameters: {C_left_hPitch: -0.04, C_left_kPitch: 0.82, C_right_hPitch: -0.12, C_right_kPitch: -0.35, O_aRoll: -0.25}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.12}, parameters: {C_left_hPitch: -0.26, C_left_kPitch: 1.01, C_right_hPitch: -0.33, C_right_kPitch: -0.11, O_aRoll: -0.29}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.08}, parameters: {C_left_hPitch: 0.40, C_left_kPitch: 1.72, C_right_hPitch: -0.01, C_right_kPitch: 0.38, O_aRoll: -1.10}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.04}, parameters: {C_left_hPitch: 0.00, C_left_kPitch: 0.00, C_right_hPitch: 0.00, C_right_kPitch: 0.00, O_aRoll: -1.34}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.00}, parameters: {C_left_hPitch: 0.00, C_left_kPitch: 0.00, C_right_hPitch: 0.00, C_right_kPitch: 0.00, O_aRoll: -1.59}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.04}, parameters: {C_left_hPitch: 1.14, C_left_kPitch: -0.56, C_right_hPitch: -0.02, C_right_kPitch: 0.43, O_aRoll: -1.62}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.08}, parameters: {C_left_hPitch: 1.64, C_left_kPitch: 0.08, C_right_hPitch: 0.52, C_right_kPitch: 1.11, O_aRoll: -1.37}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.12}, parameters: {C_left_hPitch: -0.08, C_left_kPitch: 0.62, C_right_hPitch: 0.24, C_right_kPitch: -0.39, O_aRoll: -0.41}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.16}, parameters: {C_left_hPitch: 0.12, C_left_kPitch: 0.49, C_right_hPitch: 0.10, C_right_kPitch: -0.27, O_aRoll: -0.35}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.16}, parameters: {C_left_hPitch: 0.04, C_left_kPitch: 0.76, C_right_hPitch: -0.32, C_right_kPitch: -0.41, O_aRoll: -0.43}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.12}, parameters: {C_left_hPitch: -0.15, C_left_kPitch: 0.81, C_right_hPitch: -0.58, C_right_kPitch: -0.03, O_aRoll: -0.48}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.08}, parameters: {C_left_hPitch: 0.40, C_left_kPitch: 1.72, C_right_hPitch: -0.01, C_right_kPitch: 0.38, O_aRoll: -1.10}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.04}, parameters: {C_left_hPitch: 0.00, C_left_kPitch: 0.00, C_right_hPitch: 0.00, C_right_kPitch: 0.00, O_aRoll: -1.34}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.00}, parameters: {C_left_hPitch: 0.00, C_left_kPitch: 0.00, C_right_hPitch: 0.00, C_right_kPitch: 0.00, O_aRoll: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.04}, parameters: {C_left_hPitch: 0.00, C_left_kPitch: 0.00, C_right_hPitch: 0.00, C_right_kPitch: 0.00, O_aRoll: -1.62}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.08}, parameters: {C_left_hPitch: 1.64, C_left_kPitch: 0.08, C_right_hPitch: 0.52, C_right_kPitch: 1.11, O_aRoll: -1.37}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.12}, parameters: {C_left_hPitch: 2.16, C_left_kPitch: 0.71, C_right_hPitch: 0.94, C_right_kPitch: 1.49, O_aRoll: -1.06}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.16}, parameters: {C_left_hPitch: 0.07, C_left_kPitch: 0.38, C_right_hPitch: 0.03, C_right_kPitch: -0.59, O_aRoll: -0.44}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.16}, parameters: {C_left_hPitch: 0.09, C_left_kPitch: 0.46, C_right_hPitch: -0.50, C_right_kPitch: -0.25, O_aRoll: -0.44}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.12}, parameters: {C_left_hPitch: 0.08, C_left_kPitch: 0.32, C_right_hPitch: -0.79, C_right_kPitch: 0.19, O_aRoll: -0.45}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.08}, parameters: {C_left_hPitch: -0.00, C_left_kPitch: 0.11, C_right_hPitch: -0.91, C_right_kPitch: 0.87, O_aRoll: -0.31}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.04}, parameters: {C_left_hPitch: 0.00, C_left_kPitch: 0.00, C_right_hPitch: 0.00, C_right_kPitch: 0.00, O_aRoll: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.00}, parameters: {C_left_hPitch: 0.00, C_left_kPitch: 0.00, C_right_hPitch: 0.00, C_right_kPitch: 0.00, O_aRoll: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.04}, parameters: {C_left_hPitch: 0.00, C_left_kPitch: 0.00, C_right_hPitch: 0.00, C_right_kPitch: 0.00, O_aRoll: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.08}, parameters: {C_left_hPitch: 1.64, C_left_kPitch: 0.08, C_right_hPitch: 0.52, C_right_kPitch: 1.11, O_aRoll: -1.37}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.12}, parameters: {C_left_hPitch: -0.22, C_left_kPitch: 0.54, C_right_hPitch: -0.27, C_right_kPitch: -0.80, O_aRoll: -0.59}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.16}, parameters: {C_left_hPitch: 0.07, C_left_kPitch: 0.21, C_right_hPitch: -0.26, C_right_kPitch: -0.78, O_aRoll: -0.44}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.16}, parameters: {C_left_hPitch: 0.13, C_left_kPitch: 0.13, C_right_hPitch: -0.55, C_right_kPitch: -0.01, O_aRoll: -0.18}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.12}, parameters: {C_left_hPitch: 0.38, C_left_kPitch: -0.18, C_right_hPitch: -0.86, C_right_kPitch: 0.37, O_aRoll: -0.15}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.08}, parameters: {C_left_hPitch: 0.54, C_left_kPitch: -0.33, C_right_hPitch: -0.93, C_right_kPitch: 0.85, O_aRoll: -0.05}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.04}, parameters: {C_left_hPitch: 0.37, C_left_kPitch: -0.01, C_right_hPitch: -0.69, C_right_kPitch: 1.13, O_aRoll: -0.14}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.00}, parameters: {C_left_hPitch: -0.06, C_left_kPitch: 0.62, C_right_hPitch: -0.43, C_right_kPitch: 0.98, O_aRoll: -0.46}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.04}, parameters: {C_left_hPitch: -0.34, C_left_kPitch: 1.12, C_right_hPitch: -0.44, C_right_kPitch: 0.45, O_aRoll: -0.74}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.08}, parameters: {C_left_hPitch: -0.25, C_left_kPitch: 1.14, C_right_hPitch: -0.62, C_right_kPitch: -0.21, O_aRoll: -0.75}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.12}, parameters: {C_left_hPitch: 0.03, C_left_kPitch: 0.71, C_right_hPitch: -0.68, C_right_kPitch: -0.63, O_aRoll: -0.60}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.16}, parameters: {C_left_hPitch: 0.20, C_left_kPitch: 0.24, C_right_hPitch: -0.55, C_right_kPitch: -0.66, O_aRoll: -0.40}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.16}, parameters: {C_left_hPitch: 0.09, C_left_kPitch: -0.13, C_right_hPitch: -0.50, C_right_kPitch: 0.13, O_aRoll: 0.18}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.12}, parameters: {C_left_hPitch: 0.54, C_left_kPitch: -0.58, C_right_hPitch: -0.88, C_right_kPitch: 0.33, O_aRoll: 0.23}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.08}, parameters: {C_left_hPitch: 0.92, C_left_kPitch: -0.69, C_right_hPitch: -0.95, C_right_kPitch: 0.48, O_aRoll: 0.24}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.04}, parameters: {C_left_hPitch: 0.86, C_left_kPitch: -0.14, C_right_hPitch: -0.66, C_right_kPitch: 0.53, O_aRoll: 0.03}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.00}, parameters: {C_left_hPitch: 0.46, C_left_kPitch: 0.76, C_right_hPitch: -0.40, C_right_kPitch: 0.50, O_aRoll: -0.35}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.04}, parameters: {C_left_hPitch: 0.20, C_left_kPitch: 1.47, C_right_hPitch: -0.48, C_right_kPitch: 0.29, O_aRoll: -0.61}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.08}, parameters: {C_left_hPitch: 0.28, C_left_kPitch: 1.58, C_right_hPitch: -0.73, C_right_kPitch: -0.08, O_aRoll: -0.61}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.12}, parameters: {C_left_hPitch: 0.46, C_left_kPitch: 1.09, C_right_hPitch: -0.79, C_right_kPitch: -0.38, O_aRoll: -0.50}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.16}, parameters: {C_left_hPitch: 0.45, C_left_kPitch: 0.45, C_right_hPitch: -0.64, C_right_kPitch: -0.40, O_aRoll: -0.35}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.16}, parameters: {C_left_hPitch: -0.14, C_left_kPitch: -0.33, C_right_hPitch: -0.53, C_right_kPitch: 0.11, O_aRoll: 0.35}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.12}, parameters: {C_left_hPitch: 0.29, C_left_kPitch: -0.87, C_right_hPitch: -0.94, C_right_kPitch: 0.10, O_aRoll: 0.37}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.08}, parameters: {C_left_hPitch: 0.70, C_left_kPitch: -0.97, C_right_hPitch: -1.00, C_right_kPitch: -0.05, O_aRoll: 0.33}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.04}, parameters: {C_left_hPitch: 0.74, C_left_kPitch: -0.31, C_right_hPitch: -0.64, C_right_kPitch: -0.13, O_aRoll: 0.16}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.00}, parameters: {C_left_hPitch: 0.54, C_left_kPitch: 0.74, C_right_hPitch: -0.33, C_right_kPitch: -0.00, O_aRoll: -0.06}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.04}, parameters: {C_left_hPitch: 0.51, C_left_kPitch: 1.59, C_right_hPitch: -0.41, C_right_kPitch: 0.10, O_aRoll: -0.18}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.08}, parameters: {C_left_hPitch: 0.70, C_left_kPitch: 1.82, C_right_hPitch: -0.66, C_right_kPitch: -0.05, O_aRoll: -0.21}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.12}, parameters: {C_left_hPitch: 0.80, C_left_kPitch: 1.36, C_right_hPitch: -0.72, C_right_kPitch: -0.25, O_aRoll: -0.25}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.16}, parameters: {C_left_hPitch: 0.61, C_left_kPitch: 0.65, C_right_hPitch: -0.56, C_right_kPitch: -0.26, O_aRoll: -0.26}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.16}, parameters: {C_left_hPitch: -0.47, C_left_kPitch: -0.50, C_right_hPitch: -0.70, C_right_kPitch: 0.00, O_aRoll: 0.19}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.12}, parameters: {C_left_hPitch: -0.30, C_left_kPitch: -1.02, C_right_hPitch: -1.11, C_right_kPitch: -0.22, O_aRoll: 0.16}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.08}, parameters: {C_left_hPitch: -0.07, C_left_kPitch: -1.14, C_right_hPitch: -1.08, C_right_kPitch: -0.54, O_aRoll: 0.13}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.04}, parameters: {C_left_hPitch: 0.02, C_left_kPitch: -0.56, C_right_hPitch: -0.66, C_right_kPitch: -0.62, O_aRoll: 0.10}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.00}, parameters: {C_left_hPitch: 0.14, C_left_kPitch: 0.37, C_right_hPitch: -0.35, C_right_kPitch: -0.31, O_aRoll: 0.11}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.04}, parameters: {C_left_hPitch: 0.50, C_left_kPitch: 1.18, C_right_hPitch: -0.42, C_right_kPitch: 0.00, O_aRoll: 0.18}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.08}, parameters: {C_left_hPitch: 0.89, C_left_kPitch: 1.51, C_right_hPitch: -0.65, C_right_kPitch: -0.04, O_aRoll: 0.16}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.12}, parameters: {C_left_hPitch: 0.93, C_left_kPitch: 1.26, C_right_hPitch: -0.68, C_right_kPitch: -0.24, O_aRoll: -0.01}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.16}, parameters: {C_left_hPitch: 0.60, C_left_kPitch: 0.68, C_right_hPitch: -0.49, C_right_kPitch: -0.27, O_aRoll: -0.14}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.16}, parameters: {C_left_hPitch: -0.67, C_left_kPitch: -0.54, C_right_hPitch: -0.94, C_right_kPitch: -0.10, O_aRoll: -0.13}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.12}, parameters: {C_left_hPitch: -0.77, C_left_kPitch: -0.95, C_right_hPitch: -1.35, C_right_kPitch: -0.43, O_aRoll: -0.21}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.08}, parameters: {C_left_hPitch: -0.80, C_left_kPitch: -1.06, C_right_hPitch: -1.26, C_right_kPitch: -0.81, O_aRoll: -0.17}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.04}, parameters: {C_left_hPitch: -0.71, C_left_kPitch: -0.72, C_right_hPitch: -0.80, C_right_kPitch: -0.86, O_aRoll: -0.05}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.00}, parameters: {C_left_hPitch: -0.27, C_left_kPitch: -0.17, C_right_hPitch: -0.48, C_right_kPitch: -0.46, O_aRoll: 0.11}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.04}, parameters: {C_left_hPitch: 0.47, C_left_kPitch: 0.34, C_right_hPitch: -0.52, C_right_kPitch: -0.06, O_aRoll: 0.26}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.08}, parameters: {C_left_hPitch: 1.01, C_left_kPitch: 0.70, C_right_hPitch: -0.70, C_right_kPitch: -0.05, O_aRoll: 0.23}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.12}, parameters: {C_left_hPitch: 0.95, C_left_kPitch: 0.75, C_right_hPitch: -0.70, C_right_kPitch: -0.23, O_aRoll: 0.02}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.16}, parameters: {C_left_hPitch: 0.50, C_left_kPitch: 0.51, C_right_hPitch: -0.47, C_right_kPitch: -0.26, O_aRoll: -0.13}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.16}, parameters: {C_left_hPitch: -0.60, C_left_kPitch: -0.41, C_right_hPitch: -1.02, C_right_kPitch: -0.14, O_aRoll: -0.35}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.12}, parameters: {C_left_hPitch: -0.82, C_left_kPitch: -0.63, C_right_hPitch: -1.41, C_right_kPitch: -0.44, O_aRoll: -0.44}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.08}, parameters: {C_left_hPitch: -0.98, C_left_kPitch: -0.68, C_right_hPitch: -1.32, C_right_kPitch: -0.77, O_aRoll: -0.33}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.04}, parameters: {C_left_hPitch: -0.89, C_left_kPitch: -0.59, C_right_hPitch: -0.89, C_right_kPitch: -0.81, O_aRoll: -0.11}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.00}, parameters: {C_left_hPitch: -0.33, C_left_kPitch: -0.49, C_right_hPitch: -0.58, C_right_kPitch: -0.47, O_aRoll: 0.10}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.04}, parameters: {C_left_hPitch: 0.51, C_left_kPitch: -0.37, C_right_hPitch: -0.56, C_right_kPitch: -0.11, O_aRoll: 0.22}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.08}, parameters: {C_left_hPitch: 0.99, C_left_kPitch: -0.10, C_right_hPitch: -0.66, C_right_kPitch: -0.05, O_aRoll: 0.12}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.12}, parameters: {C_left_hPitch: 0.83, C_left_kPitch: 0.16, C_right_hPitch: -0.65, C_right_kPitch: -0.16, O_aRoll: -0.09}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.16}, parameters: {C_left_hPitch: 0.36, C_left_kPitch: 0.24, C_right_hPitch: -0.45, C_right_kPitch: -0.17, O_aRoll: -0.21}, cost: 1e-05}
      omniD:
        - {state: {s_frontal: -0.16, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.35, A_balancingRight: 0.21}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.58, A_balancingRight: 0.19}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.91, A_balancingRight: -0.53}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: -0.04}, parameters: {A_balancingLeft: 0.29, A_balancingRight: 21.39}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.00}, parameters: {A_balancingLeft: 11.42, A_balancingRight: 9.23}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.04}, parameters: {A_balancingLeft: -2.54, A_balancingRight: -0.53}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.08}, parameters: {A_balancingLeft: -5.61, A_balancingRight: 4.00}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.12}, parameters: {A_balancingLeft: -0.66, A_balancingRight: -0.02}, cost: 1e-05}
        - {state: {s_frontal: -0.16, s_lateral: +0.16}, parameters: {A_balancingLeft: -0.55, A_balancingRight: 0.17}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.50, A_balancingRight: 0.22}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.85, A_balancingRight: 0.19}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.91, A_balancingRight: 3.47}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: -0.04}, parameters: {A_balancingLeft: 0.29, A_balancingRight: 17.39}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.00}, parameters: {A_balancingLeft: 0.00, A_balancingRight: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.04}, parameters: {A_balancingLeft: 11.46, A_balancingRight: 5.47}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.08}, parameters: {A_balancingLeft: -1.61, A_balancingRight: 4.00}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.12}, parameters: {A_balancingLeft: -0.68, A_balancingRight: 0.24}, cost: 1e-05}
        - {state: {s_frontal: -0.12, s_lateral: +0.16}, parameters: {A_balancingLeft: -0.85, A_balancingRight: 0.16}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.53, A_balancingRight: 0.17}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.91, A_balancingRight: 0.12}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.08}, parameters: {A_balancingLeft: -1.29, A_balancingRight: -0.15}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: -0.04}, parameters: {A_balancingLeft: 0.00, A_balancingRight: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.00}, parameters: {A_balancingLeft: 0.00, A_balancingRight: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.04}, parameters: {A_balancingLeft: 0.00, A_balancingRight: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.08}, parameters: {A_balancingLeft: -1.61, A_balancingRight: 0.00}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.12}, parameters: {A_balancingLeft: -1.06, A_balancingRight: 0.02}, cost: 1e-05}
        - {state: {s_frontal: -0.08, s_lateral: +0.16}, parameters: {A_balancingLeft: -0.94, A_balancingRight: 0.16}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.41, A_balancingRight: 0.10}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.72, A_balancingRight: 0.09}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.08}, parameters: {A_balancingLeft: -1.12, A_balancingRight: -0.16}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: -0.04}, parameters: {A_balancingLeft: -1.55, A_balancingRight: -0.70}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.00}, parameters: {A_balancingLeft: -1.71, A_balancingRight: -1.03}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.04}, parameters: {A_balancingLeft: -1.42, A_balancingRight: -0.69}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.08}, parameters: {A_balancingLeft: -0.98, A_balancingRight: 0.02}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.12}, parameters: {A_balancingLeft: -0.81, A_balancingRight: 0.41}, cost: 1e-05}
        - {state: {s_frontal: -0.04, s_lateral: +0.16}, parameters: {A_balancingLeft: -0.79, A_balancingRight: 0.31}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.25, A_balancingRight: 0.04}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.45, A_balancingRight: 0.09}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.74, A_balancingRight: -0.10}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: -0.04}, parameters: {A_balancingLeft: -1.13, A_balancingRight: -0.55}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.00}, parameters: {A_balancingLeft: -1.35, A_balancingRight: -0.70}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.04}, parameters: {A_balancingLeft: -1.14, A_balancingRight: -0.13}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.08}, parameters: {A_balancingLeft: -0.74, A_balancingRight: 0.67}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.12}, parameters: {A_balancingLeft: -0.57, A_balancingRight: 0.91}, cost: 1e-05}
        - {state: {s_frontal: +0.00, s_lateral: +0.16}, parameters: {A_balancingLeft: -0.57, A_balancingRight: 0.58}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.20, A_balancingRight: 0.01}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.34, A_balancingRight: 0.08}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.44, A_balancingRight: -0.09}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: -0.04}, parameters: {A_balancingLeft: -0.62, A_balancingRight: -0.45}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.00}, parameters: {A_balancingLeft: -0.83, A_balancingRight: -0.48}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.04}, parameters: {A_balancingLeft: -0.82, A_balancingRight: 0.14}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.08}, parameters: {A_balancingLeft: -0.60, A_balancingRight: 0.91}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.12}, parameters: {A_balancingLeft: -0.40, A_balancingRight: 1.14}, cost: 1e-05}
        - {state: {s_frontal: +0.04, s_lateral: +0.16}, parameters: {A_balancingLeft: -0.30, A_balancingRight: 0.79}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.31, A_balancingRight: 0.06}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.46, A_balancingRight: 0.09}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.44, A_balancingRight: -0.10}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: -0.04}, parameters: {A_balancingLeft: -0.42, A_balancingRight: -0.42}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.00}, parameters: {A_balancingLeft: -0.54, A_balancingRight: -0.46}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.04}, parameters: {A_balancingLeft: -0.60, A_balancingRight: 0.01}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.08}, parameters: {A_balancingLeft: -0.41, A_balancingRight: 0.67}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.12}, parameters: {A_balancingLeft: -0.11, A_balancingRight: 0.98}, cost: 1e-05}
        - {state: {s_frontal: +0.08, s_lateral: +0.16}, parameters: {A_balancingLeft: 0.08, A_balancingRight: 0.82}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.38, A_balancingRight: 0.17}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.58, A_balancingRight: 0.18}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.62, A_balancingRight: -0.03}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: -0.04}, parameters: {A_balancingLeft: -0.60, A_balancingRight: -0.30}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.00}, parameters: {A_balancingLeft: -0.63, A_balancingRight: -0.37}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.04}, parameters: {A_balancingLeft: -0.54, A_balancingRight: -0.12}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.08}, parameters: {A_balancingLeft: -0.19, A_balancingRight: 0.33}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.12}, parameters: {A_balancingLeft: 0.20, A_balancingRight: 0.69}, cost: 1e-05}
        - {state: {s_frontal: +0.12, s_lateral: +0.16}, parameters: {A_balancingLeft: 0.37, A_balancingRight: 0.72}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.16}, parameters: {A_balancingLeft: -0.28, A_balancingRight: 0.24}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.12}, parameters: {A_balancingLeft: -0.47, A_balancingRight: 0.23}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.08}, parameters: {A_balancingLeft: -0.64, A_balancingRight: 0.07}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: -0.04}, parameters: {A_balancingLeft: -0.76, A_balancingRight: -0.06}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.00}, parameters: {A_balancingLeft: -0.79, A_balancingRight: -0.07}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.04}, parameters: {A_balancingLeft: -0.57, A_balancingRight: 0.02}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.08}, parameters: {A_balancingLeft: -0.13, A_balancingRight: 0.22}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.12}, parameters: {A_balancingLeft: 0.25, A_balancingRight: 0.49}, cost: 1e-05}
        - {state: {s_frontal: +0.16, s_lateral: +0.16}, parameters: {A_balancingLeft: 0.37, A_balancingRight: 0.58}, cost: 1e-05}
  "6.2":
    after: ["6.1"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 3, kernelStdDev: 0.06, samplesToStop: 60, testStates: 3}
    units: {omniC: {kernelStdDev: 0.02}, omniD: {kernelStdDev: 0.02}}
