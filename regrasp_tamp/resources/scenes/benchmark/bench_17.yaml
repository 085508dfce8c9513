# regrasp benchmark scene 17 (scene_gen seed 2021); generated, do not edit
name: bench_17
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
  asset: corkscrew_06
  X_WO:
    translation: [0.433175228, 0.274807498, 0.019175455]
    rpy_deg: [-179.992154997, 2.056675595, 8.904184212]
- name: bowl_1
  asset: bowl_09
  X_WO:
    translation: [0.599061139, -0.132689547, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, 26.463820275]
- name: mug_2
  asset: mug_09
  X_WO:
    translation: [0.288908961, -0.263595727, 0.000968613]
    rpy_deg: [-0.00601031, 0.035862889, -63.958504378]
target:
  object: target
  grasp:
    p: [-0.045427104, -0.003837937, 0.001128183]
    q: [-0.036532076, -0.00284913, 0.018581241]
    d: [0.190805875, 0.969758867, -0.152186919]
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
