# regrasp benchmark scene 13 (scene_gen seed 2021); generated, do not edit
name: bench_13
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
  asset: hammer_05
  X_WO:
    translation: [0.30802757, -0.011653639, 0.000234726]
    rpy_deg: [-0.106103833, -0.302619929, 143.467677716]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.472891953, 0.280871575, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 11.586939631]
target:
  object: target
  grasp:
    p: [0.146269062, 0.020362332, 0.017402116]
    q: [0.122773376, 0.023059962, 0.020471611]
    d: [-0.17126563, -0.62638487, -0.760467013]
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
