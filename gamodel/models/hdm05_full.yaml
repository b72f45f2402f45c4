# Full body for the CMU / HDM05 41-marker set (Vicon; the CMU Graphics Lab Motion Capture Database
# marker guide, mocap.cs.cmu.edu, and HDM05: Mueller et al. 2007, Tech. Rep. CG-2007-2, Univ. Bonn;
# C3D labels without the subject prefix: meinard:LFHD -> LFHD). Checked on the shared CMU karate
# (CMU_135_02_karate.c3d) and HDM05 recordings. Marker placement (much as Plug-in Gait's):
# - head: LFHD/RFHD front, LBHD/RBHD back of the head;
# - trunk: C7, T10 (spinous processes), CLAV (jugular notch), STRN (sternum, xiphoid), RBAC (right
#   back, on the scapula; Plug-in Gait's RBAK, which is an alias);
# - arms: SHO (acromion), UPA (upper arm), ELB (lateral elbow), FRM (forearm), WRA/WRB (wrist,
#   thumb and little finger side), FIN (hand, 2nd metacarpal head);
# - lower body: as hdm05_lower (LFWT RFWT LBWT RBWT front/back waist, {L,R}THI KNE SHN ANK HEE TOE
#   MT5), whose segments and defaults (rounded values fitted to the HDM05 subject) are copied here,
#   with two changes below: a toe segment for TOE and the AAOS hip ranges. (hdm05_lower keeps its
#   rigid foot and walking ranges: with the toe hinge, the tracker's label-free start-up on HDM05
#   walking, tests/test_track_init_real.py, picked a wrong labelling.)
# Pelvis: a ball joint at the origin (yaw first, order zyx, wide yaw limits: the root heading).
# Upper body (the same chain as in the other full-body model): a fixed lumbar rod 0.10 m up from
# the hip-joint-centre midpoint (about L5/S1), the thorax a ball joint there (order yxz: flexion
# positive forward, lateral bend, axial twist) up to the midpoint between the shoulder joint
# centres; the head a ball joint at that point, its rod (estimated) to the head centre at ear
# level; each clavicle a swing (elevation, protraction) from that point to the glenohumeral centre
# (estimated, 0.17 m); the upper arm a ball (free: an arm may reach above the head), the forearm
# a ball (flexion, carrying angle, pronation), the hand a swing (flexion, deviation) with a fixed
# 0.07 m rod. Default upper-body values are a generic adult (H = 1.75 m; not fitted to any
# recording): segment lengths from Winter (2009, Biomechanics and Motor Control of Human
# Movement, 4th ed.: upper arm 0.186 H, forearm 0.146 H, shoulder height 0.818 H, C7 0.87 H),
# shoulder joint centres 0.17 m from the midline and 0.05 m below the acromion; marker offsets
# from the placements above with 14 mm markers: C7 0.09 m behind and 0.08 m above the shoulder-
# centre midpoint, CLAV 0.07 m ahead, T10/STRN 0.18/0.15 m below, FHD/BHD 0.09 m ahead of/behind
# the head centre and 0.055 m to each side, ELB 0.045 m lateral of the elbow centre, WRA/WRB
# 0.035 m either side of the wrist centre (thumb forward at zero angles), UPA/FRM 0.05/0.04 m
# lateral on the lower/upper part of the segment. Every offset and estimated length is fitted to
# the subject by gamodel fit-model.
# Hip limits (flexion -120 to extension 45, abduction 45, adduction 30, rotation +-60) and the
# toes' (MTP extension 70, flexion 45) are the American Academy of Orthopaedic Surgeons' normal
# ranges (AAOS 1965, Joint Motion: Method of Measuring and Recording; extension kept at 45, a
# walking stride's trailing leg with the pelvis tilted). Toes: TOE rides on a toe segment hinged at
# the metatarsophalangeal joints (Bojsen-Moller 1979's transverse axis, through the 1st and 2nd
# metatarsal heads: axis [0, 1, 0] of the foot frame), 0.054 m ahead of and below the foot rod's
# end (the MTP joint centre about 0.15 m ahead of and 0.045 m below the ankle centre, at the MT5
# marker's height). The CMU karate subject's TOE marker rides on the toes (8 cm ahead of MT5; its
# distance to HEE varies by 6 cm as the toes are pulled back for a kick), HDM05's on the forefoot
# over the metatarsal heads (it moves with MT5); a toe hinge fits both. Its default offset puts
# the marker on the dorsum 2.5 cm above the joint: with one marker on the toe, the offset's
# direction about the hinge and the toe angle trade freely (fit-model holds that direction at the
# YAML value), so the YAML direction is what makes the fitted toe angle 0 with the toes straight.
# Axes of every segment at zero angles: +X forward, +Y the subject's left, +Z up (the arms hang,
# palms to the thighs); a right-side offset mirrors the left one's Y. Units: metres, degrees,
# rad/s^2, pixels.
name: hdm05_full
description: 'CMU/HDM05 41-marker full body: pelvis (LFWT, RFWT, LBWT, RBWT), legs (THI, KNE, SHN, ANK, HEE, MT5, TOE on the toes), thorax (C7, T10, CLAV, STRN, RBAC), head (FHD, BHD), arms (SHO, UPA, ELB, FRM, WRA, WRB, FIN); per-marker offsets and lengths estimated.'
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
    - [-30, 45]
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
    - [-45, 30]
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
- name: sacrum
  parent: pelvis
  length: 0.1
  direction: [0, 0, 1]
  radius: 0.1
  joint: fixed
- name: lumbar
  parent: sacrum
  length: {value: 0.15, estimate: true}
  direction: [0, 0, 1]
  radius: 0.12
  joint: 
    type: ball
    order: yxz
    limits:
    - [-45, 60]
    - [-40, 40]
    - [-45, 45]
    noise: [20.0, 20.0, 20.0]
- name: thorax
  parent: lumbar
  length: {value: 0.25, estimate: true}
  direction: [0, 0, 1]
  radius: 0.13
  joint: 
    type: ball
    order: yxz
    limits:
    - [-45, 60]
    - [-40, 40]
    - [-45, 45]
    noise: [20.0, 20.0, 20.0]
- name: neck
  parent: thorax
  length: {value: 0.1, estimate: true}
  direction: [0, 0, 1]
  radius: 0.05
  joint: 
    type: ball
    order: yxz
    limits:
    - [-60, 60]
    - [-45, 45]
    - [-60, 60]
    noise: [40.0, 40.0, 40.0]
- name: head
  parent: neck
  length: {value: 0.12, estimate: true}
  direction: [0, 0, 1]
  radius: 0.09
  joint: 
    type: ball
    order: yxz
    limits:
    - [-60, 60]
    - [-45, 45]
    - [-60, 60]
    noise: [40.0, 40.0, 40.0]
- name: l_clav
  parent: thorax
  length: {value: 0.17, estimate: true}
  direction: [0, 1, 0]
  radius: 0.04
  joint: 
    type: swing
    axes: xz
    limits:
    - [-30, 60]
    - [-45, 45]
    noise: [20.0, 20.0]
- name: l_uarm
  parent: l_clav
  length: {value: 0.29, estimate: true}
  direction: [0, 0, -1]
  radius: 0.045
  joint: 
    type: ball
    order: yxz
    limits:
    - [-180, 180]
    - [-180, 180]
    - [-150, 150]
    noise: [80.0, 80.0, 80.0]
- name: l_farm
  parent: l_uarm
  length: {value: 0.26, estimate: true}
  direction: [0, 0, -1]
  radius: 0.035
  joint: 
    type: ball
    order: yxz
    limits:
    - [-165, 10]
    - [-35, 35]
    - [-150, 150]
    noise: [100.0, 40.0, 100.0]
- name: l_hand
  parent: l_farm
  length: 0.07
  direction: [0, 0, -1]
  radius: 0.03
  joint: 
    type: swing
    axes: yx
    limits:
    - [-90, 90]
    - [-45, 45]
    noise: [80.0, 60.0]
- name: r_clav
  parent: thorax
  length: {value: 0.17, estimate: true}
  direction: [0, -1, 0]
  radius: 0.04
  joint: 
    type: swing
    axes: xz
    limits:
    - [-60, 30]
    - [-45, 45]
    noise: [20.0, 20.0]
- name: r_uarm
  parent: r_clav
  length: {value: 0.29, estimate: true}
  direction: [0, 0, -1]
  radius: 0.045
  joint: 
    type: ball
    order: yxz
    limits:
    - [-180, 180]
    - [-180, 180]
    - [-150, 150]
    noise: [80.0, 80.0, 80.0]
- name: r_farm
  parent: r_uarm
  length: {value: 0.26, estimate: true}
  direction: [0, 0, -1]
  radius: 0.035
  joint: 
    type: ball
    order: yxz
    limits:
    - [-165, 10]
    - [-35, 35]
    - [-150, 150]
    noise: [100.0, 40.0, 100.0]
- name: r_hand
  parent: r_farm
  length: 0.07
  direction: [0, 0, -1]
  radius: 0.03
  joint: 
    type: swing
    axes: yx
    limits:
    - [-90, 90]
    - [-45, 45]
    noise: [80.0, 60.0]
- name: l_mtp
  parent: l_foot
  length: 0.054
  direction: [0.55, 0, -0.83]
  radius: 0.03
  joint: fixed
- name: l_toe
  parent: l_mtp
  length: 0.04
  direction: [1, 0, 0]
  radius: 0.025
  joint:
    type: hinge
    axis: [0, 1, 0]
    limits: [-70, 45]
    noise: 60.0
- name: r_mtp
  parent: r_foot
  length: 0.054
  direction: [0.55, 0, -0.83]
  radius: 0.03
  joint: fixed
- name: r_toe
  parent: r_mtp
  length: 0.04
  direction: [1, 0, 0]
  radius: 0.025
  joint:
    type: hinge
    axis: [0, 1, 0]
    limits: [-70, 45]
    noise: 60.0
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
- {name: LTOE, segment: l_toe, at: proximal, offset: [0.01, 0.0, 0.025], estimate_offset: true}
- {name: LMT5, segment: l_foot, offset: [0.027, 0.055, -0.045], estimate_offset: true}
- {name: RTHI, segment: r_thigh, offset: [0.03, -0.06, 0.34], estimate_offset: true}
- {name: RKNE, segment: r_thigh, offset: [0.005, -0.048, 0.02], estimate_offset: true}
- {name: RSHN, segment: r_shank, offset: [-0.01, -0.04, 0.21], estimate_offset: true}
- {name: RANK, segment: r_shank, offset: [-0.012, -0.02, 0.07], estimate_offset: true}
- {name: RHEE, segment: r_foot, at: proximal, offset: [-0.08, 0.04, -0.005], estimate_offset: true}
- {name: RTOE, segment: r_toe, at: proximal, offset: [0.01, 0.0, 0.025], estimate_offset: true}
- {name: RMT5, segment: r_foot, offset: [0.027, -0.055, -0.045], estimate_offset: true}
- {name: C7, segment: neck, at: proximal, offset: [-0.09, 0, 0.08], estimate_offset: true}
- {name: T10, segment: lumbar, offset: [-0.11, 0, 0.07], estimate_offset: true}
- {name: CLAV, segment: thorax, offset: [0.07, 0, 0.03], estimate_offset: true}
- {name: STRN, segment: thorax, offset: [0.11, 0, -0.15], estimate_offset: true}
- {name: RBAC, aliases: [RBAK], segment: thorax, offset: [-0.11, -0.09, -0.08], estimate_offset: true}
- {name: LFHD, segment: head, offset: [0.09, 0.055, 0.06], estimate_offset: true}
- {name: LBHD, segment: head, offset: [-0.09, 0.055, 0.04], estimate_offset: true}
- {name: RFHD, segment: head, offset: [0.09, -0.055, 0.06], estimate_offset: true}
- {name: RBHD, segment: head, offset: [-0.09, -0.055, 0.04], estimate_offset: true}
- {name: LSHO, segment: l_clav, offset: [0, 0.01, 0.045], estimate_offset: true}
- {name: LUPA, segment: l_uarm, offset: [-0.01, 0.05, 0.13], estimate_offset: true}
- {name: LELB, segment: l_uarm, offset: [0, 0.045, 0], estimate_offset: true}
- {name: LFRM, segment: l_farm, offset: [0, 0.04, 0.12], estimate_offset: true}
- {name: LWRA, segment: l_farm, offset: [0.035, 0.01, 0], estimate_offset: true}
- {name: LWRB, segment: l_farm, offset: [-0.035, 0, 0], estimate_offset: true}
- {name: LFIN, segment: l_hand, offset: [0.02, 0.015, 0], estimate_offset: true}
- {name: RSHO, segment: r_clav, offset: [0, -0.01, 0.045], estimate_offset: true}
- {name: RUPA, segment: r_uarm, offset: [-0.01, -0.05, 0.13], estimate_offset: true}
- {name: RELB, segment: r_uarm, offset: [0, -0.045, 0], estimate_offset: true}
- {name: RFRM, segment: r_farm, offset: [0, -0.04, 0.12], estimate_offset: true}
- {name: RWRA, segment: r_farm, offset: [0.035, -0.01, 0], estimate_offset: true}
- {name: RWRB, segment: r_farm, offset: [-0.035, 0, 0], estimate_offset: true}
- {name: RFIN, segment: r_hand, offset: [0.02, -0.015, 0], estimate_offset: true}
