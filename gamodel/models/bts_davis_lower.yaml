# Lower body for the BTS / Davis-protocol marker set of the BTS gait trial (Plug-in-Gait-like):
# pelvis SACR (sacrum), RASI/LASI (ASIS); thigh KNE (lateral knee) and KNB (knee bar); shank TTU
# (tibial tuberosity, BTS RATT/LATT), SC1/SC2 (BTS SCR1/SCR2, SCL1/SCL2) and SHB (shank bar, BTS
# 'r bar 2'); foot HEE (heel) and MET (5th metatarsal head). The model-name -> C3D-label map is
# gamodel.bench.realdata.BTS_LABELS (e.g. RKNE = 'r knee 1'). The BTS file is Y up: render and fit
# turn it Z up first. Every marker has an estimated offset in its segment frame; lengths are
# estimated. Units: metres, degrees, rad/s^2, pixels. World: Z up, subject faces +X, +Y is left.
name: pig_lower
description: 'Plug-in-Gait-like lower body (BTS/Davis labels): pelvis (SACR, RASI, LASI), thighs (KNE,
  KNB), shanks (TTU, SC1, SC2, SHB), feet (HEE, MET); per-marker offsets and lengths estimated.'
origin:
  name: a
  position: [0.0, 0.0, 0.9]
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
  length: {value: 0.09, estimate: true}
  direction: [0, 1, 0]
  radius: 0.07
  joint: fixed
- name: l_thigh
  parent: l_hip
  length: {value: 0.42, estimate: true}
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
  length: {value: 0.42, estimate: true}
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
    type: swing
    axes: yz
    limits:
    - [-50, 50]
    - [-40, 40]
    noise: 60.0
- name: r_hip
  parent: pelvis
  length: {value: 0.09, estimate: true}
  direction: [0, -1, 0]
  radius: 0.07
  joint: fixed
- name: r_thigh
  parent: r_hip
  length: {value: 0.42, estimate: true}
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
  length: {value: 0.42, estimate: true}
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
    type: swing
    axes: yz
    limits:
    - [-50, 50]
    - [-40, 40]
    noise: 60.0
markers:
- {name: SACR, segment: pelvis, offset: [-0.1, 0.0, 0.06], estimate_offset: true}
- {name: RASI, segment: pelvis, offset: [0.09, -0.11, 0.03], estimate_offset: true}
- {name: LASI, segment: pelvis, offset: [0.09, 0.11, 0.03], estimate_offset: true}
- {name: LKNE, segment: l_thigh, offset: [-0.01, 0.05, 0.0], estimate_offset: true}
- {name: LKNB, segment: l_thigh, offset: [0.06, 0.02, 0.02], estimate_offset: true}
- {name: LTTU, segment: l_shank, offset: [0.04, 0.01, 0.29], estimate_offset: true}
- {name: LSC1, segment: l_shank, offset: [0.0, 0.03, 0.16], estimate_offset: true}
- {name: LSC2, segment: l_shank, offset: [0.0, 0.0, 0.11], estimate_offset: true}
- {name: LSHB, segment: l_shank, offset: [0.03, 0.02, 0.1], estimate_offset: true}
- {name: LHEE, segment: l_foot, at: proximal, offset: [-0.06, 0.0, -0.05], estimate_offset: true}
- {name: LMET, segment: l_foot, offset: [0.02, 0.03, -0.04], estimate_offset: true}
- {name: RKNE, segment: r_thigh, offset: [-0.01, -0.05, 0.0], estimate_offset: true}
- {name: RKNB, segment: r_thigh, offset: [0.06, -0.02, 0.02], estimate_offset: true}
- {name: RTTU, segment: r_shank, offset: [0.04, -0.01, 0.29], estimate_offset: true}
- {name: RSC1, segment: r_shank, offset: [0.0, -0.03, 0.16], estimate_offset: true}
- {name: RSC2, segment: r_shank, offset: [0.0, -0.0, 0.11], estimate_offset: true}
- {name: RSHB, segment: r_shank, offset: [0.03, -0.02, 0.1], estimate_offset: true}
- {name: RHEE, segment: r_foot, at: proximal, offset: [-0.06, -0.0, -0.05], estimate_offset: true}
- {name: RMET, segment: r_foot, offset: [0.02, -0.03, -0.04], estimate_offset: true}
