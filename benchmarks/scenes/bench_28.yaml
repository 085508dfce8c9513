# regrasp benchmark scene 28 (scene_gen seed 2021); generated, do not edit
name: bench_28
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
    p: [-0.115824044, 0.002452716, 0.021990845]
    q: [-0.116911178, 0.002233316, 0.001504841]
    d: [-0.571042736, 0.820638355, 0.021514752]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.603031333, -0.279949307, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, -50.120304461]
target:
  object: target
  grasp:
    p: [0.098531059, -0.011814727, 0.008503796]
    q: [0.097626968, 0.011814727, 0.008706147]
    d: [-0.638086939, -0.031002185, 0.769339927]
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
