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
  asset: screwdriver_06
  grasp:
    p: [-0.01378271, -0.012251974, 0.019552467]
    q: [-0.012733126, 0.012245106, 0.009211431]
    d: [-0.872114811, 0.221533565, 0.436278164]
- name: bowl_1
  asset: bowl_08
  X_WO:
    translation: [0.327381841, -0.281470246, 0.000990141]
    rpy_deg: [-0.001400791, -0.000160205, 75.676071716]
- name: spatula_2
  asset: spatula_06
  X_WO:
    translation: [0.372829768, 0.00729338, 0.023989405]
    rpy_deg: [-179.995937683, -8.739314073, -140.582436228]
target:
  object: target
  grasp:
    p: [-0.03071736, 0.005284526, 0.002188922]
    q: [-0.03037099, -0.004242987, 0.027022975]
    d: [-0.872065934, -0.46086118, -0.164645009]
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
