"""The PyBullet DARwIn-OP: robot, servos, CPG controller, feedback, terrain, episode and cost.

Only `world`, `robot` and `episode` touch PyBullet; the controller, feedback, terrain and cost
are plain NumPy so they can be tested (and reasoned about) without a simulator.
"""
