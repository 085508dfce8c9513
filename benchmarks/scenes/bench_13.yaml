# regrasp benchmark scene 13 (scene_gen seed 2021); generated, do not edit
name: bench_13
seed: 2021
table:
  X_WT:
    translation: [0.35, 0.0, 0.0]
    rpy_deg: [0.0, 0.0, 0.0]
robot:
  X_WB:
    translation: [0.0, 0.0, 0.0]
    rpy_deg: [0.0, 0.0, 0.0]
  q0: [0.0, -1.9, 1.9, -1.571, -1.571, 0.0]
objects:
- name: target
  asset: knife_05
  X_WO:
    translation: [0.513376377, -0.314015983, 0.000978009]
    rpy_deg: [0.000204276, 0.128157172, -53.100157008]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.31442931, 0.308200348, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 174.714364283]
target:
  object: target
  grasp:
    p: [0.043087295, 0.010203339, 0.000581688]
    q: [0.044341079, -0.009748553, 0.0]
    d: [0.864119597, 0.039674184, 0.501720322]
cameras:
- name: camera_0
  X_WC:
    translation: [0.874264069, 0.424264069, 0.55]
    rpy_deg: [-132.510447078, 0.0, 135.0]
  width: 320
  height: 240
  fov_y_deg: 55.0
- name: camera_1
  X_WC:
    translation: [0.025735931, 0.424264069, 0.55]
    rpy_deg: [-132.510447078, 0.0, -135.0]
  width: 320
  height: 240
  fov_y_deg: 55.0
- name: camera_2
  X_WC:
    translation: [0.025735931, -0.424264069, 0.55]
    rpy_deg: [-132.510447078, 0.0, -45.0]
  width: 320
  height: 240
  fov_y_deg: 55.0
- name: camera_3
  X_WC:
    translation: [0.874264069, -0.424264069, 0.55]
    rpy_deg: [-132.510447078, 0.0, 45.0]
  width: 320
  height: 240
  fov_y_deg: 55.0
