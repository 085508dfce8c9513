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
  asset: hammer_05
  X_WO:
    translation: [0.519152712, -0.291462578, 0.000252521]
    rpy_deg: [-0.113535858, -0.291461703, 69.208929142]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.531265354, 0.160256951, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, 107.171539975]
target:
  object: target
  grasp:
    p: [0.045727996, 0.011814727, 0.010647251]
    q: [0.046475882, -0.011814727, 0.014053962]
    d: [-0.49926917, 0.108138691, 0.859672216]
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
