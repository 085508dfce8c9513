"""The stability oracle: the protocol (`protocol`), its PyBullet and Drake engines (`bullet`, `drake`),
one-pose checks (`oracle`) and the planner's second physics process (`worker`)."""
