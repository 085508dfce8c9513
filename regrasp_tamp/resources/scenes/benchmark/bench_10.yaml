# regrasp benchmark scene 10 (scene_gen seed 2021); generated, do not edit
name: bench_10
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
  asset: corkscrew_05
  X_WO:
    translation: [0.45551796, 0.155711331, -0.001755427]
    rpy_deg: [-0.116840089, 4.246134324, 105.942864545]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.281228436, -0.183116434, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, 28.76034641]
- name: bowl_2
  asset: bowl_08
  X_WO:
    translation: [0.606072567, -0.050661948, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 175.739562167]
target:
  object: target
  grasp:
    p: [0.013086297, 0.004695793, 0.016124709]
    q: [0.011041446, -0.005050207, 0.009402564]
    d: [-0.363069998, -0.476213329, 0.800875173]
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
