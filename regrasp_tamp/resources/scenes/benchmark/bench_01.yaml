# regrasp benchmark scene 1 (scene_gen seed 2021); generated, do not edit
name: bench_01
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
    translation: [0.568408458, 0.278925061, 0.019760969]
    rpy_deg: [-112.419879979, 1.8506e-05, -65.532507614]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.413851056, -0.195080002, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 124.73700806]
- name: bowl_2
  asset: bowl_08
  X_WO:
    translation: [0.329980928, 0.16989814, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, -9.448975504]
target:
  object: target
  grasp:
    p: [-0.017272103, 0.012368002, 0.019272352]
    q: [-0.017082095, -0.012373918, 0.009522409]
    d: [-0.696749566, 0.258348457, -0.6691757]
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
