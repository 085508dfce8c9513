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
  asset: fork_06
  grasp:
    p: [0.064632964, -0.005739879, 0.011467243]
    q: [0.06478278, 0.005747753, 0.01369971]
    d: [-0.993408953, 0.034215632, -0.109398089]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.521171599, -0.193587698, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, -107.776832005]
target:
  object: target
  grasp:
    p: [0.056079911, -0.001291044, 0.013837315]
    q: [0.056532926, -0.002819205, 0.010170759]
    d: [0.3277482, -0.85699232, 0.397674843]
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
