# regrasp benchmark scene 24 (scene_gen seed 2021); generated, do not edit
name: bench_24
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
  asset: knife_05
  grasp:
    p: [-0.018126419, -0.007104966, 0.006235279]
    q: [-0.016987953, 0.007104966, 0.005813352]
    d: [0.342379437, 0.000467187, 0.939561655]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.607078444, 0.086439268, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -157.689118724]
- name: bowl_2
  asset: bowl_08
  X_WO:
    translation: [0.564842953, -0.243619842, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 137.617270573]
target:
  object: target
  grasp:
    p: [-0.017490205, -0.000548724, 0.0]
    q: [-0.016481859, -0.00124587, 0.013844904]
    d: [0.580267312, 0.814425121, -0.001252244]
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
