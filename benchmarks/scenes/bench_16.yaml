# regrasp benchmark scene 16 (scene_gen seed 2021); generated, do not edit
name: bench_16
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
  grasp:
    p: [-0.089275161, 0.011265742, 0.004583196]
    q: [-0.076479412, -0.012816796, 0.003324074]
    d: [-0.584075019, -0.270319913, -0.765364957]
- name: bowl_1
  asset: bowl_08
  X_WO:
    translation: [0.598776311, 0.053293107, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 143.910869783]
target:
  object: target
  grasp:
    p: [-0.089275161, 0.011265742, 0.004583196]
    q: [-0.076479412, -0.012816796, 0.003324074]
    d: [0.422965864, 0.269959267, -0.864998192]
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
