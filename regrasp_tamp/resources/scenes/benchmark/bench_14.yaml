# regrasp benchmark scene 14 (scene_gen seed 2021); generated, do not edit
name: bench_14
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
  grasp:
    p: [0.103822914, -0.011814727, 0.013474859]
    q: [0.10441712, 0.011814727, 0.013322255]
    d: [4.7438e-05, -0.006459262, -0.999979138]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.402545313, -0.124802864, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, 135.856706339]
- name: spoon_2
  asset: spoon_05
  X_WO:
    translation: [0.335416167, -0.322639739, -0.007817692]
    rpy_deg: [0.009633837, 8.060038957, 165.739840779]
target:
  object: target
  grasp:
    p: [0.094025765, 0.011814727, 0.009112722]
    q: [0.095687483, -0.011814727, 0.010454739]
    d: [-4.7206e-05, 0.056699536, 0.998391286]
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
