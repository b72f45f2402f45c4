# Keypoint model for the COCO_17 layout of the pose estimators (gamodel/markerless, docs/markerless.md).
# Joint centres, not skin markers: the keypoints sit on the rod ends (offset zero); the face and the
# feet's extra keypoints are fixed points on the head and foot with small estimated offsets.
# Marker names and order are the layout's keypoint names and order.
# Units: metres, degrees, rad/s^2, pixels. World: Z up; at heading 0 the subject faces +X and +Y is its left.
name: coco_17
description: COCO_17 keypoints (OpenPose / Pose2Sim names) on a 17-segment body from the mid-hip origin.
origin:
  name: a
  position: [0.0, 0.0, 0.95]
  noise: 1.0
  # The root heading, free; the gauge holds the hips' common yaw near 0 (as in two_legs.yaml).
  rotation: {axes: z, noise: 15.0, gauge: [l_hip_z, r_hip_z]}
defaults: {joint_noise: 30.0, radius: 0.05}
# A detector's keypoint error (px at confidence 1), the scale of gamodel.markerless.noise's model.
measurement_noise: 4.0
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
  length: {value: 0.42, estimate: true}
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
  length: {value: 0.42, estimate: true}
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
  length: {value: 0.42, estimate: true}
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
  length: {value: 0.42, estimate: true}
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
- name: trunk
  parent: origin
  length: {value: 0.5, estimate: true}
  direction: [0, 0, 1]
  radius: 0.13
  joint:
    type: ball
    order: yxz
    limits:
    - [-40, 90]
    - [-40, 40]
    - [-60, 60]
    noise: 20.0
- name: head
  parent: trunk
  length: {value: 0.25, estimate: true}
  direction: [0, 0, 1]
  radius: 0.09
  joint:
    type: ball
    order: yxz
    limits:
    - [-60, 60]
    - [-45, 45]
    - [-80, 80]
    noise: 30.0
- name: l_clavicle
  parent: trunk
  length: {value: 0.17, estimate: true}
  direction: [0, 1, 0]
  radius: 0.06
  joint:
    type: swing
    axes: xz
    limits:
    - [-30, 30]
    - [-30, 30]
    noise: 30.0
- name: l_upper_arm
  parent: l_clavicle
  length: {value: 0.29, estimate: true}
  direction: [0, 0, -1]
  radius: 0.05
  joint:
    type: ball
    order: yxz
    # Thoracohumeral ranges of motion (AAOS, Joint Motion: Method of Measuring and Recording,
    # 1965): flexion 180 (y -180), extension 60, abduction 180 (x +180: the arm overhead and
    # behind the head), cross-body adduction within -90. The twist z is free: in this Euler
    # sequence it is not the anatomical axial rotation (Codman's paradox: one posture reached
    # by frontal or by sagittal elevation differs in z by up to 180). Overhead, a posture has
    # two coordinates, (y, x, z) and (y + 180, 180 - x, z + 180); the keypoint tracker moves
    # an estimate that leaves these bounds to the other (gamodel.markerless.charts).
    limits:
    - [-180, 60]
    - [-90, 180]
    - [-180, 180]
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
- name: r_clavicle
  parent: trunk
  length: {value: 0.17, estimate: true}
  direction: [0, -1, 0]
  radius: 0.06
  joint:
    type: swing
    axes: xz
    limits:
    - [-30, 30]
    - [-30, 30]
    noise: 30.0
- name: r_upper_arm
  parent: r_clavicle
  length: {value: 0.29, estimate: true}
  direction: [0, 0, -1]
  radius: 0.05
  joint:
    type: ball
    order: yxz
    # Thoracohumeral ranges of motion (AAOS, Joint Motion: Method of Measuring and Recording,
    # 1965): flexion 180 (y -180), extension 60, abduction 180 (x -180: the arm overhead and
    # behind the head), cross-body adduction within +90. The twist z is free: in this Euler
    # sequence it is not the anatomical axial rotation (Codman's paradox: one posture reached
    # by frontal or by sagittal elevation differs in z by up to 180). Overhead, a posture has
    # two coordinates, (y, x, z) and (y + 180, 180 - x, z + 180); the keypoint tracker moves
    # an estimate that leaves these bounds to the other (gamodel.markerless.charts).
    limits:
    - [-180, 60]
    - [-180, 90]
    - [-180, 180]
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
markers:
- {name: Nose, segment: head, at: proximal, offset: [0.10, 0.0, 0.15], estimate_offset: true}
- {name: LEye, segment: head, at: proximal, offset: [0.08, 0.03, 0.18], estimate_offset: true}
- {name: REye, segment: head, at: proximal, offset: [0.08, -0.03, 0.18], estimate_offset: true}
- {name: LEar, segment: head, at: proximal, offset: [0.0, 0.07, 0.16], estimate_offset: true}
- {name: REar, segment: head, at: proximal, offset: [0.0, -0.07, 0.16], estimate_offset: true}
- {name: LShoulder, segment: l_clavicle}
- {name: RShoulder, segment: r_clavicle}
- {name: LElbow, segment: l_upper_arm}
- {name: RElbow, segment: r_upper_arm}
- {name: LWrist, segment: l_forearm}
- {name: RWrist, segment: r_forearm}
- {name: LHip, segment: l_hip}
- {name: RHip, segment: r_hip}
- {name: LKnee, segment: l_thigh}
- {name: RKnee, segment: r_thigh}
- {name: LAnkle, segment: l_shank}
- {name: RAnkle, segment: r_shank}
