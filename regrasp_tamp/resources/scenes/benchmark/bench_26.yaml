# regrasp benchmark scene 26 (scene_gen seed 2021); generated, do not edit
name: bench_26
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
    translation: [0.49159138, -0.237907155, -0.000642993]
    rpy_deg: [-0.012018171, -0.751146227, 167.387556171]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.450474252, 0.309761064, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 46.4308127]
target:
  object: target
  grasp:
    p: [0.096079371, 0.006680556, 0.003587222]
    q: [0.097960058, 0.00530229, 0.021668961]
    d: [0.342800353, 0.938722115, 0.035898576]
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
