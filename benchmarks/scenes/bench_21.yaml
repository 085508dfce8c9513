# regrasp benchmark scene 21 (scene_gen seed 2021); generated, do not edit
name: bench_21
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
  asset: spatula_06
  X_WO:
    translation: [0.538609093, -0.254052135, -0.008982726]
    rpy_deg: [0.027213466, 11.066554706, -57.746168492]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.30399001, 0.066554883, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, -128.064510517]
target:
  object: target
  grasp:
    p: [0.063523446, -0.008732938, 0.025837433]
    q: [0.062371077, 0.008728918, 0.02579614]
    d: [0.752499787, 0.051212748, 0.656598298]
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
