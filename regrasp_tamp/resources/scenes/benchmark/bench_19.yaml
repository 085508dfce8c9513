# regrasp benchmark scene 19 (scene_gen seed 2021); generated, do not edit
name: bench_19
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
  asset: spatula_06
  X_WO:
    translation: [0.605579642, -0.059496806, 0.02404449]
    rpy_deg: [-179.87691649, -8.782278112, 48.935211132]
- name: bowl_1
  asset: bowl_08
  X_WO:
    translation: [0.500218026, 0.317581319, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, -163.129696694]
target:
  object: target
  grasp:
    p: [0.00697159, -0.008530766, 0.016456559]
    q: [0.009736128, 0.008539626, 0.015375585]
    d: [-0.609676499, 0.148047588, 0.77870179]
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
