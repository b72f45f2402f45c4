# A whole body from the mid-hip origin a: legs, lumbar and thoracic spine, neck, head, clavicles, arms.
# Units: metres, degrees, rad/s^2, pixels. World: Z up; at heading 0 the subject faces +X and +Y is its left.
name: full_body
description: A whole body (20 segments, 22 markers) from the mid-hip origin, to prove generation scales.
origin:
  name: a
  position: [0.0, 0.0, 0.92]
  noise: 1.0
  # The root heading (not in the paper: its models face +X only); below the root the paper's joints
  # are unchanged. Free (no limits), so a turning subject never wraps. The gauge holds the mean
  # yaw of the rods below it near 0 (the heading is their common part, so its noise is theirs:
  # a golf swing turns the shoulders fast); tilt is the hips' swing.
  rotation: {axes: z, noise: 15.0, gauge: [l_hip_z, r_hip_z]}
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
- name: r_hip
  parent: origin
  length: {value: 0.09, estimate: true}
  direction: [0, -1, 0]
  radius: 0.06
  joint:
    type: swing
    axes: xz
    limits:
    - [-30, 30]
    - [-35, 35]
    noise: 15.0
- name: r_thigh
  parent: r_hip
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
- name: r_shank
  parent: r_thigh
  length: {value: 0.43, estimate: true}
  direction: [0, 0, -1]
  radius: 0.05
  joint:
    type: hinge
    axis: [0, 1, 0]
    limits:
    - [0, 150]
    noise: 60.0
- name: r_foot
  parent: r_shank
  length: {value: 0.17, estimate: true}
  direction: [0.88, 0, -0.475]
  radius: 0.04
  joint:
    type: hinge
    axis: [0, 1, 0]
    limits:
    - [-50, 50]
    noise: 60.0
- name: lumbar
  parent: origin
  length: {value: 0.22, estimate: true}
  direction: [0, 0, 1]
  radius: 0.12
  joint:
    type: ball
    order: yxz
    limits:
    - [-60, 30]
    - [-30, 30]
    - [-40, 40]
    noise: 20.0
- name: thorax
  parent: lumbar
  length: {value: 0.26, estimate: true}
  direction: [0, 0, 1]
  radius: 0.13
  joint:
    type: ball
    order: yxz
    limits:
    - [-40, 20]
    - [-30, 30]
    - [-40, 40]
    noise: 20.0
- name: neck
  parent: thorax
  length: {value: 0.1, estimate: true}
  direction: [0, 0, 1]
  radius: 0.05
  joint:
    type: swing
    axes: yx
    limits:
    - [-50, 50]
    - [-40, 40]
    noise: 30.0
- name: head
  parent: neck
  length: {value: 0.18, estimate: true}
  direction: [0, 0, 1]
  radius: 0.09
  joint:
    type: ball
    order: yxz
    limits:
    - [-50, 50]
    - [-40, 40]
    - [-80, 80]
    noise: 30.0
- name: l_clavicle
  parent: thorax
  length: {value: 0.18, estimate: true}
  direction: [0, 1, 0]
  radius: 0.06
  joint:
    type: swing
    axes: xz
    limits:
    - [-35, 35]
    - [-80, 80]
    noise: 40.0
- name: l_upper_arm
  parent: l_clavicle
  length: {value: 0.3, estimate: true}
  direction: [0, 0, -1]
  radius: 0.05
  joint:
    type: ball
    order: yxz
    limits:
    - [-180, 60]
    - [-120, 120]
    - [-90, 90]
    noise: [80.0, 80.0, 60.0]
- name: l_forearm
  parent: l_upper_arm
  length: {value: 0.26, estimate: true}
  direction: [0, 0, -1]
  radius: 0.04
  joint:
    type: hinge
    axis: [0, -1, 0]
    limits:
    - [0, 150]
    noise: 100.0
- name: l_hand
  parent: l_forearm
  length: {value: 0.09, estimate: true}
  direction: [0, 0, -1]
  radius: 0.035
  joint:
    type: ball
    order: zyx
    limits:
    - [-90, 90]
    - [-80, 80]
    - [-45, 45]
    noise: [150.0, 200.0, 150.0]
- name: r_clavicle
  parent: thorax
  length: {value: 0.18, estimate: true}
  direction: [0, -1, 0]
  radius: 0.06
  joint:
    type: swing
    axes: xz
    limits:
    - [-35, 35]
    - [-80, 80]
    noise: 40.0
- name: r_upper_arm
  parent: r_clavicle
  length: {value: 0.3, estimate: true}
  direction: [0, 0, -1]
  radius: 0.05
  joint:
    type: ball
    order: yxz
    limits:
    - [-180, 60]
    - [-120, 120]
    - [-90, 90]
    noise: [80.0, 80.0, 60.0]
- name: r_forearm
  parent: r_upper_arm
  length: {value: 0.26, estimate: true}
  direction: [0, 0, -1]
  radius: 0.04
  joint:
    type: hinge
    axis: [0, -1, 0]
    limits:
    - [0, 150]
    noise: 100.0
- name: r_hand
  parent: r_forearm
  length: {value: 0.09, estimate: true}
  direction: [0, 0, -1]
  radius: 0.035
  joint:
    type: ball
    order: zyx
    limits:
    - [-90, 90]
    - [-80, 80]
    - [-45, 45]
    noise: [150.0, 200.0, 150.0]
markers:
- {name: l_hip, segment: l_hip}
- {name: l_knee, segment: l_thigh}
- {name: l_ankle, segment: l_shank}
- {name: l_toe, segment: l_foot}
- {name: r_hip, segment: r_hip}
- {name: r_knee, segment: r_thigh}
- {name: r_ankle, segment: r_shank}
- {name: r_toe, segment: r_foot}
- name: l_heel
  segment: l_foot
  at: proximal
  offset: [-0.06, 0.0, -0.07]
- name: r_heel
  segment: r_foot
  at: proximal
  offset: [-0.06, 0.0, -0.07]
- name: sacrum
  segment: lumbar
  at: proximal
  offset: [-0.1, 0, 0.02]
- {name: c7, segment: thorax}
- {name: head_top, segment: head}
- name: forehead
  segment: head
  offset: [0.09, 0, -0.08]
- {name: l_shoulder, segment: l_clavicle}
- {name: l_elbow, segment: l_upper_arm}
- {name: l_wrist, segment: l_forearm}
- {name: l_hand, segment: l_hand}
- {name: r_shoulder, segment: r_clavicle}
- {name: r_elbow, segment: r_upper_arm}
- {name: r_wrist, segment: r_forearm}
- {name: r_hand, segment: r_hand}
