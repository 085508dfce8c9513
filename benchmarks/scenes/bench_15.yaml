# regrasp benchmark scene 15 (scene_gen seed 2021); generated, do not edit
name: bench_15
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
  asset: knife_06
  X_WO:
    translation: [0.523098055, 0.294468633, 0.000971136]
    rpy_deg: [-0.100681328, 0.009133182, 8.477696008]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.592830902, 0.031878676, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -103.374899693]
- name: bowl_2
  asset: bowl_09
  X_WO:
    translation: [0.340570617, -0.244000523, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 117.769497751]
target:
  object: target
  grasp:
    p: [-0.047949198, 0.001767137, 0.0]
    q: [-0.048444145, 0.001198354, 0.010531074]
    d: [0.526415488, 0.847299238, 0.07050344]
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
