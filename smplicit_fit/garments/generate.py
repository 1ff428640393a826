"""From a latent code to garment meshes: canonical extraction on a body, mirroring, posing (paper Sec. 3.4-3.5)."""
from dataclasses import dataclass

import numpy as np
import torch
import trimesh
from torch.nn.utils import parametrize

from ..body import skinning
from .extract import CHILD_LIPSCHITZ, extract_mesh
from .model import GarmentModel
from .network import FixedCodeDecoder
from .precision import network_precision


@dataclass
class GarmentMesh:
    cls: str
    vertices: np.ndarray  # (V, 3) canonical frame of the class's canonical pose (or posed, after pose_mesh)
    faces: np.ndarray
    evaluations: int = 0
    components: int = 0


def fixed_code_decoder(model: GarmentModel, body, shape: torch.Tensor, z) -> FixedCodeDecoder:
    """The model's network for one body shape and one code, with both folded in once."""
    with torch.no_grad():
        bias = model.decoder.body_bias(model.clusters(body, shape).float())
        z = torch.as_tensor(z, dtype=torch.float32).reshape(1, -1)
        return model.decoder.fixed_code_layers(bias, z[:, : model.cut_dim], z[:, model.cut_dim :])


def udf_function(model: GarmentModel, body, shape: torch.Tensor, z: torch.Tensor, bf16: bool | None = None):
    """A numpy field (N, 3) -> (N,) for extraction."""
    decoder = fixed_code_decoder(model, body, shape, z)

    def field(points: np.ndarray) -> np.ndarray:
        with torch.no_grad(), network_precision(bf16):
            out = decoder(torch.as_tensor(points))
        return out.float().numpy()

    return field


def tighten_shell(model: GarmentModel, body, shape, z, vertices: np.ndarray, level: float, steps: int = 2,
                  chunk: int = 8192, max_step: float | None = None, bf16: bool | None = None) -> np.ndarray:
    """Move shell vertices along the field's gradient onto the `level` set (a Newton step on the distance):
    the shell marching cubes finds at t_d sits t_d off the garment; this brings both sides closer."""
    decoder = fixed_code_decoder(model, body, shape, z)
    out = np.array(vertices, dtype=np.float32)
    for _ in range(steps):
        for start in range(0, len(out), chunk):
            points = torch.as_tensor(out[start : start + chunk]).requires_grad_(True)
            with network_precision(bf16):
                value = decoder(points).float()
            (gradient,) = torch.autograd.grad(value.sum(), points)
            step = ((value - level) / gradient.square().sum(-1).clamp_min(0.25))[:, None] * gradient
            # Never more than half the shell's thickness at once.
            limit = max_step if max_step is not None else 0.5 * model.threshold
            step = step.clamp(-limit, limit)
            out[start : start + chunk] -= step.detach().numpy()
    return out.astype(np.float64)


def mirror_x(vertices: np.ndarray, faces: np.ndarray):
    """Mirror image across the body's mid-plane (x -> -x), with faces re-oriented."""
    return vertices * np.array([-1.0, 1.0, 1.0]), faces[:, ::-1].copy()


STEEP_CLIP = 0.05  # metres: fields clipped closer to their surface than this skip the children's test


def extraction_settings(model: GarmentModel, lo, hi, resolution: int) -> dict:
    """`extract_mesh` keywords for a garment: the shell's level, the clip, the children's test.

    The shell is extracted at max(t_d, 0.8 voxel), so that grid samples always fall inside it and it has no
    holes at coarse resolutions. The shoe field, trained only within its 1 cm clip, rises up to twice as fast
    as a distance near its surface: with slope 1.2 the children's test dropped cells holding its surface at
    192^3 (faces lost); with 2 it dropped none and saved nothing."""
    level = max(model.threshold, 0.8 * float((np.asarray(hi) - np.asarray(lo)).max()) / resolution)
    return {"threshold": level, "resolution": resolution, "clip": model.d_max,
            "child_lipschitz": CHILD_LIPSCHITZ if model.d_max >= STEEP_CLIP else None}


def garment_mesh(model: GarmentModel, body, shape: torch.Tensor, z, resolution: int = 256, bf16: bool | None = None,
                 tighten: bool = True) -> GarmentMesh:
    """The canonical garment mesh for code z on the shaped body; shoes come as a left and a mirrored right.

    Extracted as `extraction_settings` says; tighten then moves the shell's vertices onto the t_d / 3 level
    (`tighten_shell`), close to the garment."""
    lo, hi = model.box(body, shape)
    settings = extraction_settings(model, lo, hi, resolution)
    level = settings["threshold"]
    with parametrize.cached():  # the weight-normalised weights, computed once for all evaluations
        extracted = extract_mesh(udf_function(model, body, shape, z, bf16), lo, hi, **settings)
        vertices, faces = extracted.vertices, extracted.faces
        if tighten and len(vertices):
            vertices = tighten_shell(model, body, shape, z, vertices, model.threshold / 3, max_step=0.5 * level, bf16=bf16)
    if model.cls == "shoes" and len(faces):
        right_v, right_f = mirror_x(vertices, faces)
        faces = np.concatenate([faces, right_f + len(vertices)])
        vertices = np.concatenate([vertices, right_v])
    return GarmentMesh(model.cls, vertices, faces, extracted.evaluations, extracted.components)


# An edge that the nearest body vertices' maps stretch past SEAM_STRETCH times its canonical length has its
# ends on different limbs (skin itself stretches less): there the garment would tear, and the maps are
# averaged over the garment's surface out to POSE_BLEND_RADIUS from such edges.
SEAM_STRETCH = 1.5
POSE_BLEND_RADIUS = 0.03  # metres


def garment_pose_maps(model: GarmentModel, body, mesh: GarmentMesh, shape, pose, transl=None,
                      blend_seams: bool = True) -> np.ndarray:
    """Per-vertex maps (V, 3, 4) from the class's canonical pose to `pose` for a canonical garment mesh.

    Each vertex takes the skinning of its nearest body vertex (paper Sec. 3.5). Where neighbouring garment
    vertices take theirs from different limbs, that tears the garment: a skirt's midline followed the left
    leg on one side and the right leg on the other and opened from hip to hem when the legs moved from A* to
    A (flared prototype at 256^3: 679 edges stretched over twice their canonical length, up to 21x); a
    T-shirt's armpits and long hair over the shoulders opened the same way. Within POSE_BLEND_RADIUS of such
    edges (measured along the garment) the maps are averaged by a lazy random walk over the mesh's edges,
    the vertices beyond held as they are, with enough steps to spread that far whatever the extraction's
    resolution: every vertex elsewhere moves exactly as its nearest body vertex's map says.

    blend_seams=False: the nearest body vertex's map everywhere. A fit takes that: it unposes the scan with
    each point's nearest body vertex (`unpose_points`), so the garment it fits in the canonical pose lands on
    the scan only when posed the same way (blended, the wardrobe scans' skirts came out 0.2-2.0 mm farther
    from the scan, their tops and hair up to 0.2 mm, as those scans are posed by nearest vertex too)."""
    with torch.no_grad():
        canonical, maps = body.pose_maps(shape, pose, transl, model.pose_kind)
        points = torch.as_tensor(mesh.vertices, dtype=body.dtype)[None]
        maps = skinning.gather_vertex_transforms(maps, skinning.nearest_vertices(canonical, points))[0]
    maps = maps.numpy().astype(np.float64)
    if len(mesh.faces) == 0 or not blend_seams:
        return maps
    posed = skinning.apply_affine(maps, mesh.vertices)
    edges = mesh.faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)  # each edge once per face it bounds
    length = np.linalg.norm(mesh.vertices[edges[:, 0]] - mesh.vertices[edges[:, 1]], axis=1)
    seam = np.linalg.norm(posed[edges[:, 0]] - posed[edges[:, 1]], axis=1) > SEAM_STRETCH * length
    if not seam.any():
        return maps
    edge = max(float(np.median(length)), 1e-6)  # metres
    shell = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
    average = trimesh.smoothing.laplacian_calculation(shell, equal_weight=True).tocsr()
    blended = np.zeros(len(mesh.vertices), bool)
    blended[edges[seam].ravel()] = True
    for _ in range(int(np.ceil(POSE_BLEND_RADIUS / edge))):  # one ring of neighbours per edge length
        blended |= (average @ blended) > 0
    rows, flat = average[blended], maps.reshape(-1, 12)
    # A step stays with probability 1/2 or moves to a neighbour about one edge away: the walk's spread after
    # n steps is about edge * sqrt(n / 2).
    for _ in range(int(np.ceil(2 * (POSE_BLEND_RADIUS / edge) ** 2))):
        flat[blended] = 0.5 * flat[blended] + 0.5 * (rows @ flat)
    return flat.reshape(-1, 3, 4)


def pose_mesh(model: GarmentModel, body, mesh: GarmentMesh, shape, pose, transl=None,
              blend_seams: bool = True) -> GarmentMesh:
    """The garment in `pose`: each vertex moved by its map from `garment_pose_maps`."""
    posed = skinning.apply_affine(garment_pose_maps(model, body, mesh, shape, pose, transl, blend_seams), mesh.vertices)
    return GarmentMesh(mesh.cls, posed, mesh.faces, mesh.evaluations, mesh.components)


def canonical_displacement(model: GarmentModel, body, mesh: GarmentMesh, displacement: np.ndarray, shape, pose,
                           transl=None, blend_seams: bool = True) -> np.ndarray:
    """The canonical-frame displacement (V, 3) of canonical `mesh` that moves its posed vertices (`pose_mesh`)
    by `displacement` (V, 3): each vertex's map inverted, so that an edited posed garment poses the same way
    again. (Moving the vertices moves their nearest body vertices little; the map is taken where they are.)"""
    linear = garment_pose_maps(model, body, mesh, shape, pose, transl, blend_seams)[:, :, :3]
    return np.linalg.solve(linear, np.asarray(displacement, np.float64)[..., None])[..., 0]
