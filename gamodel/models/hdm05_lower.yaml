# Lower body for the CMU / HDM05 41-marker set (the C3D labels without the subject prefix:
# meinard:LFWT -> LFWT). Skin markers sit off the joint centres, so every marker has an offset in
# its segment frame (estimate_offset: true) and the lengths are estimated (gamodel fit-model).
# The defaults are rounded values fitted to the HDM05 subject (left/right averaged). Units: metres, degrees, rad/s^2, pixels.
# World: Z up, subject faces +X, +Y is the subject's left (at zero angles).
# Pelvis: a ball joint at the origin (yaw first, order zyx, wide yaw limits so turning never hits a
# bound); the hip joint centres are fixed rods from the pelvis; knee hinge; 3-DOF ankle.
name: hdm05_lower
description: 'CMU/HDM05 lower body: pelvis (LFWT, RFWT, LBWT, RBWT), thighs (THI, KNE), shanks (SHN,
  ANK), feet (HEE, TOE, MT5); per-marker offsets and lengths estimated.'
origin:
  name: a
  position: [0.0, 0.0, 0.95]
  noise: 1.0
defaults: {joint_noise: 30.0, radius: 0.05}
measurement_noise: 0.7
segments:
- name: pelvis
  parent: origin
  length: 0.05
  direction: [0, 0, -1]
  radius: 0.1
  joint:
    type: ball
    order: zyx
    limits:
    - [-720, 720]
    - [-30, 30]
    - [-30, 30]
    noise: [20.0, 10.0, 10.0]
- name: l_hip
  parent: pelvis
  length: {value: 0.125, estimate: true}
  direction: [0, 1, 0]
  radius: 0.07
  joint: fixed
- name: l_thigh
  parent: l_hip
  length: {value: 0.445, estimate: true}
  direction: [0, 0, -1]
  radius: 0.065
  joint:
    type: ball
    order: yxz
    limits:
    - [-120, 45]
    - [-40, 30]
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
    limits: [-10, 150]
    noise: 60.0
- name: l_foot
  parent: l_shank
  length: 0.12
  direction: [1, 0, 0]
  radius: 0.04
  joint:
    type: ball
    order: yzx
    limits:
    - [-50, 50]
    - [-40, 40]
    - [-35, 35]
    noise: [60.0, 30.0, 30.0]
- name: r_hip
  parent: pelvis
  length: {value: 0.125, estimate: true}
  direction: [0, -1, 0]
  radius: 0.07
  joint: fixed
- name: r_thigh
  parent: r_hip
  length: {value: 0.445, estimate: true}
  direction: [0, 0, -1]
  radius: 0.065
  joint:
    type: ball
    order: yxz
    limits:
    - [-120, 45]
    - [-30, 40]
    - [-60, 60]
    noise: [40.0, 20.0, 20.0]
- name: r_shank
  parent: r_thigh
  length: {value: 0.43, estimate: true}
  direction: [0, 0, -1]
  radius: 0.05
  joint:
    type: hinge
    axis: [0, 1, 0]
    limits: [-10, 150]
    noise: 60.0
- name: r_foot
  parent: r_shank
  length: 0.12
  direction: [1, 0, 0]
  radius: 0.04
  joint:
    type: ball
    order: yzx
    limits:
    - [-50, 50]
    - [-40, 40]
    - [-35, 35]
    noise: [60.0, 30.0, 30.0]
markers:
- {name: LFWT, segment: pelvis, offset: [0.08, 0.15, 0.09], estimate_offset: true}
- {name: RFWT, segment: pelvis, offset: [0.08, -0.15, 0.09], estimate_offset: true}
- {name: LBWT, segment: pelvis, offset: [-0.1, 0.09, 0.045], estimate_offset: true}
- {name: RBWT, segment: pelvis, offset: [-0.1, -0.09, 0.045], estimate_offset: true}
- {name: LTHI, segment: l_thigh, offset: [0.03, 0.06, 0.34], estimate_offset: true}
- {name: LKNE, segment: l_thigh, offset: [0.005, 0.048, 0.02], estimate_offset: true}
- {name: LSHN, segment: l_shank, offset: [-0.01, 0.04, 0.21], estimate_offset: true}
- {name: LANK, segment: l_shank, offset: [-0.012, 0.02, 0.07], estimate_offset: true}
- {name: LHEE, segment: l_foot, at: proximal, offset: [-0.08, -0.04, -0.005], estimate_offset: true}
- {name: LTOE, segment: l_foot, offset: [0.045, 0.0, -0.05], estimate_offset: true}
- {name: LMT5, segment: l_foot, offset: [0.027, 0.055, -0.045], estimate_offset: true}
- {name: RTHI, segment: r_thigh, offset: [0.03, -0.06, 0.34], estimate_offset: true}
- {name: RKNE, segment: r_thigh, offset: [0.005, -0.048, 0.02], estimate_offset: true}
- {name: RSHN, segment: r_shank, offset: [-0.01, -0.04, 0.21], estimate_offset: true}
- {name: RANK, segment: r_shank, offset: [-0.012, -0.02, 0.07], estimate_offset: true}
- {name: RHEE, segment: r_foot, at: proximal, offset: [-0.08, 0.04, -0.005], estimate_offset: true}
- {name: RTOE, segment: r_foot, offset: [0.045, -0.0, -0.05], estimate_offset: true}
- {name: RMT5, segment: r_foot, offset: [0.027, -0.055, -0.045], estimate_offset: true}
