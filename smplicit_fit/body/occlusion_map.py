"""Per-vertex coverage rendered into the body's UV layout: the input of the garment model's cut encoder
(paper Sec. 3.2)."""
import functools

import numpy as np
import trimesh

from .base import UVLayout


@functools.lru_cache(maxsize=8)
def _pixel_lookup(uv_coords_bytes: bytes, uv_faces_bytes: bytes, n_coords: int, size: int):
    """For each pixel centre of a size x size image: the UV triangle containing it (-1: none) and its
    barycentric weights, found by casting one ray per pixel onto the layout laid flat in z = 0."""
    coords = np.frombuffer(uv_coords_bytes, dtype=np.float32).reshape(n_coords, 2)
    faces = np.frombuffer(uv_faces_bytes, dtype=np.int64).reshape(-1, 3)
    flat = trimesh.Trimesh(np.c_[coords, np.zeros(len(coords))], faces, process=False)
    u = (np.arange(size) + 0.5) / size
    pu, pv = np.meshgrid(u, 1.0 - u)  # image row 0 at v = 1 (top)
    origins = np.c_[pu.ravel(), pv.ravel(), np.ones(size * size)]
    directions = np.tile([0.0, 0.0, -1.0], (size * size, 1))
    tri, ray, loc = flat.ray.intersects_id(origins, directions, multiple_hits=False, return_locations=True)
    face_of = np.full(size * size, -1, dtype=np.int64)
    bary_of = np.zeros((size * size, 3), dtype=np.float32)
    face_of[ray] = tri
    bary_of[ray] = trimesh.triangles.points_to_barycentric(flat.triangles[tri], loc)
    return face_of, bary_of


def occlusion_map(uv: UVLayout, faces: np.ndarray, coverage: np.ndarray, size: int = 128) -> np.ndarray:
    """Image (size, size) float32 in [0, 1]: per-vertex coverage (V,) interpolated over the body's UV layout.

    Pixels outside every UV chart are 0. faces (F, 3) are the mesh faces whose corners `uv.faces` index.
    """
    coords = np.ascontiguousarray(uv.coords, dtype=np.float32)
    uv_faces = np.ascontiguousarray(uv.faces, dtype=np.int64)
    face_of, bary = _pixel_lookup(coords.tobytes(), uv_faces.tobytes(), len(coords), size)
    values = np.asarray(coverage, dtype=np.float32)[np.asarray(faces)]  # (F, 3)
    image = np.zeros(size * size, dtype=np.float32)
    hit = face_of >= 0
    image[hit] = (values[face_of[hit]] * bary[hit]).sum(1)
    return image.reshape(size, size)
