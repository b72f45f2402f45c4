# Lower body for the BTS / Davis-protocol marker set (Davis, Ounpuu, Tyburski & Gage 1991, Hum.
# Mov. Sci. 10:575-587, as the BTS SMART gait software labels it; often called "Plug-in-Gait-like",
# but it is not Plug-in Gait: that is plugin_gait_lower). Formerly named pig_lower (that name still
# loads this model, with a warning). Markers: pelvis SACR (sacrum), RASI/LASI (ASIS); thigh KNE
# (lateral femoral epicondyle) and KNB (the thigh wand/bar); shank TTU (tibial tuberosity, BTS
# RATT/LATT), SC1/SC2 (BTS SCR1/SCR2, SCL1/SCL2: shank markers) and SHB (the shank bar, BTS
# 'r bar 2'); foot HEE (heel) and MET (5th metatarsal head). The BTS labels ('r knee 1', 'l heel',
# ...) are each marker's aliases, so fit-model matches a BTS C3D without --map. The shared BTS file
# is Y up: render and fit turn it Z up first. Every marker has an estimated offset in its segment
# frame; lengths are estimated. The default offsets are rounded typical values placed by the
# marker descriptions above (not a fit to a subject): fit-model fits the subject's own. Units: metres, degrees, rad/s^2, pixels. World: Z up,
# subject faces +X, +Y is the subject's left (at zero angles).
name: bts_davis_lower
description: 'BTS/Davis-protocol lower body: pelvis (SACR, RASI, LASI), thighs (KNE,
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
- {name: SACR, segment: pelvis, offset: [-0.1, 0.0, 0.06], estimate_offset: true, aliases: ['sacrum']}
- {name: RASI, segment: pelvis, offset: [0.09, -0.11, 0.03], estimate_offset: true, aliases: ['r asis']}
- {name: LASI, segment: pelvis, offset: [0.09, 0.11, 0.03], estimate_offset: true, aliases: ['l asis']}
- {name: LKNE, segment: l_thigh, offset: [-0.01, 0.05, 0.0], estimate_offset: true, aliases: ['l knee 1']}
- {name: LKNB, segment: l_thigh, offset: [0.06, 0.02, 0.02], estimate_offset: true, aliases: ['l bar 1']}
- {name: LTTU, segment: l_shank, offset: [0.04, 0.01, 0.29], estimate_offset: true, aliases: ['LATT']}
- {name: LSC1, segment: l_shank, offset: [0.0, 0.03, 0.16], estimate_offset: true, aliases: ['SCL1']}
- {name: LSC2, segment: l_shank, offset: [0.0, 0.0, 0.11], estimate_offset: true, aliases: ['SCL2']}
- {name: LSHB, segment: l_shank, offset: [0.03, 0.02, 0.1], estimate_offset: true, aliases: ['l bar 2']}
- {name: LHEE, segment: l_foot, at: proximal, offset: [-0.06, 0.0, -0.05], estimate_offset: true, aliases: ['l heel']}
- {name: LMET, segment: l_foot, offset: [0.02, 0.03, -0.04], estimate_offset: true, aliases: ['l met']}
- {name: RKNE, segment: r_thigh, offset: [-0.01, -0.05, 0.0], estimate_offset: true, aliases: ['r knee 1']}
- {name: RKNB, segment: r_thigh, offset: [0.06, -0.02, 0.02], estimate_offset: true, aliases: ['r bar 1']}
- {name: RTTU, segment: r_shank, offset: [0.04, -0.01, 0.29], estimate_offset: true, aliases: ['RATT']}
- {name: RSC1, segment: r_shank, offset: [0.0, -0.03, 0.16], estimate_offset: true, aliases: ['SCR1']}
- {name: RSC2, segment: r_shank, offset: [0.0, -0.0, 0.11], estimate_offset: true, aliases: ['SCR2']}
- {name: RSHB, segment: r_shank, offset: [0.03, -0.02, 0.1], estimate_offset: true, aliases: ['r bar 2']}
- {name: RHEE, segment: r_foot, at: proximal, offset: [-0.06, -0.0, -0.05], estimate_offset: true, aliases: ['r heel']}
- {name: RMET, segment: r_foot, offset: [0.02, -0.03, -0.04], estimate_offset: true, aliases: ['r met']}
