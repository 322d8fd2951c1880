"""The DARwIn-OP simulation: robot, servos, CPG controller, feedback, terrain, episode and cost.

Only the simulation facade touches a physics engine: `simulation` (the verbs), `readings` (the
records they read and `SimulationError`), `pybullet_sim` with `world` and `robot` (PyBullet),
`mujoco_sim` (MuJoCo), and `mujoco_batch` for the batched episodes of `batch`. The walker
(controller, feedback, servo, noise), terrain and cost are plain Python and NumPy, so they can be
tested (and reasoned about) without a simulator, and do not know which engine runs.
"""
