# regrasp benchmark scene 8 (scene_gen seed 2021); generated, do not edit
name: bench_08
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
  asset: screwdriver_06
  X_WO:
    translation: [0.333198899, -0.231552793, 0.000990665]
    rpy_deg: [22.639492497, -0.005961245, 128.916113366]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.618588758, 0.240111625, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, -163.421825061]
- name: mug_2
  asset: mug_09
  X_WO:
    translation: [0.594173455, -0.010626731, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, -72.324891904]
target:
  object: target
  grasp:
    p: [0.071433018, 0.000323068, 0.011476403]
    q: [0.070670236, -0.001753688, 0.016839238]
    d: [-0.134766345, -0.917407744, -0.374434325]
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
