# regrasp benchmark scene 25 (scene_gen seed 2021); generated, do not edit
name: bench_25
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
  grasp:
    p: [-0.026238526, -0.004013233, 0.01338767]
    q: [-0.026737279, -0.003625738, 0.009798872]
    d: [-0.020811461, -0.994310581, -0.104466988]
- name: bowl_1
  asset: bowl_08
  X_WO:
    translation: [0.412782, -0.297957611, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 162.500761137]
target:
  object: target
  grasp:
    p: [-0.026238526, -0.004013233, 0.01338767]
    q: [-0.026737279, -0.003625738, 0.009798872]
    d: [-0.35828293, -0.932226499, -0.050863511]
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
