# regrasp benchmark scene 25 (scene_gen seed 2021); generated, do not edit
name: bench_25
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
  asset: hammer_06
  X_WO:
    translation: [0.335902897, -0.096006603, -0.000683924]
    rpy_deg: [0.116109349, -0.726880606, -85.441495446]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.597300727, -0.248601272, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 33.571482]
target:
  object: target
  grasp:
    p: [0.097911154, -0.012028498, 0.00782225]
    q: [0.096143202, 0.012028498, 0.009091298]
    d: [-0.484183481, -0.081537841, 0.871158962]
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
