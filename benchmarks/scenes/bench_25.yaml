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
  asset: screwdriver_06
  grasp:
    p: [0.075989144, 0.001912398, 0.016642581]
    q: [0.075855442, -0.002870122, 0.015324387]
    d: [-0.305235846, 0.260959176, -0.915822792]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.496122317, 0.047492864, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 150.103768563]
target:
  object: target
  grasp:
    p: [0.075989144, 0.001912398, 0.016642581]
    q: [0.075855442, -0.002870122, 0.015324387]
    d: [0.378042472, 0.23616191, -0.895160009]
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
