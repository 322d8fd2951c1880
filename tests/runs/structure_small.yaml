# A small structure with every kind of step, for the run / resume / workers tests.
name: small
seed: 7
task: {performer: synthetic_robot}
defaults: {lambda: 150, kernelStdDev: 0.06, varianceMultiplier: 9, minimumVariance: 0.25,
           maximumCost: 1.804, rolloutsPerRun: 60, standardizePoolSize: 30, agingFactor: 2.5e-4,
           samplesToStop: 240, checkpointEvery: 40, testEvery: 80, testStates: 4}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee]}
  lateral: {states: [s_lateral], parameters: [C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch, O_aRoll, A_balancingLeft, A_balancingRight]}
  omni: {states: [s_frontal, s_lateral], parameters: [O_hPitch, O_kPitch, O_aPitch]}
steps:
  "1": {learn: [frontal], ranges: {s_frontal: [-0.18, 0.18], s_lateral: 0}}
  "2": {learn: [lateral], ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}}
  "3": {after: ["1", "2"], learn: [omni], fixed: [frontal, lateral]}
  "4": {after: ["3"], branch: {source: omni, into: {omniX: [O_hPitch], omniY: [O_kPitch, O_aPitch]}}}
  "5": {after: ["4"], merge: {sources: [omniX, omniY], into: omni2}}
  "6": {after: ["5"], learn: [omni2], fixed: [frontal, lateral], settings: {varianceMultiplier: 4, samplesToStop: 120}}
result: [frontal, lateral, omni2]
