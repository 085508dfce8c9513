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
  asset: hammer_05
  X_WO:
    translation: [0.448593182, -0.133744744, 0.023749375]
    rpy_deg: [179.890055557, -0.292298781, -77.890490658]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.378485418, 0.200630066, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, -49.083066657]
target:
  object: target
  grasp:
    p: [0.090750381, 0.011814727, 0.008860262]
    q: [0.090947907, -0.011814727, 0.004677935]
    d: [0.338493361, -0.161254648, 0.927048641]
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
