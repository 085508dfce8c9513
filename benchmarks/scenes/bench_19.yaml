# regrasp benchmark scene 19 (scene_gen seed 2021); generated, do not edit
name: bench_19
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
    p: [0.079005507, -0.012922545, 0.002581203]
    q: [0.080684035, 0.012922545, 0.003535723]
    d: [-0.170924341, 0.047447463, -0.984141051]
- name: mug_1
  asset: mug_08
  X_WO:
    translation: [0.471723533, 0.067039159, 0.000964311]
    rpy_deg: [0.006615199, 0.043000787, -156.537470316]
- name: bowl_2
  asset: bowl_08
  X_WO:
    translation: [0.283596762, -0.069171166, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 111.879611982]
target:
  object: target
  grasp:
    p: [0.079005507, -0.012922545, 0.002581203]
    q: [0.080684035, 0.012922545, 0.003535723]
    d: [-0.982321433, 0.07020676, -0.173538505]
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
