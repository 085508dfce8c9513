# regrasp benchmark scene 24 (scene_gen seed 2021); generated, do not edit
name: bench_24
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
    translation: [0.580218829, 0.051770742, 0.00023171]
    rpy_deg: [-0.109531068, -0.301910819, 98.770056802]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.31879857, -0.248145088, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 179.515120569]
- name: box_2
  asset: box_09
  X_WO:
    translation: [0.310631185, 0.276887954, 0.000989178]
    rpy_deg: [-0.000727267, 1.5211e-05, 35.415652666]
target:
  object: target
  grasp:
    p: [0.122773376, 0.023174942, 0.017587731]
    q: [0.146269062, 0.021711414, 0.013850081]
    d: [-0.148349822, -0.757257842, -0.636044724]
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
