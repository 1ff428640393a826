"""Distances the benchmark reports (paper Table 2): labelled scan points to a fitted surface and back, and the
body-under-clothing vertex error. All inputs in one frame, metres in, millimetres out."""
import numpy as np
from scipy.spatial import cKDTree

from ..geometry.distance import MeshDistance


def points_to_surface(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Distance (N,) in metres from points (N, 3) to the triangle surface (vertices, faces)."""
    if len(points) == 0:
        return np.zeros(0)
    return MeshDistance(vertices, faces).unsigned(points).astype(np.float64)


def surface_to_points(
    vertices: np.ndarray, faces: np.ndarray, points: np.ndarray, samples: int = 20000, seed: int = 0
) -> np.ndarray:
    """Distance (samples,) in metres from area-uniform points of the surface to the nearest of `points`."""
    import trimesh

    if len(points) == 0 or len(faces) == 0:
        return np.zeros(0)
    on_surface = trimesh.sample.sample_surface(trimesh.Trimesh(vertices, faces, process=False), samples, seed=seed)[0]
    return cKDTree(points).query(on_surface, workers=-1)[0]


def mean_mm(distances: np.ndarray) -> float | None:
    return float(1000 * np.mean(distances)) if len(distances) else None


def vertex_error_mm(fitted: np.ndarray, truth: np.ndarray) -> float:
    """Mean per-vertex distance (mm) between two meshes of the same topology."""
    return float(1000 * np.linalg.norm(np.asarray(fitted) - np.asarray(truth), axis=1).mean())
