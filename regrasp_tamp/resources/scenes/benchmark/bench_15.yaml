# regrasp benchmark scene 15 (scene_gen seed 2021); generated, do not edit
name: bench_15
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
  X_WO:
    translation: [0.426598484, -0.042401444, 0.000989201]
    rpy_deg: [-22.513586368, 0.000160692, -82.095572613]
- name: box_1
  asset: box_09
  X_WO:
    translation: [0.469762384, 0.278653751, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, -135.166173689]
target:
  object: target
  grasp:
    p: [-0.014570322, -0.004894068, 0.002027189]
    q: [-0.014864006, 0.004972756, 0.025895627]
    d: [-0.331286385, -0.873396072, 0.356971474]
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
