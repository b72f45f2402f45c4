# The paper's leg (Ringer & Lasenby, BMVC 2000, Fig. 1). Units: metres, degrees, rad/s^2, pixels.
# World: Z up; at heading 0 the subject faces +X and +Y is its left.
name: leg
description: 'The paper''s Fig. 1 leg: origin a at mid-hip, hip rod (swing, 2 DOF), upper leg (ball, 3 DOF), knee
  and ankle hinges keeping thigh, shank and foot in one plane.'
origin:
  name: a
  position: [0.0, 0.0, 0.92]
  noise: 1.0
  # The root heading (not in the paper: its models face +X only); below the root the paper's joints
  # are unchanged. Free (no limits), so a turning subject never wraps. The gauge holds the mean
  # yaw of the rods below it near 0 (the heading is their common part, so its noise is theirs:
  # a golf swing turns the shoulders fast); tilt is the hips' swing.
  rotation: {axes: z, noise: 15.0, gauge: [l_hip_z]}
defaults: {joint_noise: 30.0, radius: 0.05}
measurement_noise: 0.5
segments:
- name: l_hip
  parent: origin
  length: {value: 0.09, estimate: true}
  direction: [0, 1, 0]
  radius: 0.06
  joint:
    type: swing
    axes: xz
    limits:
    - [-30, 30]
    - [-35, 35]
    noise: 15.0
- name: l_thigh
  parent: l_hip
  length: {value: 0.45, estimate: true}
  direction: [0, 0, -1]
  radius: 0.07
  joint:
    type: ball
    order: yxz
    limits:
    - [-120, 40]
    - [-45, 45]
    - [-60, 60]
    noise: [40.0, 20.0, 20.0]
- name: l_shank
  parent: l_thigh
  length: {value: 0.43, estimate: true}
  direction: [0, 0, -1]
  radius: 0.05
  joint:
    type: hinge
    axis: [0, 1, 0]
    limits:
    - [0, 150]
    noise: 60.0
- name: l_foot
  parent: l_shank
  length: {value: 0.17, estimate: true}
  direction: [0.88, 0, -0.475]
  radius: 0.04
  joint:
    type: hinge
    axis: [0, 1, 0]
    limits:
    - [-50, 50]
    noise: 60.0
markers:
- {name: l_hip, segment: l_hip}
- {name: l_knee, segment: l_thigh}
- {name: l_ankle, segment: l_shank}
- {name: l_toe, segment: l_foot}
