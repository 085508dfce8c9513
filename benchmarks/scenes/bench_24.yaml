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
  asset: wrench_05
  X_WO:
    translation: [0.627052127, -0.045837863, 0.005892791]
    rpy_deg: [179.997947949, 0.089239435, -31.994028286]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.576539107, 0.308275145, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, -53.739529765]
target:
  object: target
  grasp:
    p: [-0.035608782, -0.007135527, 0.003783296]
    q: [-0.036077131, 0.007135527, 0.002128437]
    d: [0.002211086, -0.115115348, -0.99334967]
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
