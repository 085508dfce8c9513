"""The simulated world: the UR5, the Drake station (plant, scene graph, cameras), perception, MeshCat."""
