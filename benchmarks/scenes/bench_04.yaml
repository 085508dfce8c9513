# regrasp benchmark scene 4 (scene_gen seed 2021); generated, do not edit
name: bench_04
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
  asset: fork_05
  X_WO:
    translation: [0.338637482, -0.032972617, -0.002245425]
    rpy_deg: [-0.123699936, 6.006401641, 25.457606061]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.500283047, 0.306022885, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, -40.58411535]
- name: bowl_2
  asset: bowl_08
  X_WO:
    translation: [0.573093105, -0.008797385, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, -174.66587254]
target:
  object: target
  grasp:
    p: [0.054489482, -0.004331948, 0.012720235]
    q: [0.054407047, 0.005823038, 0.010725485]
    d: [-0.441685093, 0.169473558, 0.881018156]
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
