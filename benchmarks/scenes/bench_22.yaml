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
  asset: hammer_06
  X_WO:
    translation: [0.326857472, 0.172367859, 0.024570468]
    rpy_deg: [179.884652239, -0.727307746, -157.723658261]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.492103957, -0.21025759, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, -76.639064653]
target:
  object: target
  grasp:
    p: [0.099700091, 0.005080879, 0.021668961]
    q: [0.10135741, 0.004529436, 0.003587222]
    d: [0.606550235, -0.791038359, 0.079719051]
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
