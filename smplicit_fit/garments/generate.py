"""From a latent code to garment meshes: canonical extraction on a body, mirroring, posing (paper Sec. 3.4-3.5)."""
from dataclasses import dataclass

import numpy as np
import torch
from torch.nn.utils import parametrize

from ..geometry.transforms import apply_affine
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
    pose_maps: np.ndarray | None = None  # (V, 3, 4) after pose_mesh: the maps that posed it from the canonical one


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
            vertices = tighten_shell(model, body, shape, z, vertices, model.threshold / 3, max_step=0.5 * level,
                                     bf16=bf16)
    if model.cls == "shoes" and len(faces):
        right_v, right_f = mirror_x(vertices, faces)
        faces = np.concatenate([faces, right_f + len(vertices)])
        vertices = np.concatenate([vertices, right_v])
    return GarmentMesh(model.cls, vertices, faces, extracted.evaluations, extracted.components)


def garment_pose_maps(model: GarmentModel, body, mesh: GarmentMesh, shape, pose, transl=None) -> np.ndarray:
    """Per-vertex maps (V, 3, 4) from the class's canonical pose to `pose` for a canonical garment mesh.

    Each vertex takes the skinning of its nearest body vertex (paper Sec. 3.5), averaged along the seams
    where that would tear the garment (`skinning.surface_pose_maps`)."""
    return body.surface_pose_maps(mesh.vertices, mesh.faces, shape, pose, transl, model.pose_kind)


def pose_mesh(model: GarmentModel, body, mesh: GarmentMesh, shape, pose, transl=None) -> GarmentMesh:
    """The garment in `pose`: each vertex moved by its map from `garment_pose_maps`, which it keeps
    (`pose_maps`), so that a later move of the posed garment is taken back to the canonical one without
    computing them again (`canonical_displacement`)."""
    maps = garment_pose_maps(model, body, mesh, shape, pose, transl)
    return GarmentMesh(mesh.cls, apply_affine(maps, mesh.vertices), mesh.faces, mesh.evaluations, mesh.components,
                       maps)


def canonical_displacement(model: GarmentModel, body, mesh: GarmentMesh, displacement: np.ndarray, shape, pose,
                           transl=None, maps=None) -> np.ndarray:
    """The canonical-frame displacement (V, 3) of canonical `mesh` that moves its posed vertices (`pose_mesh`)
    by `displacement` (V, 3): each vertex's map inverted, so that an edited posed garment poses the same way
    again. (Moving the vertices moves their nearest body vertices little; the map is taken where they are.)
    maps: the posed mesh's `pose_maps` for this shape and pose, where the caller has them."""
    maps = garment_pose_maps(model, body, mesh, shape, pose, transl) if maps is None else maps
    return np.linalg.solve(maps[:, :, :3], np.asarray(displacement, np.float64)[..., None])[..., 0]
