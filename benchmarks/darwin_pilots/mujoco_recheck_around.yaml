# The levelling-ankle pilot (mujoco_levelling_ankle.yaml, run 8) with one change: each search's
# rechecks walk at states drawn around their point (`recheckWithin`, half the spacing of the
# step's search points: 0.0225 on the lines of steps 1-4, 0.045 in 5.1 and 6.1), the point's
# incumbent and finalists at the same states.
#
#   f3l run benchmarks/darwin_pilots/mujoco_recheck_around.yaml --workers 2
#
# Why: run 8's policy fell in 37 of 180 held-out walks where its defaults fell in 2, and 11 of
# its 13 falling slopes lay at s_frontal -0.082..-0.022, each falling 3 of 3 (notebook section
# 19), between and around the search points at -0.09 and -0.045, whose winners had walked 3 of 3
# at their points' slopes. A winner rechecked only at its point can be a gait that walks that
# slope and falls a little up or down it; the policy walks it across the kernel's width. With the
# rechecks around the point, a move must walk across the stretch of slopes it will be used on, and
# it is compared with the incumbent on the same walks. Everything else is run 8's; its notes follow.
#
# The uphill-search pilot (mujoco_uphill_search.yaml, run 7) with one change: the ankle pitch
# feedback levels the sole instead of tipping the stance further back (notebook section 19).
#
#   f3l run benchmarks/darwin_pilots/mujoco_levelling_ankle.yaml --workers 2
#
# Why: F_pitch = eta_pitch (front - back) is added to the ankle's rate with + = toes up, so with
# the default eta_pitch > 0 a sole loaded at its heels turns its toes down, which tilts the shank
# and the trunk back and loads the heels more. On flat ground the defaults' centre of mass stands
# 2.15 cm behind the feet's centre (front - back -14.6 N of the robot's 28 N), 1.78 cm with the
# feedback off; with eta_pitch -0.375 (5x the default, the other sign) 0.83 cm behind (-7.8 N).
# The thesis asks the feedback for "the weight distributed equally along the back and the front
# of the foot plant": a back-loaded sole must turn its toes up. Chosen at training states only
# (16 of the steps' search points, 3 noisy walks each of the thesis' episode, the defaults):
# falls 14 of 48 at the default gain, 9 at -3x, 7 at -5x, 9 at -8x (-8x falls at easy points,
# -20x oscillates and falls on flat ground in 4 s). Everything else is the uphill-search pilot's,
# so the two runs differ by this alone; its notes follow.
#
# The thesis' learning structure for DARwIn-OP walking on slopes (section 5.3.5, Figs. 5.9-5.12),
# learned by itself on MuJoCo: no hints from outside, every search inside the run, training
# under servo and IMU noise, on the thesis' own 67 + 33 s episode. Its run and wall time:
# notebook section 17 (--workers 2 on this project's 2-core machine):
#
#   f3l run learning_structures/darwin_slopes_mujoco.yaml --workers 2
#
#   gamma_walkSlope = (gamma_frontal + (omniA || omniB)) || (gamma_lateral + (omniC || omniD))
#
# The same eight primitives and eight steps as darwin_slopes.yaml (partial learning in steps 2
# and 4, mutual learning in 1, 5.x and 6.x, 5.2 and 6.2 learning from 5.1's and 6.1's baselines).
# What differs from the thesis, and why (docs/darwin_learning.md, "Learning by itself"):
# - steps 1-4, 5.1 and 6.1 start with a search (`search:`): moves drawn uniformly in +-spread
#   degrees, each walked across a grid of the step's own training states beside the current mix;
#   the current mix and each point's best moves are walked twice more, and the best of them
#   becomes a hint (the thesis' learning with hints, automated), a move only if it costs 20 %
#   less than the current mix (`margin`: gains within the walks' noise keep the current gait;
#   without it step 3's winners, 1-11 % better than the mix over three walks, made 2 of 5 test
#   points fall: notebook section 16);
# - step 1 learns the frontal amplitudes (frontalB) with the offsets (frontalA), as mutual
#   learning, and searches all five wide: a walk up a slope leans the trunk forward at the hip
#   and lifts the swing foot higher. Offsets alone (hip +-40, knee and ankle +-10) found one
#   gait in 48 that walked 100 s at -0.135 without a fall, and that once in three walks; of 48
#   random five-parameter moves (hip +-40, knee +-25, ankle +-20, hip and knee flexion +-12 and
#   +-20) one walked -0.135 in 3 of 3 noisy walks, 3.2-3.5 m up, and in a run 0 of 111 wide
#   moves did (notebook section 17): the lean is a narrow ridge. So the search's 200 moves come
#   in 4 rounds, each at half the spread around each point's best walk so far: a fall ranks by
#   how long the robot stayed up, and the rounds climb that towards the ridge (a probe at -0.135,
#   24 + 16 + 16 + 16 moves: a gait walking 2 of 2 noisy walks in round 2, none in round 1). In
#   a run the rounds made the walking points walk in 33 of 33 draws, but at -0.135 and -0.18
#   they climbed a ridge of late falls (knee 26 deg where the lean has 48) for three rounds. So
#   a point whose round did not lower its best by 20 % draws wide again (`restart`), and three
#   quarters of each later round's walks go where the best walk costs most (`focus`): the
#   uphill points, where a fall costs over 20 and a walk 0.1-0.2 (notebook section 18);
#   CrKR++ alone, with these settings and no search, left the uphill line falling after 842
#   rollouts (benchmarks/darwin_pilots/mujoco_crkr_alone.yaml);
# - the search's winners are hints at cost 0.002: with lambda 150 a hint moves the mean about
#   1 / (1 + 150 * 0.002) = 77 % of the way at its state (a measured cost of ~0.3 would move it 2 %);
#   in steps 1 and 5.1, where the uphill gaits are narrow ridges, at 0.0002 (97 %): at 77 % the
#   mix at -0.09 fell where its hint had walked 3 of 3 (notebook section 17);
# - MuJoCo (5.5x PyBullet's speed); its defaults fall straight uphill from -0.04 rad;
# - every rollout walks with 0.5 deg of servo and IMU noise (its own stream): a knife-edge gait
#   that walks only without noise costs what it falls, and loses;
# - a fall adds 20 to the cost, more than any walk without a fall cost in 3,793 of them (at most
#   22.8, 99 % below 0.9): every fall ranks behind the walks, a later fall before an earlier one
#   (with 2, a late fall uphill beat walking back down, and the policy fell twice as often as
#   the defaults on held-out slopes: notebook section 15);
# - trained and judged on the thesis' 67 + 33 s episode: on 50 s episodes the searches chose
#   uphill gaits that fell after 50 s, in 41 of 45 held-out walks at s_frontal -0.12..-0.04
#   (notebook section 15);
# - short sampling phases: after the searches they moved the curves by less than their noise,
#   and 6.x's wide exploration was rejected (early falls) 58-70 % of the time;
# - rounds of 40 and a standardization pool of 30, so that several rounds and the standardization
#   act within a step (thesis: 900 and 300, for steps 10-20x longer).
name: darwin-slopes-mujoco-recheck-around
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
  # the training episode, the thesis' own; the held-out set is
  # `f3l evaluate RUN --random 60 --seed 2027 --repeats 3` (the noise above stays on)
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
  # CrKR++ learns from walks that did not fall (a fall costs > 20) and cost below 4
  maximumCost: 4.0
  rolloutsPerRun: 40
  standardizePoolSize: 30
  # the thesis' 2.5e-5 scaled by its samples per step (~7200) over ours (~900)
  agingFactor: 2.0e-4
  batchSize: 2
  checkpointEvery: 10
  testEvery: 120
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
               finalists: 3, recheck: 2, recheckWithin: 0.0225, margin: 0.2, hintCost: 0.0002}
  "2":
    after: ["1"]
    learn: [frontalB]
    fixed: [frontalA]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: 0}
    settings:
      varianceMultiplier: 4
      samplesToStop: 100
      search: {rollouts: 270, states: 9, spread: 12.0, finalists: 3, recheck: 2, recheckWithin: 0.0225, margin: 0.2,
               hintCost: 0.002}
  "3":
    learn: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings:
      varianceMultiplier: 9
      samplesToStop: 100
      search: {rollouts: 360, states: 9, spread: 10.0, finalists: 3, recheck: 2, recheckWithin: 0.0225, margin: 0.2,
               hintCost: 0.002}
  "4":
    after: ["3"]
    learn: [lateralB]
    fixed: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings:
      varianceMultiplier: 4
      samplesToStop: 100
      search: {rollouts: 270, states: 9, spread: 8.0, finalists: 3, recheck: 2, recheckWithin: 0.0225, margin: 0.2,
               hintCost: 0.002}
  "5.1":
    # 5 x 5 search points over the box, 12 moves of the five frontal parameters around the mix
    # per point, in 2 rounds: the second narrower where the first found a better walk, wide again
    # where it did not, three quarters of it at the points whose best walk costs most (the uphill
    # diagonals; as step 1, notebook section 18)
    after: ["2", "4"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings:
      varianceMultiplier: 4
      kernelStdDev: 0.06
      samplesToStop: 150
      testStates: 4
      search: {rollouts: 325, rounds: 2, restart: 0.2, focus: 0.75, states: 5, spread: 8.0, finalists: 3,
               recheck: 2, recheckWithin: 0.045, margin: 0.2, hintCost: 0.0002}
  "5.2":
    after: ["5.1"]
    learn: [omniA, omniB]
    fixed: [frontalA, frontalB, lateralA, lateralB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 3, kernelStdDev: 0.06, samplesToStop: 100, testStates: 4}
  "6.1":
    after: ["5.2"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings:
      varianceMultiplier: 3
      kernelStdDev: 0.06
      samplesToStop: 150
      testStates: 4
      search: {rollouts: 325, states: 5, spread: 6.0, finalists: 3, recheck: 2, recheckWithin: 0.045, margin: 0.2,
               hintCost: 0.002}
  "6.2":
    after: ["6.1"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings: {varianceMultiplier: 2, kernelStdDev: 0.06, samplesToStop: 100, testStates: 4}
