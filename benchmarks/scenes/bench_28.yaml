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
  asset: fork_06
  X_WO:
    translation: [0.587558068, 0.211109868, -0.002898754]
    rpy_deg: [-0.118159712, 6.267255805, 177.192814579]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.526849401, -0.292068145, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 100.587741986]
- name: box_2
  asset: box_09
  X_WO:
    translation: [0.32486584, 0.215821356, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -139.549077017]
target:
  object: target
  grasp:
    p: [0.037532081, 0.005194898, 0.011380864]
    q: [0.0375057, -0.005190629, 0.009664034]
    d: [0.832654019, 0.088262298, -0.54671478]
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
