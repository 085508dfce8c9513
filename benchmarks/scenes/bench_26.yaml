# regrasp benchmark scene 26 (scene_gen seed 2021); generated, do not edit
name: bench_26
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
  grasp:
    p: [0.091144147, -0.008531961, 0.021432697]
    q: [0.098245969, 0.008293758, 0.031571493]
    d: [0.59153023, 0.218066972, -0.776233717]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.312562866, -0.063468601, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 79.264852526]
- name: box_2
  asset: box_09
  X_WO:
    translation: [0.464049755, -0.316763805, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 95.217141309]
target:
  object: target
  grasp:
    p: [0.091144147, -0.008531961, 0.021432697]
    q: [0.098245969, 0.008293758, 0.031571493]
    d: [-0.179824282, 0.562276998, -0.807160334]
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
