# The thesis' learning structure for DARwIn-OP walking on slopes (section 5.3.5, Figs. 5.9-5.12),
# learned by itself on MuJoCo: no hints from outside, every search inside the run, every rollout
# under servo and IMU noise, on the thesis' own 67 + 33 s episode. Run 18 (notebook section 29):
# step 2's curve rose, so by the rule below it was not shipped, and it was stopped before 5.1.
#
#   f3l run benchmarks/darwin_pilots/mujoco_no_baselines.yaml --workers 2
#
# A pilot (notebook section 29): run 16's structure (notebook section 26) without steps 5.2 and
# 6.2, the two that learn from 5.1's and 6.1's baselines. In run 16 both kept the sampling's start
# at their confirmations (5.2: 6.409 at the end against 5.991 at the start over its 16 training
# states; 6.2: 0.2302 against 0.2274), so their results were their baselines' primitives and their
# curves were flat; in run 17 (a search in each, notebook section 27) 5.2's curve rose. A step
# that keeps its start ends with its baseline's mix (the units are copied as the sampling begins),
# and a step's generators come from the root seed and its id, so 6.1 here starts from 5.1's omniA
# and omniB as it did from 5.2's: this structure should give run 16's policy (the same parameters
# at every state) in the rollouts of six steps (8,802 - 684 - 474 = 7,644), and every one of its
# curves falls. Decided before it ran (as for run 17): if all six of its curves end below their
# first points, it becomes the shipped structure (its text as run 18 walked it, with the shipped
# structure's name) and its export the shipped policy, and its held-out and grid numbers are
# walked again and reported as they come; otherwise the shipped structure stays.
#
#   gamma_walkSlope = (gamma_frontal + (omniA || omniB)) || (gamma_lateral + (omniC || omniD))
#
# The same eight primitives as darwin_slopes.yaml and six of its eight steps (partial learning in
# steps 2 and 4, mutual learning in 1, 5.1 and 6.1; no step learns from a baseline).
# What differs from the thesis, and why (docs/darwin_learning.md, "Learning by itself"; the
# notebook's sections 15-20, one pilot each in benchmarks/darwin_pilots/):
# - the task's ankle pitch feedback levels the sole (controller: eta_pitch -0.375, -5x the
#   default): with the default sign a heel-loaded sole turns its toes down and tips the stance
#   back, and the defaults fall once the slope reaches about -0.03 (section 19; chosen at 16
#   training states by the defaults' noisy walks: falls 14 -> 7 of 48);
# - steps 1-4, 5.1 and 6.1 start with a search (`search:`): moves drawn uniformly in +-spread
#   degrees, walked at a grid of the step's own training states beside the current mix; each
#   point's incumbent and best moves are walked twice more, at states drawn around the point
#   (`recheckWithin`, half the points' spacing: a move that walks its point's slope and falls a
#   little up or down it loses, section 20), and the best becomes a hint (the thesis' learning
#   with hints, automated), a move only if it costs 20 % less than the current mix (`margin`:
#   gains within the walks' noise keep the current gait, section 17);
# - the line steps 1-4 then walk the mix their hints make between their points (`checkBetween`:
#   at each midpoint beside a winning move, 3 noisy walks each of that mix, the current mix and
#   the two neighbours' winning moves; the best becomes a hint there too): step 1's uphill
#   winners 0.045 apart were unlike gaits (the hip +21 deg at -0.135, -9 deg at -0.18), and their
#   blend, which the policy walked between them, fell 2 of 3 times at -0.1575, where the -0.18
#   winner walks 3 of 3 (section 23); the omni searches of 5.1 and 6.1 check alike, at the
#   centres of the 16 cells their 5 x 5 points span, so their curves' test points lie elsewhere
#   (a check chooses where it walks, and a curve's points judge and pick nothing);
# - every step ends with a confirmation (`confirm`): the mix its sampling ended with and the mix
#   the sampling started from (after the search, or the step's start) walk 3 noisy times each at
#   9 training states drawn in the step's ranges (16 in the omni steps), with the same generators,
#   and the step keeps the better: in run 13 the sampling after the search raised the test cost of
#   steps 1, 3 and 5.1 (a gait the search found, drifted by samples whose mean of three noisy
#   walks was lucky) and 5.2 (section 24);
# - step 1 learns the frontal amplitudes with the offsets and draws its 1,800 moves in 4 rounds,
#   each around each point's best walk so far at half the spread, wide again where a round did
#   not lower it by 20 % (`restart`), three quarters of a round where the best walk costs most
#   (`focus`): the uphill lean is a narrow ridge, and a fall ranks by how long the robot stayed
#   up, so the rounds climb towards it (section 18); step 5.1 the same in 2 rounds;
# - hints at cost 0.0002 in steps 1 and 5.1 (with lambda 150 they put the mean 97 % of the way
#   on the winner), 0.002 elsewhere (77 %);
# - MuJoCo (5.5x PyBullet's speed); every rollout with 0.5 deg of servo and IMU noise (its own
#   stream): a knife-edge gait that walks only without noise costs what it falls, and loses;
# - a fall adds 20 to the cost, more than any walk without a fall cost in 3,793 of them: every
#   fall ranks behind every walk, a later fall before an earlier one (section 16);
# - short sampling phases (samplesToStop 100-150), rounds of 40 and a standardization pool of 30,
#   so that several rounds and the standardization act within a step (thesis: 900 and 300, for
#   steps 10-20x longer);
# - each sample CrKR++ draws after a search is walked 3 times (sampleRepeats, each walk with
#   its own noise) and the units learn from the mean: a gait that falls in one of three walks
#   costs more than maximumCost and is refused (one walk each let step 3's samples make the
#   lateral end fall, notebook section 21);
# - step 3's search takes a move 10 % better than the mix (margin 0.1) and samples at
#   varianceMultiplier 4: the lateral line's walks vary by 2-3 % between noisy walks and the
#   defaults walk it well, so its gains are small, and wide samples only drifted it;
# - each learning-curve point walks every test point 3 times (testRepeats), and the points lie at
#   the centres of equal parts of each range (testPlacement: centres; the range's ends put 12 of
#   the omni steps' 16 points on the box's edge, outside the evaluation's +-0.16, where single
#   late falls moved the curves, section 21); the tests change nothing the run learns.
name: darwin-slopes-mujoco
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
  "2":
    after: ["1"]
    learn: [frontalB]
    fixed: [frontalA]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: 0}
    settings:
      varianceMultiplier: 4
      samplesToStop: 100
      search: {rollouts: 270, states: 9, spread: 12.0, finalists: 3, recheck: 2, recheckWithin: 0.0225, margin: 0.2,
               hintCost: 0.002, checkBetween: 3}
  "3":
    learn: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings:
      varianceMultiplier: 4
      samplesToStop: 100
      search: {rollouts: 360, states: 9, spread: 10.0, finalists: 3, recheck: 2, recheckWithin: 0.0225, margin: 0.1,
               hintCost: 0.002, checkBetween: 3}
  "4":
    after: ["3"]
    learn: [lateralB]
    fixed: [lateralA]
    ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}
    settings:
      varianceMultiplier: 4
      samplesToStop: 100
      search: {rollouts: 270, states: 9, spread: 8.0, finalists: 3, recheck: 2, recheckWithin: 0.0225, margin: 0.2,
               hintCost: 0.002, checkBetween: 3}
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
      testStates: 5
      testRepeats: 2
      confirm: {states: 16, repeats: 3}
      search: {rollouts: 325, rounds: 2, restart: 0.2, focus: 0.75, states: 5, spread: 8.0, finalists: 3,
               recheck: 2, recheckWithin: 0.045, margin: 0.2, hintCost: 0.0002, checkBetween: 3}
  "6.1":
    after: ["5.1"]
    learn: [omniC, omniD]
    fixed: [frontalA, frontalB, lateralA, lateralB, omniA, omniB]
    ranges: {s_frontal: [-0.18, 0.18], s_lateral: [-0.18, 0.18]}
    settings:
      varianceMultiplier: 3
      kernelStdDev: 0.06
      samplesToStop: 150
      testStates: 5
      testRepeats: 2
      confirm: {states: 16, repeats: 3}
      search: {rollouts: 325, states: 5, spread: 6.0, finalists: 3, recheck: 2, recheckWithin: 0.045, margin: 0.2,
               hintCost: 0.002, checkBetween: 3}
