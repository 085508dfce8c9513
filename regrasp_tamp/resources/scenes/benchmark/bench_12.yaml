# regrasp benchmark scene 12 (scene_gen seed 2021); generated, do not edit
name: bench_12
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
  asset: corkscrew_05
  X_WO:
    translation: [0.427824757, -0.056550134, 0.022719779]
    rpy_deg: [-179.896514168, 3.999649089, -77.913388225]
- name: bowl_1
  asset: bowl_08
  X_WO:
    translation: [0.389271385, 0.296148412, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 34.109579964]
- name: bowl_2
  asset: bowl_09
  X_WO:
    translation: [0.499816986, -0.299287136, 0.00099023]
    rpy_deg: [-0.0030144, -0.001096006, -39.029012074]
target:
  object: target
  grasp:
    p: [-0.047363812, 0.024123747, 0.015115703]
    q: [-0.024878562, 0.023700756, 0.006966848]
    d: [0.314068612, -0.344944272, 0.88451928]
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
