"""The K body vertices each garment class encodes points against (paper Sec. 3.2, "vertex clusters").

Chosen once per class from training data: body vertices near any training garment, spread uniformly by
farthest-point sampling on the class's canonical body. Stored with the weights as vertex indices.
"""
import numpy as np
from scipy.spatial import cKDTree

from ..errors import InputError


def farthest_point_indices(points: np.ndarray, count: int, seed: int = 0) -> np.ndarray:
    """Indices of `count` points spread over `points` (N, 3) by greedy farthest-point sampling."""
    rng = np.random.default_rng(seed)
    chosen = [int(rng.integers(len(points)))]
    distance = np.linalg.norm(points - points[chosen[0]], axis=1)
    for _ in range(count - 1):
        chosen.append(int(distance.argmax()))
        distance = np.minimum(distance, np.linalg.norm(points - points[chosen[-1]], axis=1))
    return np.asarray(chosen)


def select_clusters(canonical_vertices: np.ndarray, garment_point_sets, count: int, reach: float = 0.08, seed: int = 0):
    """Vertex indices (count,) of the body near the garments: within `reach` metres of any garment point.

    canonical_vertices: (V, 3) of one reference body; garment_point_sets: iterable of (M, 3) garment points
    on bodies of that class's canonical pose (shape differences are small at this scale).
    """
    near = np.zeros(len(canonical_vertices), bool)
    for points in garment_point_sets:
        distance, _ = cKDTree(points).query(canonical_vertices, distance_upper_bound=reach)
        near |= np.isfinite(distance)
    candidates = np.nonzero(near)[0]
    if len(candidates) < count:
        raise InputError(f"only {len(candidates)} body vertices lie near the training garments, and the class "
                         f"encodes points against {count}: a body mesh this coarse cannot carry the garment model")
    return np.sort(candidates[farthest_point_indices(canonical_vertices[candidates], count, seed)])
