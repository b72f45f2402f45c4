# Lower body for the Vicon Plug-in Gait marker set (the C3D labels without the subject prefix:
# Derrick:LASI -> LASI): LASI RASI LPSI RPSI, {L,R}THI KNE TIB ANK HEE TOE. Skin markers sit off the
# joint centres, so every marker has an offset in its segment frame (estimate_offset: true) and the
# lengths are estimated (gamodel fit-model). Units: metres, degrees, rad/s^2, pixels.
# World: Z up, subject faces +X, +Y is the subject's left (at zero angles).
#
# The defaults are NOT fitted to any recording: they are a generic adult (height H = 1.75 m,
# inter-ASIS distance IAD = 0.24 m, 14 mm markers, upright stance) from the literature:
# - hip joint centres (HJC) from the ASIS midpoint: 0.36 IAD lateral, 0.19 IAD posterior, 0.30 IAD
#   inferior (Bell, Pedersen & Brand 1990, J. Biomech. 23:617-621; Plug-in Gait itself uses the
#   Davis et al. 1991 (Hum. Mov. Sci. 10:575-587) regression on leg length, Bell's fractions need
#   only the IAD): hip rods 0.086 m, ASIS 0.046 m ahead of, 0.072 m above and 0.12 m lateral to
#   the HJC midpoint;
# - PSIS: pelvis depth (ASIS midpoint to PSIS midpoint) 0.16 m, PSIS 0.09 m apart, the pelvis tilted
#   about 11 deg anteriorly in stance (PSIS 0.03 m above the ASIS);
# - thigh 0.245 H and shank 0.246 H (Winter 2009, Biomechanics and Motor Control of Human Movement,
#   4th ed., segment lengths as fractions of height), ankle joint centre 0.039 H above the floor;
# - marker placement from the Plug-in Gait reference guide (Vicon): KNE on the lateral femoral
#   epicondyle and ANK on the lateral malleolus, half a knee (0.10 m) / ankle (0.07 m) width plus a
#   marker radius lateral of the joint centre; THI and TIB over the lower lateral third of the thigh
#   and shank; TOE on the second metatarsal head; HEE on the calcaneus at the height of TOE.
# Pelvis: a ball joint at the origin (yaw first, order zyx, wide yaw limits so turning never hits a
# bound; as hdm05_lower); the hip joint centres are fixed rods from the pelvis; thigh ball joint; knee
# hinge; 3-DOF ankle.
name: plugin_gait_lower
description: 'Plug-in Gait lower body: pelvis (LASI, RASI, LPSI, RPSI), thighs (THI, KNE), shanks
  (TIB, ANK), feet (HEE, TOE); per-marker offsets and lengths estimated; generic adult defaults.'
origin:
  name: a
  position: [0.0, 0.0, 0.98]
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
    - [-40, 40]
    - [-40, 40]
    noise: [20.0, 10.0, 10.0]
- name: l_hip
  parent: pelvis
  length: {value: 0.086, estimate: true}
  direction: [0, 1, 0]
  radius: 0.07
  joint: fixed
- name: l_thigh
  parent: l_hip
  length: {value: 0.43, estimate: true}
  direction: [0, 0, -1]
  radius: 0.065
  joint:
    type: ball
    order: yxz
    limits:
    - [-130, 45]
    - [-40, 40]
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
  length: {value: 0.086, estimate: true}
  direction: [0, -1, 0]
  radius: 0.07
  joint: fixed
- name: r_thigh
  parent: r_hip
  length: {value: 0.43, estimate: true}
  direction: [0, 0, -1]
  radius: 0.065
  joint:
    type: ball
    order: yxz
    limits:
    - [-130, 45]
    - [-40, 40]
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
# pelvis markers anchor at the pelvis rod's distal end (the HJC midpoint); THI/TIB 1/3 of the
# segment above its distal joint; KNE/ANK at the knee/ankle joint centre; HEE/TOE from the ankle.
markers:
- {name: LASI, segment: pelvis, offset: [0.046, 0.12, 0.072], estimate_offset: true}
- {name: RASI, segment: pelvis, offset: [0.046, -0.12, 0.072], estimate_offset: true}
- {name: LPSI, segment: pelvis, offset: [-0.111, 0.045, 0.102], estimate_offset: true}
- {name: RPSI, segment: pelvis, offset: [-0.111, -0.045, 0.102], estimate_offset: true}
- {name: LTHI, segment: l_thigh, offset: [0.0, 0.075, 0.145], estimate_offset: true}
- {name: LKNE, segment: l_thigh, offset: [0.0, 0.057, 0.0], estimate_offset: true}
- {name: LTIB, segment: l_shank, offset: [0.0, 0.055, 0.145], estimate_offset: true}
- {name: LANK, segment: l_shank, offset: [0.0, 0.042, 0.0], estimate_offset: true}
- {name: LHEE, segment: l_foot, at: proximal, offset: [-0.06, 0.0, -0.035], estimate_offset: true}
- {name: LTOE, segment: l_foot, offset: [0.01, 0.0, -0.035], estimate_offset: true}
- {name: RTHI, segment: r_thigh, offset: [0.0, -0.075, 0.145], estimate_offset: true}
- {name: RKNE, segment: r_thigh, offset: [0.0, -0.057, 0.0], estimate_offset: true}
- {name: RTIB, segment: r_shank, offset: [0.0, -0.055, 0.145], estimate_offset: true}
- {name: RANK, segment: r_shank, offset: [0.0, -0.042, 0.0], estimate_offset: true}
- {name: RHEE, segment: r_foot, at: proximal, offset: [-0.06, 0.0, -0.035], estimate_offset: true}
- {name: RTOE, segment: r_foot, offset: [0.01, 0.0, -0.035], estimate_offset: true}
