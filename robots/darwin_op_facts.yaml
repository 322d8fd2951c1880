# DARwIn-OP physical facts, transcribed from ../shared/spec/darwin_op_facts.md (WB13 tables).
# Frames: x forward, y left, z up; metres, radians, kg; inertia in 1e-6 kg m^2 about the CoM.
# Every link frame is parallel to the torso frame in the zero pose and sits on its joint axis.
# `make_urdf.py` turns this table into darwin_op.urdf and darwin_op_rigid_upper.urdf.

servo:  # Dynamixel MX-28 at 12 V, every joint
  effort: 2.5
  velocity: 5.76

links:
  # name: [mass, com xyz, (Ixx, Iyy, Izz, Ixy, Ixz, Iyz)]
  torso:           [0.975599,  [-0.05000, 0, -0.08000],         [3108.18, 6378.78, 5331.64, -254.60, 2031.82, 164.18]]
  r_shoulder:      [0.025913,  [0.00139, 0.01352, 0.01024],     [5.48, 9.78, 10.51, 0.45, 0.33, -1.69]]
  l_shoulder:      [0.025913,  [0.00139, -0.01352, 0.01024],    [5.48, 9.78, 10.51, -0.45, 0.33, 1.69]]
  r_upper_arm:     [0.168377,  [0.00073, -0.02609, -0.02516],   [113.41, 82.14, 77.98, 1.91, 0.67, -41.97]]
  l_upper_arm:     [0.168377,  [0.00073, 0.02609, -0.02516],    [113.41, 82.14, 77.98, -1.91, 0.67, 41.97]]
  r_forearm:       [0.0592885, [0.04584, -0.01425, -0.00483],   [21.19, 86.41, 87.29, 8.33, 0.84, 0]]
  l_forearm:       [0.0592885, [0.04584, 0.01425, -0.00483],    [21.19, 86.41, 87.29, -8.33, 0.84, 0]]
  r_hip_yaw_link:  [0.0270692, [0.00048, 0, 0.01844],           [6.18, 15.02, 11.33, 0, -0.73, 0]]
  l_hip_yaw_link:  [0.0270692, [0.00048, 0, 0.01844],           [6.18, 15.02, 11.33, 0, -0.73, 0]]
  r_hip_roll_link: [0.167108,  [-0.01824, -0.00008, -0.01387],  [41.88, 122.60, 110.67, -0.81, -7.16, -0.71]]
  l_hip_roll_link: [0.167108,  [-0.01824, 0.00008, -0.01387],   [41.88, 122.60, 110.67, 0.81, -7.16, 0.71]]
  r_thigh:         [0.119043,  [0.00069, 0.00032, -0.06297],    [114.94, 97.95, 32.85, 0.21, -1.95, -1.21]]
  l_thigh:         [0.119043,  [0.00069, -0.00032, -0.06297],   [114.94, 97.95, 32.85, -0.21, -1.95, 1.21]]
  r_shank:         [0.0703098, [0.00655, 0.00059, -0.05395],    [113.52, 93.37, 46.30, 0.24, -12.86, 0.94]]
  l_shank:         [0.0703098, [0.00655, -0.00059, -0.05395],   [113.52, 93.37, 46.30, -0.24, -12.86, -0.94]]
  r_ankle_link:    [0.167108,  [-0.01854, 0.00021, 0.01387],    [41.87, 120.79, 108.85, 0.39, 7.08, 0.80]]
  l_ankle_link:    [0.167108,  [-0.01854, -0.00021, 0.01387],   [41.87, 120.79, 108.85, -0.39, 7.08, -0.80]]
  r_foot:          [0.0794462, [-0.00050, -0.00951, -0.02600],  [35.84, 68.33, 87.89, -0.22, 0.98, -2.53]]
  l_foot:          [0.0794462, [-0.00050, 0.00951, -0.02600],   [35.84, 68.33, 87.89, 0.22, 0.98, 2.53]]
  neck:            [0.0243577, [-0.00071, 0.00142, -0.01657],   [11.38, 5.14, 8.19, -0.02, -0.19, -0.58]]
  head:            [0.158042,  [0.01855, 0.00006, 0.00771],     [129.04, 123.97, 104.64, 0.50, 1.00, 0.61]]

joints:
  # name: [ROBOTIS id, parent, child, origin xyz, axis, lower, upper]
  r_shoulder_pitch: [1,  torso,           r_shoulder,      [0, -0.0820, 0],             [0, -1, 0],            -3.14, 3.14]
  l_shoulder_pitch: [2,  torso,           l_shoulder,      [0, 0.0820, 0],              [0, 1, 0],             -3.14, 2.85]
  r_shoulder_roll:  [3,  r_shoulder,      r_upper_arm,     [0, 0, -0.0160],             [-1, 0, 0],            -0.68, 2.30]
  l_shoulder_roll:  [4,  l_shoulder,      l_upper_arm,     [0, 0, -0.0160],             [-1, 0, 0],            -2.25, 0.77]
  r_elbow:          [5,  r_upper_arm,     r_forearm,       [0.0160, -0.0424, -0.0424],  [0, -0.7071, 0.7071],  -1.65, 1.16]
  l_elbow:          [6,  l_upper_arm,     l_forearm,       [0.0160, 0.0424, -0.0424],   [0, 0.7071, 0.7071],   -1.18, 1.63]
  r_hip_yaw:        [7,  torso,           r_hip_yaw_link,  [-0.0050, -0.0370, -0.1222], [0, 0, -1],            -2.42, 0.66]
  l_hip_yaw:        [8,  torso,           l_hip_yaw_link,  [-0.0050, 0.0370, -0.1222],  [0, 0, -1],            -0.69, 2.50]
  r_hip_roll:       [9,  r_hip_yaw_link,  r_hip_roll_link, [0, 0, 0],                   [-1, 0, 0],            -1.01, 1.01]
  l_hip_roll:       [10, l_hip_yaw_link,  l_hip_roll_link, [0, 0, 0],                   [-1, 0, 0],            -1.00, 0.93]
  r_hip_pitch:      [11, r_hip_roll_link, r_thigh,         [0, 0, 0],                   [0, 1, 0],             -1.77, 0.45]
  l_hip_pitch:      [12, l_hip_roll_link, l_thigh,         [0, 0, 0],                   [0, -1, 0],            -0.50, 1.68]
  r_knee:           [13, r_thigh,         r_shank,         [0, 0, -0.0930],             [0, 1, 0],             -0.02, 2.25]
  l_knee:           [14, l_thigh,         l_shank,         [0, 0, -0.0930],             [0, -1, 0],            -2.25, 0.03]
  r_ankle_pitch:    [15, r_shank,         r_ankle_link,    [0, 0, -0.0930],             [0, -1, 0],            -1.24, 1.38]
  l_ankle_pitch:    [16, l_shank,         l_ankle_link,    [0, 0, -0.0930],             [0, 1, 0],             -1.39, 1.22]
  r_ankle_roll:     [17, r_ankle_link,    r_foot,          [0, 0, 0],                   [1, 0, 0],             -0.68, 1.04]
  l_ankle_roll:     [18, l_ankle_link,    l_foot,          [0, 0, 0],                   [1, 0, 0],             -1.02, 0.60]
  head_pan:         [19, torso,           neck,            [0, 0, 0.0510],              [0, 0, 1],             -1.81, 1.81]
  head_tilt:        [20, neck,            head,            [0, 0, 0],                   [0, -1, 0],            -0.36, 0.94]

collisions:
  # link: list of primitives. box: [centre xyz, size xyz, rpy]; capsule: [centre xyz, radius, length, rpy]
  torso:           [[box, [-0.020, 0, -0.031], [0.112, 0.114, 0.115], [0, 0, 0]]]
  neck:            [[box, [0, 0, -0.009], [0.022, 0.044, 0.043], [0, 0, 0]]]
  head:            [[capsule, [0.0071, 0, 0.0240], 0.042, 0.018, [0, -0.785, 0]]]
  r_shoulder:      [[box, [0, 0.009, -0.0065], [0.044, 0.027, 0.022], [0.785, 0, 0]]]
  l_shoulder:      [[box, [0, -0.009, -0.0065], [0.044, 0.027, 0.022], [-0.785, 0, 0]]]
  r_upper_arm:     [[capsule, [0.002, -0.027, -0.027], 0.020, 0.045, [-0.785, 0, 0]]]
  l_upper_arm:     [[capsule, [0.002, 0.027, -0.027], 0.020, 0.045, [0.785, 0, 0]]]
  r_forearm:       [[capsule, [0.073, -0.0166, -0.006], 0.017, 0.080, [0, 1.5708, 0]]]
  l_forearm:       [[capsule, [0.073, 0.0166, -0.006], 0.017, 0.080, [0, 1.5708, 0]]]
  r_hip_yaw_link:  [[box, [0.001, 0, 0.017], [0.050, 0.022, 0.028], [0, 0, 0]]]
  l_hip_yaw_link:  [[box, [0.001, 0, 0.017], [0.050, 0.022, 0.028], [0, 0, 0]]]
  r_hip_roll_link: [[box, [-0.023, 0, -0.0105], [0.077, 0.036, 0.043], [0, 0, 0]]]
  l_hip_roll_link: [[box, [-0.023, 0, -0.0105], [0.077, 0.036, 0.043], [0, 0, 0]]]
  r_thigh:         [[box, [0.006, 0, -0.058], [0.042, 0.053, 0.035], [0, 0, 0]]]
  l_thigh:         [[box, [0.006, 0, -0.058], [0.042, 0.053, 0.035], [0, 0, 0]]]
  r_shank:         [[box, [-0.001, 0, -0.058], [0.041, 0.064, 0.034], [0, 0, 0]]]
  l_shank:         [[box, [-0.001, 0, -0.058], [0.041, 0.064, 0.034], [0, 0, 0]]]
  r_ankle_link:    [[box, [-0.0205, 0, 0.010], [0.083, 0.036, 0.045], [0, 0, 0]]]
  l_ankle_link:    [[box, [-0.0205, 0, 0.010], [0.083, 0.036, 0.045], [0, 0, 0]]]
  r_foot:          [[box, [-0.001, -0.011, -0.027], [0.105, 0.066, 0.013], [0, 0, 0]]]
  l_foot:          [[box, [-0.001, 0.011, -0.027], [0.105, 0.066, 0.013], [0, 0, 0]]]

# Force pads (a project assumption: the FSR pad positions are not published). Four small boxes
# near the sole corners, 1 mm proud of the 105 x 66 mm sole so they carry the foot's contact.
pads:
  size: [0.020, 0.016, 0.002]
  mass: 0.0001          # taken from the foot's mass, so the total stays the published one
  inset: [0.010, 0.008]   # pad centre distance from the sole's fore-aft / lateral edge
  proud: 0.001            # how far a pad reaches below the sole

# Walking posture of the upper body (RFW Walking.cpp arm angles; head tilt of motion page 9),
# servo convention, radians. The rigid-upper model welds these joints at these angles.
upper_body_posture:
  r_shoulder_pitch: -0.8438
  l_shoulder_pitch: 0.7210
  r_shoulder_roll: -0.3119
  l_shoulder_roll: 0.3068
  r_elbow: 0.5114
  l_elbow: -0.5165
  head_pan: 0.0
  head_tilt: 0.1728
