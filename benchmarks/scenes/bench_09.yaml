# regrasp benchmark scene 9 (scene_gen seed 2021); generated, do not edit
name: bench_09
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
  asset: fork_05
  X_WO:
    translation: [0.311872034, 0.134593237, 0.010872048]
    rpy_deg: [-179.994962194, -3.961685522, 107.292038223]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.556979867, 0.299493629, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 61.57850359]
target:
  object: target
  grasp:
    p: [0.034634388, -0.005022233, 0.010666613]
    q: [0.032205299, 0.005291427, 0.008805882]
    d: [-0.27237379, 0.108339251, 0.956072762]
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
