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
    translation: [0.344081608, 0.287385044, 0.027576366]
    rpy_deg: [-157.484556858, 0.000243543, -100.391188397]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.428001512, 0.053496227, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 141.294781506]
- name: bowl_2
  asset: bowl_08
  X_WO:
    translation: [0.540733547, -0.123640504, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, -163.121720501]
target:
  object: target
  grasp:
    p: [-0.083546263, 0.003937733, 0.027149415]
    q: [-0.084796394, -0.008069479, 0.003342488]
    d: [0.671292578, 0.647014729, -0.361577398]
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
