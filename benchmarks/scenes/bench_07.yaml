# regrasp benchmark scene 7 (scene_gen seed 2021); generated, do not edit
name: bench_07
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
    translation: [0.525042136, -0.215939436, 0.024011509]
    rpy_deg: [-179.989536556, -8.805444127, 140.721616064]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.297365829, 0.316572767, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, 112.004125642]
target:
  object: target
  grasp:
    p: [0.095096422, 0.008847029, 0.032907958]
    q: [0.094019078, -0.008842471, 0.031665821]
    d: [0.856034719, -0.015854796, -0.516675125]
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
