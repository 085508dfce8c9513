# regrasp benchmark scene 27 (scene_gen seed 2021); generated, do not edit
name: bench_27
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
    translation: [0.378303698, -0.112051056, 0.023754008]
    rpy_deg: [-179.932446934, -0.308294658, 160.256715052]
- name: bowl_1
  asset: bowl_08
  X_WO:
    translation: [0.410954112, 0.288580358, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 89.004607291]
target:
  object: target
  grasp:
    p: [0.140360348, 0.014665295, -0.0]
    q: [0.13774569, 0.01738621, 0.023495686]
    d: [-0.839627235, -0.542298444, -0.03063501]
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
