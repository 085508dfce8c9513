"""The placement sampler's data and evaluation: the physics-labelled dataset (`datagen`), hard
examples (`hard_examples`) and the accuracy and diversity evaluation (`placement_eval`)."""
