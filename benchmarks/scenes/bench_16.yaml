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
  asset: screwdriver_05
  X_WO:
    translation: [0.455918105, 0.150724178, 0.000996271]
    rpy_deg: [-22.511125423, -0.120637059, 163.917622658]
- name: bowl_1
  asset: bowl_08
  X_WO:
    translation: [0.495963988, -0.317896668, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 80.5323013]
target:
  object: target
  grasp:
    p: [-0.092453153, 0.011628966, 0.008307348]
    q: [-0.091522546, -0.012575712, 0.017362415]
    d: [0.989032309, -0.016867672, -0.146733001]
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
