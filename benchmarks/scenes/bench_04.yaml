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
  asset: screwdriver_05
  X_WO:
    translation: [0.289496126, -0.058531813, 0.026809162]
    rpy_deg: [-157.470539724, -0.005651925, -31.919899026]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.591570736, 0.093200597, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 82.666810595]
target:
  object: target
  grasp:
    p: [-0.073012432, -0.011438887, 0.007848457]
    q: [-0.072929241, 0.01270797, 0.017043118]
    d: [-0.170516933, 0.351156762, -0.920658951]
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
