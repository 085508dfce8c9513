# regrasp benchmark scene 16 (scene_gen seed 2021); generated, do not edit
name: bench_16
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
  grasp:
    p: [-0.058975698, 0.011853169, 0.019106788]
    q: [-0.060219397, -0.012376713, 0.010112569]
    d: [-0.643250112, 0.295250295, -0.70643935]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.582908529, -0.234079561, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, -176.577476619]
- name: corkscrew_2
  asset: corkscrew_06
  X_WO:
    translation: [0.391614468, 0.17814531, 0.019170962]
    rpy_deg: [-179.967451026, 2.051476953, -56.624215202]
target:
  object: target
  grasp:
    p: [-0.05991383, 0.006902794, 0.002859231]
    q: [-0.059202693, -0.004007148, 0.026295595]
    d: [-0.736390373, -0.621629309, -0.267032246]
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
