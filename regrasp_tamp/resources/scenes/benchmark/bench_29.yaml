# regrasp benchmark scene 29 (scene_gen seed 2021); generated, do not edit
name: bench_29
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
    p: [-0.006340331, -0.007104966, 0.012907234]
    q: [-0.006923374, 0.007104966, 0.012270078]
    d: [0.064579708, -0.042055686, -0.997025968]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.568035473, 0.28329582, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 177.341513282]
- name: mug_2
  asset: mug_09
  X_WO:
    translation: [0.425713792, -0.035723275, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 14.093434716]
target:
  object: target
  grasp:
    p: [-0.009983398, -0.000535997, 0.013844904]
    q: [-0.007312211, -0.000451986, -0.0]
    d: [0.017912893, -0.999836142, -0.002610968]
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
