# regrasp benchmark scene 20 (scene_gen seed 2021); generated, do not edit
name: bench_20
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
    p: [-0.048434926, 0.012399858, 0.010168446]
    q: [-0.047961202, -0.011927017, 0.018928504]
    d: [-0.018779409, 0.338417572, 0.940808631]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.385462222, 0.292066844, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 40.504978324]
target:
  object: target
  grasp:
    p: [-0.029850065, 0.011917006, 0.018952673]
    q: [-0.029137306, -0.01169168, 0.008458752]
    d: [0.366363168, 0.38714934, -0.84610485]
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
