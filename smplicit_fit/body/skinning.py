"""Posing and unposing of free points with the skinning of their nearest body vertex (paper Sec. 3.5, 4.2).

Pure functions on tensors (numpy arrays for surfaces); the body models supply the per-vertex transforms.
"""
import numpy as np
import torch
import trimesh
from scipy.spatial import cKDTree

from ..geometry.transforms import apply_affine

# An edge that the nearest body vertices' maps stretch past SEAM_STRETCH times its canonical length has its
# ends on different limbs (skin itself stretches less): there a surface posed that way would tear, and the
# maps are averaged over the surface out to SEAM_BLEND_RADIUS from such edges.
SEAM_STRETCH = 1.5
SEAM_BLEND_RADIUS = 0.03  # metres
# Skin weights that differ by more than this (L1, of 2 at most) across an edge come from different bones.
SEAM_WEIGHT_JUMP = 1.0
# Threads for the nearest-vertex queries: a fitting step asks a few thousand points, for which scipy's
# threads (started per query) cost more than they save, and the second core is busy with the fit's other
# process (`fitting.parallel`) or another batch worker.
QUERY_WORKERS = 1


def nearest_vertices(vertices: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """Index (B, N) of the nearest of the vertices (B, V, 3) for each point (B, N, 3); no gradient."""
    out = []
    for verts, pts in zip(vertices.detach().cpu().numpy(), points.detach().cpu().numpy()):
        out.append(cKDTree(verts, leafsize=16).query(pts, workers=QUERY_WORKERS)[1])
    return torch.as_tensor(np.stack(out), dtype=torch.long, device=points.device)


def gather_vertex_transforms(transforms: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """Pick per-vertex maps (B, V, 3, 4) at vertex indices (B, N) -> (B, N, 3, 4)."""
    return torch.gather(transforms, 1, index[..., None, None].expand(-1, -1, 3, 4))


def pose_with_nearest_vertex(points, source_vertices, source_to_target):
    """Move points (B, N, 3) given in the source pose with the map of their nearest source vertex.

    source_vertices: (B, V, 3); source_to_target: (B, V, 3, 4) per-vertex maps source -> target pose.
    """
    index = nearest_vertices(source_vertices, points)
    return apply_affine(gather_vertex_transforms(source_to_target, index), points)


def _consistent_source_vertex(points, source_vertices, target_vertices, target_to_source, candidates):
    """Vertex index (N,) whose map sends each target-pose point to a place where that vertex is the nearest
    source vertex, so that posing the unposed point gives the point back.

    points (N, 3), source/target_vertices (V, 3) as numpy; target_to_source (V, 3, 4) as a tensor.
    """
    target_tree = cKDTree(target_vertices)
    source_tree = cKDTree(source_vertices)
    maps = target_to_source.detach()
    points_t = torch.as_tensor(points, dtype=maps.dtype)
    index = target_tree.query(points, workers=QUERY_WORKERS)[1]
    unposed = apply_affine(maps[index], points_t).numpy()
    check = source_tree.query(unposed, workers=QUERY_WORKERS)[1]
    bad = np.nonzero(check != index)[0]
    if len(bad):
        _, cand = target_tree.query(points[bad], k=candidates, workers=QUERY_WORKERS)  # (n_bad, K), nearest first
        trial = apply_affine(maps[cand], points_t[bad, None, :].expand(-1, candidates, -1)).numpy()
        own = np.linalg.norm(trial - source_vertices[cand], axis=-1)
        best = source_tree.query(trial.reshape(-1, 3), workers=QUERY_WORKERS)[0].reshape(own.shape)
        # 0 where the candidate is consistent; argmin keeps the nearest consistent one, or else the least wrong.
        gap = np.round(own - best, 7)
        index[bad] = cand[np.arange(len(bad)), gap.argmin(axis=1)]
    return index


def unpose_with_nearest_vertex(points, source_vertices, target_vertices, target_to_source, candidates: int = 8):
    """Inverse of `pose_with_nearest_vertex`: points (B, N, 3) in the target pose back to the source pose.

    target_to_source: (B, V, 3, 4) per-vertex maps target -> source pose, the inverses of the maps that
    `pose_with_nearest_vertex` takes (the body composes them from its own maps with one inversion).

    Each point takes the map of a vertex chosen so that posing the result returns the point exactly: the
    nearest target vertex when that is consistent, otherwise the nearest consistent one of its `candidates`
    nearest target vertices (where body parts come close in the target pose, the nearest one can belong to
    another limb). Differentiable in the maps, not in the discrete choice. Where skinning folds space (two
    canonical points map to one posed point) the nearer of the two is returned.
    """
    index = [
        _consistent_source_vertex(p, s, t, m, candidates)
        for p, s, t, m in zip(
            points.detach().cpu().numpy(),
            source_vertices.detach().cpu().numpy(),
            target_vertices.detach().cpu().numpy(),
            target_to_source.cpu(),
        )
    ]
    index = torch.as_tensor(np.stack(index), dtype=torch.long, device=points.device)
    return apply_affine(gather_vertex_transforms(target_to_source, index), points)


def surface_pose_maps(canonical_vertices: torch.Tensor, vertex_maps: torch.Tensor, vertices: np.ndarray,
                      faces: np.ndarray) -> np.ndarray:
    """Per-vertex maps (V, 3, 4) that pose a canonical surface (a garment) lying on the canonical body.

    canonical_vertices (N, 3), vertex_maps (N, 3, 4): the body's, from its `pose_maps`. Each surface vertex
    takes its nearest body vertex's map (paper Sec. 3.5). Where neighbouring surface vertices take theirs
    from different limbs, that tears the surface: a skirt's midline followed the left leg on one side and the
    right leg on the other and opened from hip to hem when the legs moved from A* to A (flared prototype at
    256^3: 679 edges stretched over twice their canonical length, up to 21x); a T-shirt's armpits and long
    hair over the shoulders opened the same way. So within SEAM_BLEND_RADIUS of such edges
    (measured along the surface) the maps are averaged (`blend_near_seams`): every vertex elsewhere moves
    exactly as its nearest body vertex's map says."""
    with torch.no_grad():
        points = torch.as_tensor(vertices, dtype=canonical_vertices.dtype)[None]
        nearest = nearest_vertices(canonical_vertices[None], points)
        maps = gather_vertex_transforms(vertex_maps[None], nearest)[0].numpy().astype(np.float64)
    if len(faces) == 0:
        return maps
    edges = _edges(faces)
    posed = apply_affine(maps, vertices)
    length = np.linalg.norm(vertices[edges[:, 0]] - vertices[edges[:, 1]], axis=1)
    seam = np.linalg.norm(posed[edges[:, 0]] - posed[edges[:, 1]], axis=1) > SEAM_STRETCH * length
    return blend_near_seams(maps.reshape(-1, 12), vertices, faces, edges[seam]).reshape(-1, 3, 4)


def surface_weights(canonical_vertices: np.ndarray, vertex_weights: np.ndarray, vertices: np.ndarray,
                    faces: np.ndarray) -> np.ndarray:
    """Skin weights (V, N) for a canonical surface (a garment) lying on the canonical body, for a rigged avatar:
    each vertex its nearest body vertex's weights (canonical_vertices (B, 3), vertex_weights (B, N)), as
    `surface_pose_maps` takes its maps, and averaged the same way near the edges whose ends take their
    weights from different bones (more than half the weight changes hands: a skirt's midline between the
    legs, an armpit, hair on the shoulders), where any pose that moves those bones apart would tear it."""
    nearest = cKDTree(canonical_vertices).query(vertices, workers=-1)[1]
    vertex_weights = np.asarray(vertex_weights, np.float64)
    used = np.flatnonzero(vertex_weights[np.unique(nearest)].any(0))  # the bones this surface can follow
    table = vertex_weights[:, used]
    weights = np.zeros((len(vertices), vertex_weights.shape[1]))
    if len(faces) == 0:
        weights[:, used] = table[nearest]
        return weights
    # Edges compared once per pair of body vertices they take their weights from (most share one).
    edges = _edges(faces)
    # Each pair as one integer (a * B + b sorts as the pairs do): numpy's 1-D unique is far faster than its
    # row-wise one (0.01 against 0.24 s for a shoe's 50k edges).
    ends, count = nearest[edges].astype(np.int64), len(canonical_vertices)
    keys, inverse = np.unique(ends[:, 0] * count + ends[:, 1], return_inverse=True)
    pairs = np.stack([keys // count, keys % count], axis=1)
    jump = np.abs(table[pairs[:, 0]] - table[pairs[:, 1]]).sum(1) > SEAM_WEIGHT_JUMP
    weights[:, used] = blend_near_seams(table[nearest], vertices, faces, edges[jump[inverse.ravel()]])
    return weights


def blend_near_seams(values: np.ndarray, vertices: np.ndarray, faces: np.ndarray, seam_edges: np.ndarray) -> np.ndarray:
    """Per-vertex values (V, K) averaged over the surface out to SEAM_BLEND_RADIUS from the seam edges (E, 2)
    by a lazy random walk over the mesh's edges, the vertices beyond held as they are, with enough steps to
    spread that far whatever the mesh's resolution."""
    if len(seam_edges) == 0:
        return values
    edges = _edges(faces)
    edge = max(float(np.median(np.linalg.norm(vertices[edges[:, 0]] - vertices[edges[:, 1]], axis=1))), 1e-6)
    surface = trimesh.Trimesh(vertices, faces, process=False)
    average = trimesh.smoothing.laplacian_calculation(surface, equal_weight=True).tocsr()
    blended = np.zeros(len(vertices), bool)
    blended[np.asarray(seam_edges).ravel()] = True
    for _ in range(int(np.ceil(SEAM_BLEND_RADIUS / edge))):  # one ring of neighbours per edge length
        blended |= (average @ blended) > 0
    rows, flat = average[blended], np.array(values, np.float64)
    # A step stays with probability 1/2 or moves to a neighbour about one edge away: the walk's spread after
    # n steps is about edge * sqrt(n / 2).
    for _ in range(int(np.ceil(2 * (SEAM_BLEND_RADIUS / edge) ** 2))):
        flat[blended] = 0.5 * flat[blended] + 0.5 * (rows @ flat)
    return flat


def _edges(faces: np.ndarray) -> np.ndarray:
    """(3F, 2) vertex pairs: each edge once per face it bounds."""
    return faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
