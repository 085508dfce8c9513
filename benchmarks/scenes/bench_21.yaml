# regrasp benchmark scene 21 (scene_gen seed 2021); generated, do not edit
name: bench_21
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
  asset: spoon_06
  X_WO:
    translation: [0.282880264, 0.301708873, -0.008203031]
    rpy_deg: [0.007049608, 9.118013646, -43.223634435]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.311721177, -0.234486976, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, -128.3897846]
- name: mug_2
  asset: mug_08
  X_WO:
    translation: [0.618535022, 0.215735615, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, -165.677931979]
target:
  object: target
  grasp:
    p: [-0.064966501, -0.013969664, 0.010662994]
    q: [-0.069270416, 0.01209607, 0.014044581]
    d: [-0.606190023, -0.199957719, 0.769773061]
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
