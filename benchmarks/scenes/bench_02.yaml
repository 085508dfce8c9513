# regrasp benchmark scene 2 (scene_gen seed 2021); generated, do not edit
name: bench_02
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
    translation: [0.533519218, -0.079063184, 0.026813113]
    rpy_deg: [157.487896582, 0.000882591, -77.666678959]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.318053102, 0.192285016, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 69.10887795]
- name: bowl_2
  asset: bowl_08
  X_WO:
    translation: [0.298256372, -0.264256852, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, -160.516235365]
target:
  object: target
  grasp:
    p: [0.045624944, -0.002159255, 0.015213933]
    q: [0.045470498, 0.001741141, 0.012165993]
    d: [-0.799876512, 0.349560213, 0.48785779]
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
