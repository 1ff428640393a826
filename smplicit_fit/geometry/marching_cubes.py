"""Iso-surfaces of fields sampled on regular grids (scikit-image's marching cubes), in world units."""
import numpy as np
from skimage import measure


def marching_cubes(values: np.ndarray, lo: np.ndarray, voxel: float, level: float = 0.0, mask=None):
    """Iso-surface (vertices (V, 3) in world units, faces (F, 3)) of a grid; empty arrays if it has none.

    mask: skimage's, the cells to march (a cell named by its highest corner)."""
    if not (values.min() < level < values.max()) or (mask is not None and not mask.any()):
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    verts, faces, _, _ = measure.marching_cubes(values, level=level, spacing=(voxel,) * 3, allow_degenerate=False,
                                                mask=mask)
    return verts + np.asarray(lo), faces.astype(np.int64)
