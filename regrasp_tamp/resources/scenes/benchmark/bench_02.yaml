# regrasp benchmark scene 2 (scene_gen seed 2021); generated, do not edit
name: bench_02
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
  asset: screwdriver_05
  X_WO:
    translation: [0.484729435, 0.234086774, 0.019256328]
    rpy_deg: [-112.525725556, -2.6983e-05, 10.971877055]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.40099997, -0.267283619, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, 168.288465931]
- name: mug_2
  asset: mug_09
  X_WO:
    translation: [0.354035543, 0.029175575, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 153.44087375]
target:
  object: target
  grasp:
    p: [-0.037909402, -0.007255544, 0.024950065]
    q: [-0.038347845, 0.007592305, 0.003144836]
    d: [0.763717533, -0.526344616, -0.373760452]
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
