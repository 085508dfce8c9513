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
  asset: corkscrew_05
  grasp:
    p: [-0.023783087, 0.02487564, 0.011167312]
    q: [-0.047761055, 0.025222933, 0.013118628]
    d: [0.077386175, -0.173444538, 0.981798539]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.50431162, -0.072271913, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 165.538668644]
target:
  object: target
  grasp:
    p: [-0.023867278, -0.029107259, 0.013622056]
    q: [-0.047390305, -0.031318412, 0.009383595]
    d: [-0.169608632, 0.850721346, 0.497499852]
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
