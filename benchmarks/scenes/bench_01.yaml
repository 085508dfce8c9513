# regrasp benchmark scene 1 (scene_gen seed 2021); generated, do not edit
name: bench_01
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
  asset: wrench_06
  grasp:
    p: [-0.071367192, -0.008784902, 0.004702985]
    q: [-0.072300681, 0.008784902, 0.003386063]
    d: [0.345216619, -0.051896688, -0.937087093]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.619271472, -0.279973589, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, -102.356072351]
- name: box_2
  asset: box_09
  X_WO:
    translation: [0.393404734, 0.17311262, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -94.646877079]
target:
  object: target
  grasp:
    p: [0.077114845, 0.016439789, 0.002704113]
    q: [0.078547151, -0.016439789, 0.002213377]
    d: [-0.999052485, -0.043521609, 4.5659e-05]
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
