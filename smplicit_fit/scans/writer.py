"""Writing (labelled) scans as binary PLY, readable back by read_scan and by common viewers.

Used for synthetic test scans and for saving the labels the fitter used. Coordinates are written
as they are given (no frame or unit change) and stored as float32, as trimesh's PLY export does.
"""
from pathlib import Path

import numpy as np
import trimesh

from ..errors import InputError


def write_scan_ply(path, points, faces=None, labels=None, colors=None) -> Path:
    """Write a binary PLY and return its path.

    points (N, 3) float, any frame/units; faces (F, 3) int or None (a point cloud: written with an
    empty face element); labels (N,) integers in {0..255}, written as a per-vertex `uchar label`
    property; colors (N, 3) or (N, 4) uint8, written as red/green/blue/alpha.
    Shape errors are programming errors (ValueError); a path that cannot be written is an InputError.
    """
    path = Path(path)
    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"points must be (N, 3), got {points.shape}")
    n = len(points)
    faces = np.zeros((0, 3), dtype=np.int64) if faces is None else np.asarray(faces, dtype=np.int64)
    if faces.ndim != 2 or faces.shape[1] != 3:
        raise ValueError(f"faces must be (F, 3), got {faces.shape}")
    if len(faces) and (faces.min() < 0 or faces.max() >= n):
        raise ValueError("faces index vertices that do not exist")
    # A Trimesh even for point clouds: trimesh's PointCloud has no vertex_attributes, so its export drops labels.
    mesh = trimesh.Trimesh(vertices=points, faces=faces, process=False, validate=False)
    if colors is not None:
        colors = np.asarray(colors)
        if colors.shape not in ((n, 3), (n, 4)):
            raise ValueError(f"colors must be (N, 3) or (N, 4) with N={n}, got {colors.shape}")
        mesh.visual = trimesh.visual.ColorVisuals(mesh, vertex_colors=colors.astype(np.uint8))
    if labels is not None:
        labels = np.asarray(labels)
        if labels.shape != (n,):
            raise ValueError(f"labels must be (N,) with N={n}, got {labels.shape}")
        if labels.size and (labels.min() < 0 or labels.max() > 255):
            raise ValueError("labels must fit in a uchar (0..255)")
        mesh.vertex_attributes["label"] = labels.astype(np.uint8)
    data = mesh.export(file_type="ply", encoding="binary", vertex_normal=False)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
    except OSError as error:
        raise InputError(f"cannot write {path} ({error.strerror or error}): check the output folder") from None
    return path
