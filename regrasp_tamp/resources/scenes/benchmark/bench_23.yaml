# regrasp benchmark scene 23 (scene_gen seed 2021); generated, do not edit
name: bench_23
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
    translation: [0.548651371, 0.138923427, 0.023749366]
    rpy_deg: [179.891451692, -0.292522634, 108.325382289]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.308452653, -0.311571216, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, -153.758365781]
target:
  object: target
  grasp:
    p: [0.088395623, -0.011814727, 0.008758129]
    q: [0.083566279, 0.011814727, 0.009321619]
    d: [-0.169545541, -0.011151219, -0.985459263]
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
