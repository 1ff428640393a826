"""Training data of one garment: unsigned-distance samples and the body's UV occlusion map (paper Sec. 3.2-3.3)."""
import numpy as np
import open3d as o3d

from ..body import occlusion_map
from .body_context import BodyContext
from .fields import MeshDistance
from .garment import D_MAX, Garment

OCCLUSION_SIZE = 128
# Shares of the distance samples: uniform in the box, near the surface (wide), near the surface (tight).
SAMPLE_MIX = (0.3, 0.35, 0.35)
NEAR_SIGMA = {"wide": 0.02, "tight": 0.004}


def sample_box(garment: Garment, margin: float = 0.08):
    """Where the class's distance samples are drawn: the garment's bounds grown by `margin` metres."""
    return garment.vertices.min(0) - margin, garment.vertices.max(0) + margin


def surface_points(vertices, faces, count, rng):
    """Area-uniform random points on a triangle mesh."""
    tri = vertices[faces]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    face = rng.choice(len(faces), size=count, p=area / area.sum())
    r1, r2 = rng.random(count), rng.random(count)
    s = np.sqrt(r1)
    w = np.stack([1 - s, s * (1 - r2), s * r2], 1)
    return (tri[face] * w[:, :, None]).sum(1)


def distance_samples(garment: Garment, count: int, rng: np.random.Generator, box=None):
    """Points (count, 3) and their unsigned distance (count,) to the garment, clipped at the class's d_max."""
    lo, hi = box if box is not None else sample_box(garment)
    d_max = D_MAX[garment.cls]
    n_uniform = int(count * SAMPLE_MIX[0])
    n_wide = int(count * SAMPLE_MIX[1])
    n_tight = count - n_uniform - n_wide
    scale = min(1.0, d_max / 0.1)  # shoes: a narrower band, matching their smaller d_max
    uniform = lo + (hi - lo) * rng.random((n_uniform, 3))
    wide = surface_points(garment.vertices, garment.faces, n_wide, rng) + rng.normal(0, NEAR_SIGMA["wide"] * scale, (n_wide, 3))
    tight = surface_points(garment.vertices, garment.faces, n_tight, rng) + rng.normal(0, NEAR_SIGMA["tight"] * scale, (n_tight, 3))
    points = np.concatenate([uniform, wide, tight])
    distance = MeshDistance(garment.vertices, garment.faces).unsigned(points)
    return points, np.minimum(distance, d_max)


def coverage(ctx: BodyContext, garment: Garment, reach: float = 0.15) -> np.ndarray:
    """Per body vertex (V,) 1 where the garment covers it: a ray along the vertex normal meets the garment."""
    import trimesh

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


def dequantise(codes, lo, hi):
    return lo + (hi - lo) * (codes.astype(np.float64) / 65535.0)
