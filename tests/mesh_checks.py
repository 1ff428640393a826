"""Checks on meshes shared by the tests."""
import numpy as np
import trimesh


def edge_stretch(canonical, posed, faces):
    """Each edge's posed length over its canonical length."""
    edges = trimesh.Trimesh(canonical, faces, process=False).edges_unique
    return np.linalg.norm(posed[edges[:, 0]] - posed[edges[:, 1]], axis=1) / np.linalg.norm(
        canonical[edges[:, 0]] - canonical[edges[:, 1]], axis=1)
