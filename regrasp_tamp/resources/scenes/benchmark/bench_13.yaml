# regrasp benchmark scene 13 (scene_gen seed 2021); generated, do not edit
name: bench_13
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
    translation: [0.412353601, 0.182347609, 0.023483795]
    rpy_deg: [179.997817924, -0.427096458, -92.18346697]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.31569057, -0.196594992, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, 79.470319608]
target:
  object: target
  grasp:
    p: [0.084734946, -0.011814727, 0.003986683]
    q: [0.085427864, 0.011814727, 0.018717663]
    d: [0.14963793, -0.526231787, 0.83707144]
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
