# Thesis section 3.4: approximate exp(-sqrt(x^2 + y^2)) on [-2, 2]^2 with one CrKR++ unit.
# Settings from the project's feasibility trial (crkr.md).
name: bivariate
seed: 0
task: {performer: bivariate}
defaults: {lambda: 1000, kernelStdDev: 0.4, varianceMultiplier: 0.3, agingFactor: 1e-3,
           minimumVariance: 1e-3, rolloutsPerRun: 300, testEvery: 1000, testStates: 9}
primitives:
  surface: {states: [x, y], parameters: [z]}
steps:
  "1": {learn: [surface], settings: {samplesToStop: 12000}}
