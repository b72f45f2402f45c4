# Two arms from the mid-shoulder origin a (the paper's golf swing).
# Units: metres, degrees, rad/s^2, pixels. World: Z up; at heading 0 the subject faces +X and +Y is its left.
name: two_arms
description: 'Both arms from an origin at mid-shoulders (the paper''s golf swing): shoulder rods (swing), upper
  arms (ball), elbows (hinge), hands (ball: forearm twist, wrist flexion, deviation).'
origin:
  name: a
  position: [0.0, 0.0, 1.4]
  noise: 0.5
  # The root heading (not in the paper: its models face +X only); below the root the paper's joints
  # are unchanged. Free (no limits), so a turning subject never wraps. The gauge holds the mean
  # yaw of the rods below it near 0 (the heading is their common part, so its noise is theirs:
  # a golf swing turns the shoulders fast); tilt is the shoulders' swing.
  rotation: {axes: z, noise: 40.0, gauge: [l_shoulder_z, r_shoulder_z]}
defaults: {joint_noise: 60.0, radius: 0.045}
measurement_noise: 0.5
segments:
- name: l_shoulder
  parent: origin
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
  parent: l_shoulder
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
- name: r_shoulder
  parent: origin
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
  parent: r_shoulder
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
- {name: l_shoulder, segment: l_shoulder}
- {name: l_elbow, segment: l_upper_arm}
- {name: l_wrist, segment: l_forearm}
- {name: l_hand, segment: l_hand}
- {name: r_shoulder, segment: r_shoulder}
- {name: r_elbow, segment: r_upper_arm}
- {name: r_wrist, segment: r_forearm}
- {name: r_hand, segment: r_hand}
