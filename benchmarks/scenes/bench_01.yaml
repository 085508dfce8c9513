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
  asset: screwdriver_05
  X_WO:
    translation: [0.57953755, 0.234490505, 0.02681306]
    rpy_deg: [-157.475195911, -0.000180066, -40.168984593]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.539022839, -0.0661686, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 54.00692687]
target:
  object: target
  grasp:
    p: [0.083514233, 0.000302348, 0.016480269]
    q: [0.083116629, 0.001367006, 0.01182107]
    d: [-0.394897288, -0.902385375, -0.1725015]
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
