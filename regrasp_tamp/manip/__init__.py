"""Manipulation primitives: IK, the collision world, grasp synthesis, operation validity, arm motions and
contact settling. They know scenes and poses, not the regrasp graph."""
