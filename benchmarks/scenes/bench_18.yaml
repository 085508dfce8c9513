# regrasp benchmark scene 18 (scene_gen seed 2021); generated, do not edit
name: bench_18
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
  grasp:
    p: [0.121591068, 0.008944672, 0.041702265]
    q: [0.12071255, -0.008941329, 0.041252259]
    d: [0.193558864, 0.015173746, -0.980971316]
- name: bowl_1
  asset: bowl_08
  X_WO:
    translation: [0.477812886, 0.115425363, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 167.27580957]
target:
  object: target
  grasp:
    p: [0.112860536, -0.00869595, 0.032267451]
    q: [0.111139047, 0.008903542, 0.034306672]
    d: [0.34872851, 0.141461058, -0.926486479]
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
