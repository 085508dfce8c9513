# regrasp benchmark scene 29 (scene_gen seed 2021); generated, do not edit
name: bench_29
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
  asset: corkscrew_05
  X_WO:
    translation: [0.313487347, -0.185401937, -0.001713768]
    rpy_deg: [0.108671913, 4.194107657, 48.828827769]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.310455425, 0.128006876, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, -20.50561818]
- name: bowl_2
  asset: bowl_08
  X_WO:
    translation: [0.608563568, -0.032919945, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 56.151885497]
target:
  object: target
  grasp:
    p: [0.043910806, 0.00344289, 0.017492234]
    q: [0.038932848, -0.002354845, 0.00686318]
    d: [-0.162377933, -0.832288214, 0.530028052]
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
