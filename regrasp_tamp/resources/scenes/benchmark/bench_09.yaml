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
  asset: spatula_05
  X_WO:
    translation: [0.412391406, -0.062087377, -0.006108785]
    rpy_deg: [-0.04971332, 8.976851375, 36.444299379]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.530597137, 0.309086772, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -22.68282023]
target:
  object: target
  grasp:
    p: [-0.025521919, 0.006919718, 0.005178508]
    q: [-0.025649647, -0.006927557, 0.009797899]
    d: [-0.185767859, -0.309401113, -0.932609915]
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
