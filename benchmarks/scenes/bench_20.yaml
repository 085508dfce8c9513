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
    p: [-0.024933262, 0.000210275, 8.7099e-05]
    q: [-0.023844357, 0.000187444, 0.027877768]
    d: [0.189513471, 0.981855811, -0.006618975]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.385462222, 0.292066844, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 40.504978324]
target:
  object: target
  grasp:
    p: [-0.009448039, -0.003263626, 0.001351838]
    q: [-0.008981786, 0.004369842, 0.026145362]
    d: [-0.340358201, 0.900448205, -0.270830806]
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
