# regrasp benchmark scene 14 (scene_gen seed 2021); generated, do not edit
name: bench_14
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
  asset: spoon_06
  X_WO:
    translation: [0.546121307, -0.19709852, 0.022125726]
    rpy_deg: [179.878639696, -3.844446763, -5.228748467]
- name: mug_1
  asset: mug_09
  X_WO:
    translation: [0.31724388, 0.133852099, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, -11.047173247]
- name: box_2
  asset: box_08
  X_WO:
    translation: [0.618455542, 0.111928476, 0.000989635]
    rpy_deg: [-0.000329125, 1.4609e-05, 108.540773105]
target:
  object: target
  grasp:
    p: [-0.053926903, -0.012935763, 0.009280165]
    q: [-0.051631484, 0.01398409, 0.014182288]
    d: [0.262124508, -0.194478853, 0.945234742]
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
