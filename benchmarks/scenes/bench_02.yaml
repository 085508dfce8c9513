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
  asset: screwdriver_06
  grasp:
    p: [0.030534415, -0.002478443, 0.012916991]
    q: [0.028742068, 0.000644832, 0.017199527]
    d: [0.23603008, 0.829503072, -0.506176309]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.469697841, -0.053452753, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 135.705268314]
target:
  object: target
  grasp:
    p: [0.028207952, -0.002186316, 0.012514913]
    q: [0.027538743, 0.002594957, 0.015703119]
    d: [0.561547919, 0.512022535, -0.649997583]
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
