# regrasp benchmark scene 0 (scene_gen seed 2021); generated, do not edit
name: bench_00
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
  X_WO:
    translation: [0.572842123, -0.057400611, 0.00023741]
    rpy_deg: [0.113987023, -0.298664873, 38.285285925]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.393081316, 0.252666846, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 55.879059505]
- name: box_2
  asset: box_08
  X_WO:
    translation: [0.28334519, -0.281663814, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, -81.692326862]
target:
  object: target
  grasp:
    p: [0.104480279, -0.004832221, 0.001504841]
    q: [0.103987961, -0.005938214, 0.021990845]
    d: [0.843649589, 0.534640788, 0.049138567]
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
