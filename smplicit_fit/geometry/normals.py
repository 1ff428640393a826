"""Normals: of a mesh's vertices (differentiable), of a point cloud (open3d), and unit rows."""
import numpy as np
import torch


def vertex_normals(vertices: torch.Tensor, faces: torch.Tensor) -> torch.Tensor:
    """Area-weighted unit vertex normals (V, 3) of a mesh (V, 3), differentiable."""
    a, b, c = vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]]
    face_normals = torch.linalg.cross(b - a, c - a)
    normals = torch.zeros_like(vertices).index_add_(0, faces.reshape(-1), face_normals.repeat_interleave(3, 0))
    return normals / normals.norm(dim=-1, keepdim=True).clamp_min(1e-12)


def estimate_point_normals(points: np.ndarray) -> np.ndarray:
    """Normals of a point cloud (open3d), oriented away from its centroid axis (a standing person)."""
    import open3d as o3d

    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(knn=20))
    normals = np.asarray(cloud.normals)
    axis = points.mean(0)
    outward = points - axis
    outward[:, 1] = 0.0
    flip = (normals * outward).sum(1) < 0
    normals[flip] *= -1
    return normals


def unit_vectors(vectors: np.ndarray) -> np.ndarray:
    """Rows scaled to unit length; zero (or non-finite) rows become zero."""
    vectors = np.asarray(vectors, dtype=np.float64)
    length = np.linalg.norm(vectors, axis=1, keepdims=True)
    ok = np.isfinite(length) & (length > 1e-12)
    return np.where(ok, vectors / np.where(ok, length, 1.0), 0.0)
