# regrasp benchmark scene 22 (scene_gen seed 2021); generated, do not edit
name: bench_22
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
    p: [-0.022309937, -0.005826547, 0.025541975]
    q: [-0.022820136, 0.005512423, 0.00228332]
    d: [0.340794613, -0.842096057, -0.41801108]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.582630058, -0.237568083, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 100.667093149]
- name: screwdriver_2
  asset: screwdriver_05
  X_WO:
    translation: [0.299821362, -0.116837148, 0.000989433]
    rpy_deg: [22.517748848, -0.000177132, -24.645701027]
target:
  object: target
  grasp:
    p: [-0.032830446, -0.004688902, 0.001942207]
    q: [-0.03277006, 0.005355593, 0.025737051]
    d: [0.76460526, 0.593066614, -0.252291077]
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
