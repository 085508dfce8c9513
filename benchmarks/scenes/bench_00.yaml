# regrasp benchmark scene 0 (scene_gen seed 2021); generated, do not edit
name: bench_00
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
  grasp:
    p: [0.138353385, -0.038582342, 0.025256183]
    q: [0.142386498, -0.032588206, -0.0]
    d: [-0.929580705, -0.296627128, -0.218842545]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.308086416, -0.110998918, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 109.682748655]
target:
  object: target
  grasp:
    p: [0.142830439, -0.009778256, -0.0]
    q: [0.139744803, -0.011858503, 0.025256183]
    d: [-0.944385728, -0.297600558, -0.139891042]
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
