# regrasp benchmark scene 8 (scene_gen seed 2021); generated, do not edit
name: bench_08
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
    translation: [0.590320676, -0.033408941, 0.000968655]
    rpy_deg: [-0.082927529, 0.026094376, -49.729136935]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.3148855, 0.004411774, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -34.738995627]
target:
  object: target
  grasp:
    p: [-0.011600852, 0.000962969, 0.013844904]
    q: [-0.011161499, 0.000296983, -0.0]
    d: [0.038653507, -0.998038959, 0.049235574]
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
