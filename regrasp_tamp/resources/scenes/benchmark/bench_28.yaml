# regrasp benchmark scene 28 (scene_gen seed 2021); generated, do not edit
name: bench_28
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
    translation: [0.665917266, -0.299894496, 0.000988134]
    rpy_deg: [-22.504290242, -0.000233795, -118.914848581]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.48921831, 0.141480666, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, 96.002041156]
target:
  object: target
  grasp:
    p: [-0.007670135, -0.012607461, 0.017285768]
    q: [-0.007596668, 0.011445656, 0.007864798]
    d: [0.170946618, -0.359781867, -0.91724275]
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
