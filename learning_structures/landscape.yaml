# Thesis section 3.4: the artificial landscape (Beale / Goldstein-Price / Booth blended over
# s in [-50, 50]), 900 rollouts, splits every 300. Settings from the feasibility trial (crkr.md).
name: landscape
seed: 0
task: {performer: landscape}
defaults: {lambda: 1e-4, kernelStdDev: 20, varianceMultiplier: 10, agingFactor: 0,
           minimumVariance: 1e-2, rolloutsPerRun: 300, testEvery: 90, testStates: 21}
primitives:
  ab: {states: [s], parameters: [a, b]}
steps:
  "1": {learn: [ab], settings: {samplesToStop: 900}}
