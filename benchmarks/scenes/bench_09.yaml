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
  asset: knife_05
  X_WO:
    translation: [0.433136954, -0.015986954, 0.014408788]
    rpy_deg: [179.998674523, 6.399037802, 116.759851728]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.309764555, -0.308893712, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, -14.555419093]
target:
  object: target
  grasp:
    p: [-0.058238789, -0.002509728, 0.013844904]
    q: [-0.057924023, -0.001930196, 0.0]
    d: [-0.678928551, -0.732755136, -0.046107843]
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
