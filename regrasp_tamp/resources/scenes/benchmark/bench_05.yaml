# regrasp benchmark scene 5 (scene_gen seed 2021); generated, do not edit
name: bench_05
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
  asset: spatula_06
  X_WO:
    translation: [0.528351613, -0.183353155, 0.023979071]
    rpy_deg: [-179.998218693, -8.71507591, -148.977510347]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.591464902, 0.156079541, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 84.335021284]
- name: bowl_2
  asset: bowl_09
  X_WO:
    translation: [0.342218252, 0.311741425, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 30.458031017]
target:
  object: target
  grasp:
    p: [-0.022576412, 0.008424828, 0.011097398]
    q: [-0.020196819, -0.00843346, 0.011679999]
    d: [-0.511381838, -0.101672525, -0.853317827]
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
