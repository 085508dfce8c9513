# regrasp benchmark scene 5 (scene_gen seed 2021); generated, do not edit
name: bench_05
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
    p: [0.13426938, 0.037799053, 0.023495686]
    q: [0.134151495, 0.039354601, 0.0]
    d: [0.630592265, -0.774203977, -0.054420551]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.618103565, 0.279891109, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, -136.824781584]
- name: corkscrew_2
  asset: corkscrew_05
  X_WO:
    translation: [0.509005734, -0.063777048, 0.022627]
    rpy_deg: [179.976118659, 4.164578587, 177.816549212]
target:
  object: target
  grasp:
    p: [0.133447101, -0.048312483, 0.0]
    q: [0.133772921, -0.048201228, 0.023495686]
    d: [0.997927148, 0.06278207, -0.01413573]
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
