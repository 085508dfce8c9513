# regrasp benchmark scene 22 (scene_gen seed 2021); generated, do not edit
name: bench_22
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
  asset: fork_06
  X_WO:
    translation: [0.383547674, 0.279507409, 0.011123742]
    rpy_deg: [-179.998787093, -4.453124103, -176.447365716]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.572436637, 0.31139028, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, 135.102030624]
- name: spoon_2
  asset: spoon_06
  X_WO:
    translation: [0.609658857, -0.250153726, -0.008098685]
    rpy_deg: [-0.010374191, 9.186316926, 10.337202714]
target:
  object: target
  grasp:
    p: [0.032816299, 0.001905373, 0.007601304]
    q: [0.032264469, 0.002116624, 0.011257153]
    d: [-0.357778679, 0.927585918, -0.107604748]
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
