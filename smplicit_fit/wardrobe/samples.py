"""Training data of one garment: unsigned-distance samples and the body's UV occlusion map (paper Sec. 3.2-3.3)."""
import numpy as np
import open3d as o3d
import trimesh

from ..body import occlusion_map
from ..geometry.distance import MeshDistance
from ..geometry.mesh_ops import boundary_edges
from .body_context import BodyContext
from .garment import D_MAX, Garment

OCCLUSION_SIZE = 128
# Shares of the distance samples: uniform in the class's region box, near the garment (wide), near the
# garment (tight), and near the body within the region: the last tell the model where this garment is
# absent although others of its class are there (no sleeves on a tank).
SAMPLE_MIX = (0.25, 0.25, 0.35, 0.15)
NEAR_SIGMA = {"wide": 0.02, "tight": 0.004, "body": 0.02, "boundary": 0.02}


def sample_box(garment: Garment, margin: float = 0.08):
    """Where the class's distance samples are drawn: the garment's bounds grown by `margin` metres."""
    return garment.vertices.min(0) - margin, garment.vertices.max(0) + margin


def surface_points(vertices, faces, count, rng):
    """Area-uniform random points on a triangle mesh."""
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    return trimesh.sample.sample_surface(mesh, count, seed=rng)[0]


def boundary_points(vertices, faces, count, rng):
    """Length-uniform random points on the garment's open edges (hem, cuffs, neckline, a jacket's front)."""
    boundary = boundary_edges(faces)
    if len(boundary) == 0:
        return surface_points(vertices, faces, count, rng)
    start, end = vertices[boundary[:, 0]], vertices[boundary[:, 1]]
    lengths = np.linalg.norm(end - start, axis=1)
    pick = rng.choice(len(boundary), size=count, p=lengths / lengths.sum())
    t = rng.random((count, 1))
    return start[pick] + t * (end[pick] - start[pick])


def distance_samples(garment: Garment, count: int, rng: np.random.Generator, box=None, body_vertices=None,
                     boundary_share: float = 0.0):
    """Points (count, 3) and their unsigned distance (count,) to the garment, clipped at the class's d_max.

    box: the region to sample uniformly (default: the garment's bounds grown by 8 cm); body_vertices: the
    body in the garment's pose, for the samples near the body (skipped if None); boundary_share: the share
    drawn around the garment's open edges, where a field that ignores them closes a narrow opening (an
    open jacket's front is under 1 % of the other samples). The other shares shrink to make room."""
    lo, hi = box if box is not None else sample_box(garment)
    d_max = D_MAX[garment.cls]
    n_boundary = int(count * boundary_share)
    rest = count - n_boundary
    n_uniform, n_wide, n_tight = (int(rest * share) for share in SAMPLE_MIX[:3])
    n_body = rest - n_uniform - n_wide - n_tight
    if body_vertices is None:
        n_tight, n_body = n_tight + n_body, 0
    scale = min(1.0, d_max / 0.1)  # shoes: a narrower band, matching their smaller d_max
    uniform = lo + (hi - lo) * rng.random((n_uniform, 3))
    wide = (surface_points(garment.vertices, garment.faces, n_wide, rng)
            + rng.normal(0, NEAR_SIGMA["wide"] * scale, (n_wide, 3)))
    tight = (surface_points(garment.vertices, garment.faces, n_tight, rng)
             + rng.normal(0, NEAR_SIGMA["tight"] * scale, (n_tight, 3)))
    parts = [uniform, wide, tight]
    if n_body:
        inside = np.all((body_vertices > lo) & (body_vertices < hi), axis=1)
        anchors = body_vertices[inside] if inside.any() else body_vertices
        parts.append(anchors[rng.integers(0, len(anchors), n_body)]
                     + rng.normal(0, NEAR_SIGMA["body"] * scale, (n_body, 3)))
    if n_boundary:
        edge = boundary_points(garment.vertices, garment.faces, n_boundary, rng)
        parts.append(edge + rng.normal(0, NEAR_SIGMA["boundary"] * scale, (n_boundary, 3)))
    points = np.clip(np.concatenate(parts), lo, hi)  # stored quantised within the box
    distance = MeshDistance(garment.vertices, garment.faces).unsigned(points)
    return points, np.minimum(distance, d_max)


def coverage(ctx: BodyContext, garment: Garment, reach: float = 0.15) -> np.ndarray:
    """Per body vertex (V,) 1 where the garment covers it: a ray along the vertex normal meets the garment."""
    vertices = ctx.vertices[garment.pose]
    normals = trimesh.Trimesh(vertices, ctx.faces, process=False).vertex_normals
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(
        o3d.core.Tensor(garment.vertices.astype(np.float32)), o3d.core.Tensor(garment.faces.astype(np.uint32))
    )
    rays = np.concatenate([vertices + 1e-4 * normals, normals], 1).astype(np.float32)
    hit = scene.cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy()
    covered = hit < reach
    if garment.cls == "shoes":  # one shoe is built; the right foot wears its mirror
        from ..body import PART_INDEX

        left = ctx.parts == PART_INDEX["foot_l"]
        mirrored = covered.copy()
        right_of = ctx.part_tree(garment.pose).query(vertices[left] * np.array([-1.0, 1.0, 1.0]))[1]
        mirrored[right_of] |= covered[left]
        covered = mirrored
    return covered.astype(np.float32)


def occlusion_image(ctx: BodyContext, covered: np.ndarray) -> np.ndarray:
    return occlusion_map(ctx.body.uv, ctx.faces, covered, size=OCCLUSION_SIZE)


def quantise(points, lo, hi):
    """uint16 coordinates within the box: 0.03 mm steps over 2 m, half the bytes of float32."""
    scaled = (points - lo) / (hi - lo)
    return np.round(np.clip(scaled, 0, 1) * 65535).astype(np.uint16)
