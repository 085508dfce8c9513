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
  asset: spatula_06
  grasp:
    p: [0.027600314, 0.00860336, 0.018142646]
    q: [0.030931481, -0.008615507, 0.019054324]
    d: [-0.358536072, -0.01994743, 0.93330273]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.359550867, -0.174803435, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, -109.337205948]
target:
  object: target
  grasp:
    p: [0.093959226, 0.008842107, 0.031430816]
    q: [0.093603155, -0.008842929, 0.034522747]
    d: [0.656427031, -0.142726794, -0.740764885]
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
