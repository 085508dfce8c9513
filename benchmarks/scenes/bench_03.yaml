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
  asset: knife_06
  X_WO:
    translation: [0.589130995, -0.154161964, 0.000967519]
    rpy_deg: [-0.084779046, 0.002525795, -118.440587318]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.31411708, 0.101265017, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, -27.962171721]
target:
  object: target
  grasp:
    p: [0.035248455, -0.009049606, 0.0]
    q: [0.031476378, 0.010374141, 0.000261497]
    d: [-0.168297295, -0.045939515, 0.984665213]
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
