# regrasp benchmark scene 10 (scene_gen seed 2021); generated, do not edit
name: bench_10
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
  asset: spatula_05
  X_WO:
    translation: [0.46358312, -0.158961655, -0.006070278]
    rpy_deg: [0.124117913, 8.842340902, 72.967479433]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.546066725, 0.07726991, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, 135.025249707]
- name: hammer_2
  asset: hammer_05
  X_WO:
    translation: [0.396454361, 0.300207706, 0.000247096]
    rpy_deg: [-0.110904806, -0.295642466, 19.869978174]
target:
  object: target
  grasp:
    p: [0.114894998, -0.000275783, 0.034113364]
    q: [0.115849051, -0.002625232, 0.025204489]
    d: [0.669278588, 0.732988523, -0.121630571]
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
