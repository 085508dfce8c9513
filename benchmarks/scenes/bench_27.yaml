# regrasp benchmark scene 27 (scene_gen seed 2021); generated, do not edit
name: bench_27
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
  asset: wrench_05
  grasp:
    p: [-0.016605033, 0.004752054, 0.005011401]
    q: [-0.016573451, 0.004512438, -0.0]
    d: [-0.497340485, -0.866709319, 0.038306643]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.350735381, 0.096715284, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, 91.527617405]
target:
  object: target
  grasp:
    p: [-0.046997977, 0.002858347, 0.0]
    q: [-0.047972196, 0.002518223, 0.005011401]
    d: [0.350650355, -0.936495119, 0.00460671]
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
