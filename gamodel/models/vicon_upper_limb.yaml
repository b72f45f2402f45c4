# Right arm with thorax and shoulder girdle for the Vicon upper-limb marker set of the ezc3d test
# trial (labels without the subject prefix: Daphnee:EPICl -> EPICl). Skin markers sit off the joint
# centres: every marker has an offset in its segment frame (estimate_offset: true) and the lengths
# are estimated (gamodel fit-model). Units: metres, degrees, rad/s^2, pixels.
# World: Z up, subject faces +X, +Y is the subject's left (the right arm points to -Y).
# Origin a: the sternoclavicular region. Thorax: ball (yaw first, order zyx, wide yaw limits);
# clavicle: swing (elevation, protraction); glenohumeral centre a fixed rod below the clavicle's
# lateral end; upper arm: ball; forearm: ball (flexion, carrying angle, pronation); hand: swing.
# Formerly named upper_limb (that name still loads this model, with a one-line warning).
name: vicon_upper_limb
description: 'Right upper limb: thorax (STER, XIPH, T1, T10), clavicle (ACRO_tip), upper arm (DELT,
  ARMl, EPICl, EPICm), forearm (STYLr, STYLu), hand (INDEX, LASTC, MEDH); offsets and lengths estimated.'
origin:
  name: a
  position: [0.0, 0.0, 0.65]
  noise: 0.5
defaults: {joint_noise: 40.0, radius: 0.04}
measurement_noise: 0.7
segments:
- name: thorax
  parent: origin
  length: 0.05
  direction: [0, 0, -1]
  radius: 0.12
  joint:
    type: ball
    order: zyx
    limits:
    - [-720, 720]
    - [-60, 60]
    - [-45, 45]
    noise: [15.0, 15.0, 15.0]
- name: r_clavicle
  parent: thorax
  length: {value: 0.18, estimate: true}
  direction: [0, -1, 0]
  radius: 0.02
  joint:
    type: swing
    axes: xz
    limits:
    - [-40, 20]
    - [-40, 40]
    noise: 20.0
- name: r_gh
  parent: r_clavicle
  length: {value: 0.02, estimate: true}
  direction: [0, 0, -1]
  radius: 0.03
  joint: fixed
- name: r_upper_arm
  parent: r_gh
  length: {value: 0.31, estimate: true}
  direction: [0, 0, -1]
  radius: 0.045
  joint:
    type: ball
    order: yxz
    limits:
    - [-180, 80]
    - [-150, 40]
    - [-120, 120]
    noise: [60.0, 60.0, 60.0]
- name: r_forearm
  parent: r_upper_arm
  length: {value: 0.265, estimate: true}
  direction: [0, 0, -1]
  radius: 0.035
  joint:
    type: ball
    order: yxz
    limits:
    - [-160, 10]
    - [-40, 40]
    - [-120, 120]
    noise: [80.0, 20.0, 60.0]
- name: r_hand
  parent: r_forearm
  length: 0.06
  direction: [0, 0, -1]
  radius: 0.03
  joint:
    type: swing
    axes: yx
    limits:
    - [-80, 80]
    - [-40, 40]
    noise: 60.0
markers:
- {name: STER, segment: thorax, at: proximal, offset: [0.08, 0.0, 0.02], estimate_offset: true}
- {name: XIPH, segment: thorax, at: proximal, offset: [0.125, 0.015, -0.15], estimate_offset: true}
- {name: T1, segment: thorax, at: proximal, offset: [-0.09, 0.03, 0.0], estimate_offset: true}
- {name: T10, segment: thorax, at: proximal, offset: [-0.08, 0.055, -0.125], estimate_offset: true}
- {name: ACRO_tip, segment: r_clavicle, offset: [0.0, -0.02, 0.01], estimate_offset: true}
- {name: DELT, segment: r_upper_arm, at: proximal, offset: [0.04, -0.04, -0.1], estimate_offset: true}
- {name: ARMl, segment: r_upper_arm, at: proximal, offset: [0.0, -0.05, -0.15], estimate_offset: true}
- {name: EPICl, segment: r_upper_arm, offset: [0.0, -0.035, 0.0], estimate_offset: true}
- {name: EPICm, segment: r_upper_arm, offset: [0.0, 0.035, 0.0], estimate_offset: true}
- {name: STYLr, segment: r_forearm, offset: [0.02, -0.025, 0.0], estimate_offset: true}
- {name: STYLu, segment: r_forearm, offset: [-0.02, 0.025, 0.0], estimate_offset: true}
- {name: INDEX, segment: r_hand, offset: [0.03, -0.02, -0.02], estimate_offset: true}
- {name: LASTC, segment: r_hand, offset: [-0.02, 0.03, -0.02], estimate_offset: true}
- {name: MEDH, segment: r_hand, offset: [0.0, 0.01, 0.0], estimate_offset: true}
