# regrasp benchmark scene 18 (scene_gen seed 2021); generated, do not edit
name: bench_18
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
  asset: hammer_06
  X_WO:
    translation: [0.569219998, -0.279054175, -0.000685726]
    rpy_deg: [0.120017831, -0.726047126, -89.708142042]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.329779663, 0.156070441, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -39.698074215]
target:
  object: target
  grasp:
    p: [0.134658617, -0.003649914, 0.025256183]
    q: [0.135429152, -0.001657444, 0.0]
    d: [-0.787404922, 0.615946289, 0.024569467]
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
