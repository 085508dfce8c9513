# regrasp benchmark scene 7 (scene_gen seed 2021); generated, do not edit
name: bench_07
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
  asset: spoon_06
  X_WO:
    translation: [0.447230621, -0.224887368, 0.022090419]
    rpy_deg: [-179.878892755, -3.869493633, -43.361799361]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.291907658, 0.131662872, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, 44.817531471]
target:
  object: target
  grasp:
    p: [-0.068621183, -0.01371793, 0.011996776]
    q: [-0.066920163, 0.014483401, 0.014901917]
    d: [0.69644818, 0.031843315, -0.716900227]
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
