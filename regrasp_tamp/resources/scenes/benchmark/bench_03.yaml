# regrasp benchmark scene 3 (scene_gen seed 2021); generated, do not edit
name: bench_03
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
  grasp:
    p: [0.122773376, 0.031739408, 0.010754621]
    q: [0.146269062, 0.035845432, 0.01216802]
    d: [-0.058078323, -0.011283956, 0.998248256]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.452446361, -0.226739435, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, -0.623436935]
target:
  object: target
  grasp:
    p: [0.133202056, 0.005296316, 0.023495686]
    q: [0.131975247, 0.004781008, 0.0]
    d: [0.097831961, -0.99506256, 0.016715535]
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
