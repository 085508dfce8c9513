# regrasp benchmark scene 4 (scene_gen seed 2021); generated, do not edit
name: bench_04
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
    translation: [0.596391499, -0.268580417, 0.024511276]
    rpy_deg: [-179.997084604, -0.753504527, -85.377405294]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.410420827, 0.227016016, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, 13.476716249]
- name: wrench_2
  asset: wrench_06
  X_WO:
    translation: [0.586600476, 0.068674528, 0.006244612]
    rpy_deg: [179.99901251, -0.002971436, -40.982708335]
target:
  object: target
  grasp:
    p: [0.108610397, -0.000113812, 0.021668961]
    q: [0.108166699, 0.001291447, 0.003587222]
    d: [0.07269279, 0.994492192, 0.075505218]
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
