# A user's own object: the toy mallet of examples/mallet.stl (made by examples/make_mallet.py), not a
# library asset. It starts held across its head from above; the task needs it held across its handle.
# Frame O of the mallet: the file's axes, the origin at the centre of its bounding box in x and y and
# z = 0 at its base (the file is already so), the handle along -x, the head at +x.
name: own_object
seed: 0
table: {size_m: [1.4, 1.0]}
objects:
  - name: mallet
    mesh: mallet.stl
    mass_kg: 0.25
    grasp: {p: [0.055, -0.028, 0.030], q: [0.055, 0.028, 0.030], d: [0.0, 0.0, -1.0]}
target:
  object: mallet
  grasp: {p: [-0.045, -0.011, 0.011], q: [-0.045, 0.011, 0.011], d: [0.0, 0.0, -1.0]}
