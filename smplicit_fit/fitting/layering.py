"""Garments worn under others kept under them: where the scan shows garment B, no other garment may show
through it.

Each garment is fitted on its own scan points; where it is hidden (a trouser waist under a jacket) nothing
but its model's prior places it, and it may come out through the outer garment's shell: a band of trousers
across a jacket's back. Heights are measured along the posed body's vertex normals: at each body vertex, the
outer garment's lowest height (its shell's inner side), and any vertex of a garment hidden there (its nearest
scan point is labelled B) is lowered to `gap` under it, never into the body. Each pair of garments gets one
order, the one that lowers more vertices: a fitted jacket hem a little longer than the scan's stays over
the trousers, a shirt tucked into trousers stays under them. Fitting is not changed; the written meshes are,
posed and canonical alike.
"""
import numpy as np
import trimesh
from scipy.spatial import cKDTree

from ..garment_classes import LABELS

GAP = 0.0015  # between the inner garment and the outer one's inner side: shells are 1 mm either side of a surface
FLOOR = 0.001  # the lowest height over the body that a lowered vertex is given


def tuck_under(garments: dict, body_vertices: np.ndarray, body_faces: np.ndarray, points: np.ndarray,
               labels: np.ndarray, gap: float = GAP, spread: int = 3) -> dict:
    """{class: (V, 3) displacement} for posed garment meshes {class: (vertices (V, 3), faces)} on the posed
    body, given the scan's fitting points (N, 3) and their labels (N,). Garments that nothing covers get
    zeros. Each lowering is spread `spread` rings over the garment's own mesh (never made smaller), so that
    edges where the scan's labels change are dented smoothly, not torn vertex by vertex."""
    scan_label = labels[cKDTree(points).query(np.concatenate([v for v, _ in garments.values()]), workers=-1)[1]]
    under = dict(zip(garments, np.split(scan_label, np.cumsum([len(v) for v, _ in garments.values()])[:-1])))
    covered = {(cls, outer): under[cls] == LABELS[outer] for cls in garments for outer in garments if outer != cls}
    return lower_under(garments, body_vertices, body_faces, covered, None, gap, spread)


def lower_under(garments: dict, body_vertices: np.ndarray, body_faces: np.ndarray, covered: dict,
                order: set | None = None, gap: float = GAP, spread: int = 3, fill_rounds: int = 2) -> dict:
    """{class: (V, 3) displacement} lowering each garment (posed meshes {class: (vertices, faces)}) to `gap`
    under the inner side of the garments worn over it, where covered[(cls, outer)] ((V,) bool) says its
    vertices lie under `outer`. order: the (inner, outer) pairs to apply; None: for each pair the order that
    lowers more vertices (the scan's labels decide). fill_rounds: how far (rings of body vertices) an outer
    garment counts as covering beyond the body vertices nearest to its own (`_inner_heights`)."""
    body = trimesh.Trimesh(body_vertices, body_faces, process=False)
    normals = np.asarray(body.vertex_normals)
    nearest_body, height = body_heights(garments, body_vertices, normals)
    edges = body.edges_unique
    inner = {cls: _inner_heights(nearest_body[cls], height[cls], len(body_vertices), edges, fill_rounds)
             for cls in garments}
    # excess[a, b]: how far each vertex of a comes out of b's inner side where it lies under b (0 elsewhere).
    floor = {cls: np.minimum(height[cls], FLOOR) for cls in garments}  # a vertex is never lowered below it
    excess = {}
    for cls in garments:
        for outer in garments:
            if outer != cls:
                limit = np.where(covered[cls, outer], inner[outer][nearest_body[cls]] - gap, np.inf)
                excess[cls, outer] = np.maximum(height[cls] - np.maximum(limit, floor[cls]), 0.0)
    out = {}
    for cls, (vertices, faces) in garments.items():
        lower = np.zeros(len(vertices))
        for outer in garments:
            if outer == cls:
                continue
            if order is None:  # one order per pair: the one with more vertices to lower
                applies = np.count_nonzero(excess[cls, outer]) > np.count_nonzero(excess[outer, cls])
            else:
                applies = (cls, outer) in order
            if applies:
                lower = np.maximum(lower, excess[cls, outer])
        lower = _spread(lower, faces, spread)
        lower = np.minimum(lower, height[cls] - floor[cls])
        out[cls] = -lower[:, None] * normals[nearest_body[cls]]
    return out


def body_heights(garments: dict, body_vertices: np.ndarray, normals: np.ndarray):
    """({class: (V,) nearest body vertex}, {class: (V,) height over it along its normal}) of posed garments."""
    body_tree = cKDTree(body_vertices)
    nearest_body, height = {}, {}
    for cls, (vertices, _) in garments.items():
        _, k = body_tree.query(vertices, workers=-1)
        nearest_body[cls] = k
        height[cls] = ((vertices - body_vertices[k]) * normals[k]).sum(1)
    return nearest_body, height


def _inner_heights(nearest, height, count, edges, fill_rounds=2) -> np.ndarray:
    """(count,) per body vertex: the lowest height of the garment vertices nearest to it (inf where none);
    vertices without one get their neighbours' lowest (along `edges` (E, 2)), `fill_rounds` rings deep, so
    the finer garment mesh leaves no uncovered body vertex inside what it covers."""
    inner = np.full(count, np.inf)
    np.minimum.at(inner, nearest, height)
    for _ in range(fill_rounds):
        ring = inner.copy()
        np.minimum.at(ring, edges[:, 0], inner[edges[:, 1]])
        np.minimum.at(ring, edges[:, 1], inner[edges[:, 0]])
        inner = np.where(np.isfinite(inner), inner, ring)
    return inner


def _spread(values, faces, rounds) -> np.ndarray:
    """values (V,) >= 0 on a mesh, each round the larger of a vertex's own and its neighbours' mean."""
    if rounds == 0 or not np.any(values):
        return values
    mesh = trimesh.Trimesh(np.zeros((len(values), 3)), faces, process=False)
    neighbour_mean = trimesh.smoothing.laplacian_calculation(mesh, equal_weight=True).tocsr()
    for _ in range(rounds):
        values = np.maximum(values, neighbour_mean @ values)
    return values
