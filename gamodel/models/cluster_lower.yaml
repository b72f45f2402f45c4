# Lower body for cluster-based marker sets: four technical markers on the pelvis (PV1-PV4), on
# each thigh (TH1-TH4) and shank (SK1-SK4), three on each foot (FT1-FT3), as in the c3d.org
# Sample01 walking trial (labels RTH1 ... LFT3, PV1-PV3 and pv4; labels match ignoring case).
# Clusters are rigid plates, so per-marker offsets (estimate_offset: true) and estimated lengths
# model them well, and four markers per segment make every twist observable.
# Units: metres, degrees, rad/s^2, pixels. World: Z up, subject faces +X, +Y is the subject's left.
name: cluster_lower
description: 'Cluster-based lower body (c3d.org Sample01): pelvis PV1-PV4, thighs TH1-TH4, shanks
  SK1-SK4, feet FT1-FT3; per-marker offsets and lengths estimated.'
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
  length: {value: 0.163, estimate: true}
  direction: [0, 1, 0]
  radius: 0.07
  joint: fixed
- name: l_thigh
  parent: l_hip
  length: {value: 0.386, estimate: true}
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
  length: {value: 0.344, estimate: true}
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
  length: {value: 0.19, estimate: true}
  direction: [0, -1, 0]
  radius: 0.07
  joint: fixed
- name: r_thigh
  parent: r_hip
  length: {value: 0.378, estimate: true}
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
  length: {value: 0.393, estimate: true}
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
- {name: PV1, segment: pelvis, offset: [-0.128, -0.158, 0.122], estimate_offset: true}
- {name: PV2, segment: pelvis, offset: [0.106, -0.176, 0.106], estimate_offset: true}
- {name: PV3, segment: pelvis, offset: [-0.127, 0.162, 0.106], estimate_offset: true}
- {name: PV4, segment: pelvis, offset: [0.162, 0.092, 0.107], estimate_offset: true}
- {name: RTH1, segment: r_thigh, offset: [-0.019, -0.065, 0.228], estimate_offset: true}
- {name: RTH2, segment: r_thigh, offset: [0.08, -0.034, 0.187], estimate_offset: true}
- {name: RTH3, segment: r_thigh, offset: [-0.027, -0.052, 0.141], estimate_offset: true}
- {name: RTH4, segment: r_thigh, offset: [0.078, -0.026, 0.101], estimate_offset: true}
- {name: RSK1, segment: r_shank, offset: [-0.07, -0.043, 0.282], estimate_offset: true}
- {name: RSK2, segment: r_shank, offset: [0.033, -0.042, 0.247], estimate_offset: true}
- {name: RSK3, segment: r_shank, offset: [-0.069, -0.033, 0.197], estimate_offset: true}
- {name: RSK4, segment: r_shank, offset: [0.029, -0.047, 0.157], estimate_offset: true}
- {name: RFT1, segment: r_foot, offset: [0.001, 0.001, -0.015], estimate_offset: true}
- {name: RFT2, segment: r_foot, offset: [-0.033, 0.031, 0.031], estimate_offset: true}
- {name: RFT3, segment: r_foot, offset: [-0.059, -0.024, -0.026], estimate_offset: true}
- {name: LTH1, segment: l_thigh, offset: [-0.011, 0.078, 0.239], estimate_offset: true}
- {name: LTH2, segment: l_thigh, offset: [0.083, 0.028, 0.215], estimate_offset: true}
- {name: LTH3, segment: l_thigh, offset: [-0.003, 0.055, 0.151], estimate_offset: true}
- {name: LTH4, segment: l_thigh, offset: [0.097, 0.006, 0.144], estimate_offset: true}
- {name: LSK1, segment: l_shank, offset: [0.001, 0.029, 0.248], estimate_offset: true}
- {name: LSK2, segment: l_shank, offset: [0.05, -0.048, 0.239], estimate_offset: true}
- {name: LSK3, segment: l_shank, offset: [-0.05, 0.023, 0.13], estimate_offset: true}
- {name: LSK4, segment: l_shank, offset: [0.034, -0.023, 0.138], estimate_offset: true}
- {name: LFT1, segment: l_foot, offset: [-0.037, 0.016, -0.019], estimate_offset: true}
- {name: LFT2, segment: l_foot, offset: [-0.081, 0.0, 0.005], estimate_offset: true}
- {name: LFT3, segment: l_foot, offset: [-0.084, 0.032, -0.064], estimate_offset: true}
