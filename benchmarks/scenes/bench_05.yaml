# regrasp benchmark scene 5 (scene_gen seed 2021); generated, do not edit
name: bench_05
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
    translation: [0.450124617, 0.110749291, 0.011762272]
    rpy_deg: [-109.037025327, 0.002562294, -133.375384381]
- name: bowl_1
  asset: bowl_08
  X_WO:
    translation: [0.350575489, -0.300783627, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 95.934942591]
target:
  object: target
  grasp:
    p: [0.031804247, 0.009746859, -0.0]
    q: [0.028801226, -0.010374141, 0.002522499]
    d: [-0.393094116, -0.05638873, -0.917767578]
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
