# regrasp benchmark scene 11 (scene_gen seed 2021); generated, do not edit
name: bench_11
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
    translation: [0.506428462, -0.213239401, 0.019798264]
    rpy_deg: [112.563731996, 0.006940221, -105.916411618]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.406691021, 0.215726474, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, -70.964388941]
- name: mug_2
  asset: mug_09
  X_WO:
    translation: [0.597891052, 0.26294449, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 71.561057947]
target:
  object: target
  grasp:
    p: [-0.011339235, 0.005880589, 0.026344658]
    q: [-0.01333403, -0.004033083, 0.001670558]
    d: [0.341773451, 0.862145186, -0.37402752]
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
