# regrasp benchmark scene 17 (scene_gen seed 2021); generated, do not edit
name: bench_17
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
    p: [-0.040728783, -0.001714043, 0.013844904]
    q: [-0.043429076, -0.000361351, -0.0]
    d: [0.316960212, -0.935972976, -0.153267124]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.536964833, 0.009558337, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, -111.325981665]
- name: box_2
  asset: box_09
  X_WO:
    translation: [0.380474274, -0.193922419, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -83.12949208]
target:
  object: target
  grasp:
    p: [-0.020803842, 0.001260133, 0.0]
    q: [-0.021467897, 0.001523539, 0.013844904]
    d: [-0.719695594, -0.693962437, -0.02131636]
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
