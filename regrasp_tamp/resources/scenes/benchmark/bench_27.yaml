# regrasp benchmark scene 27 (scene_gen seed 2021); generated, do not edit
name: bench_27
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
  asset: screwdriver_05
  grasp:
    p: [-0.055727192, 0.012573128, 0.010586755]
    q: [-0.055471396, -0.011334324, 0.020359392]
    d: [-0.865969913, -0.197136372, -0.459601307]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.579580587, 0.113904973, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -98.951490129]
target:
  object: target
  grasp:
    p: [-0.059965945, -0.005056532, 0.025860926]
    q: [-0.06050905, 0.003292403, 0.001363758]
    d: [-0.024039811, 0.946101773, 0.322976041]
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
