# A spoon lying on the table beside a bowl and a box; the task wants the spoon held by the handle
# from below, which a spoon lying flat on the table does not allow.
name: tabletop
seed: 0
objects:
  - name: spoon
    asset: spoon_05
    X_WO: {translation: [0.40, 0.15, 0.0], rpy_deg: [0, 0, 30]}
  - name: bowl
    asset: bowl_08
    X_WO: {translation: [0.50, -0.12, 0.0], rpy_deg: [0, 0, 0]}
  - name: box
    asset: box_08
    X_WO: {translation: [0.25, -0.30, 0.0], rpy_deg: [0, 0, 0]}
target:
  object: spoon
  grasp: {p: [0.060, -0.0049, 0.0204], q: [0.060, 0.0049, 0.0204], d: [0.0, 0.0, 1.0]}
