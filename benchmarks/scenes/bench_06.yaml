# regrasp benchmark scene 6 (scene_gen seed 2021); generated, do not edit
name: bench_06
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
  asset: fork_06
  X_WO:
    translation: [0.498115923, -0.309178626, -0.002986993]
    rpy_deg: [-0.002188252, 6.296100845, 41.262453579]
- name: box_1
  asset: box_08
  X_WO:
    translation: [0.3571678, 0.085009491, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, 133.53058154]
- name: box_2
  asset: box_08
  X_WO:
    translation: [0.609836356, 0.305584533, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, -138.266597815]
target:
  object: target
  grasp:
    p: [-0.041101636, 0.012260054, 0.003694019]
    q: [-0.040671535, 0.012596963, 0.0]
    d: [0.723896332, -0.689577014, 0.021392573]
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
