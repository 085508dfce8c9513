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
  asset: screwdriver_05
  grasp:
    p: [-0.081446195, 0.013005482, 0.016324859]
    q: [-0.080731268, -0.011859623, 0.008864202]
    d: [0.309906314, -0.265053162, 0.913074421]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.332069085, -0.296561128, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, -64.503632524]
- name: bowl_2
  asset: bowl_08
  X_WO:
    translation: [0.282117492, 0.071776625, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 34.953601478]
target:
  object: target
  grasp:
    p: [-0.095841054, -0.0111323, 0.020847121]
    q: [-0.094459003, 0.012105382, 0.009457516]
    d: [0.75766326, -0.323018606, -0.567102605]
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
