# Thesis section 3.4: approximate the triangular wave arcsin(sin x) on [-2pi, 2pi] with one
# CrKR++ unit (learn from zero). Settings from the project's feasibility trial (docs: crkr.md).
name: triangular
seed: 0
task: {performer: triangular}
defaults: {lambda: 300, kernelStdDev: 0.3, varianceMultiplier: 1, agingFactor: 1e-3,
           minimumVariance: 3e-3, rolloutsPerRun: 300, testEvery: 1000, testStates: 25}
primitives:
  wave: {states: [x], parameters: [y]}
steps:
  "1": {learn: [wave], settings: {samplesToStop: 12000}}
