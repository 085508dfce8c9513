# The paper's teaser: the spoon is held across its scoop, the task needs it held by the handle
# from above; a mug stands on the table and can serve as a temporary support.
name: teaser
seed: 0
robot:
  X_WB: {translation: [0.0, 0.0, 0.0], rpy_deg: [0, 0, 0]}
  q0: [0.0, -1.9, 1.9, -1.571, -1.571, 0.0]
objects:
  - name: spoon
    asset: spoon_05
    grasp: {p: [-0.065, -0.0177, 0.010], q: [-0.065, 0.0177, 0.010], d: [0.0, 0.0, -1.0]}
  - name: mug
    asset: mug_08
    X_WO: {translation: [0.45, -0.20, 0.0], rpy_deg: [0, 0, 90]}
target:
  object: spoon
  grasp: {p: [0.060, -0.0049, 0.0204], q: [0.060, 0.0049, 0.0204], d: [0.0, 0.0, 1.0]}
