# regrasp benchmark scene 14 (scene_gen seed 2021); generated, do not edit
name: bench_14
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
  asset: spoon_05
  X_WO:
    translation: [0.370210871, 0.208779512, -0.007817709]
    rpy_deg: [-0.009591444, 8.060058173, 14.085903087]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.419388066, -0.272164146, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 77.774851991]
target:
  object: target
  grasp:
    p: [-0.05844074, -0.01702955, 0.012820442]
    q: [-0.058282475, 0.014546591, 0.006994302]
    d: [-0.311391311, 0.173935893, 0.934227893]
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
