"""Geometry shared by the fitting, the garment models and the wardrobe, one family per module: `transforms`
(rotations, 4x4 transforms, the canonical frame), `normals`, `mesh_ops` (cutting, cleaning, components,
topology), `distance` (queries to triangle meshes), `marching_cubes` (iso-surfaces of grids)."""
