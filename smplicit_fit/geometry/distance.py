"""Distance queries to triangle meshes over open3d's raycasting scene (a BVH)."""
import numpy as np
import open3d as o3d


class MeshDistance:
    """Signed/unsigned distances to one triangle mesh (open3d's BVH); the sign from ray parity, so the
    mesh must be closed for `signed`."""

    def __init__(self, vertices: np.ndarray, faces: np.ndarray):
        self.scene = o3d.t.geometry.RaycastingScene()
        self.scene.add_triangles(
            o3d.core.Tensor(np.ascontiguousarray(vertices, dtype=np.float32)),
            o3d.core.Tensor(np.ascontiguousarray(faces, dtype=np.uint32)),
        )

    def unsigned(self, points: np.ndarray) -> np.ndarray:
        query = o3d.core.Tensor(np.ascontiguousarray(points, dtype=np.float32))
        return self.scene.compute_distance(query).numpy()

    def inside(self, points: np.ndarray) -> np.ndarray:
        query = o3d.core.Tensor(np.ascontiguousarray(points, dtype=np.float32))
        return self.scene.compute_occupancy(query).numpy() > 0.5

    def signed(self, points: np.ndarray) -> np.ndarray:
        """Negative inside."""
        distance = self.unsigned(points)
        return np.where(self.inside(points), -distance, distance)

    def closest(self, points: np.ndarray):
        """(closest points on the mesh (N, 3), the unit normals of the faces they lie on (N, 3))."""
        query = o3d.core.Tensor(np.ascontiguousarray(points, dtype=np.float32))
        answer = self.scene.compute_closest_points(query)
        return answer["points"].numpy().astype(np.float64), answer["primitive_normals"].numpy().astype(np.float64)
