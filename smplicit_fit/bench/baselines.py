"""The baselines measured beside smplicit-fit in the same benchmark run.

body only: the fitted naked body taken as the clothed surface.
body + offsets: the SMPL+D / CAPE family: one displacement per body vertex along its normal, fitted so the
displaced body matches the scan (scan -> surface and surface -> scan distances), with a Laplacian
smoothness term so that offsets vary slowly over the body.
"""
import numpy as np
import torch
from scipy.spatial import cKDTree

from ..fitting.losses import geman_mcclure
from ..geometry.mesh_ops import unique_edges
from ..geometry.normals import vertex_normals


def fit_offsets(body_vertices: np.ndarray, faces: np.ndarray, scan_points: np.ndarray, iterations: int = 150,
                smoothness: float = 5.0, points: int = 6000, seed: int = 0) -> np.ndarray:
    """Displaced body vertices (V, 3): body + d_v n_v with d fitted to the scan points (N, 3)."""
    rng = np.random.default_rng(seed)
    vertices = torch.as_tensor(body_vertices, dtype=torch.float32)
    faces_t = torch.as_tensor(faces, dtype=torch.long)
    normals = vertex_normals(vertices, faces_t).detach()
    edges = torch.as_tensor(unique_edges(faces)[0])
    offsets = torch.zeros(len(vertices), requires_grad=True)
    scan_tree = cKDTree(scan_points)
    scan = torch.as_tensor(scan_points, dtype=torch.float32)
    optimizer = torch.optim.Adam([offsets], lr=0.003)
    for step in range(iterations):
        displaced = vertices + offsets[:, None] * normals
        pick = torch.as_tensor(rng.integers(0, len(scan), min(points, len(scan))))
        tree = cKDTree(displaced.detach().numpy())
        _, nearest = tree.query(scan[pick].numpy(), workers=-1)
        scan_to_body = geman_mcclure((scan[pick] - displaced[torch.as_tensor(nearest)]).norm(dim=-1)).mean()
        vpick = torch.as_tensor(rng.integers(0, len(vertices), min(points, len(vertices))))
        _, nearest_scan = scan_tree.query(displaced[vpick].detach().numpy(), workers=-1)
        body_to_scan = geman_mcclure((displaced[vpick] - scan[torch.as_tensor(nearest_scan)]).norm(dim=-1)).mean()
        smooth = (offsets[edges[:, 0]] - offsets[edges[:, 1]]).square().mean()
        loss = 1e4 * (scan_to_body + body_to_scan) + 1e4 * smoothness * smooth
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    with torch.no_grad():
        return (vertices + offsets[:, None] * normals).numpy().astype(np.float64)
