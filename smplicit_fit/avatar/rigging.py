"""An outfit as a rigged character: the body model's skeleton in the fitted pose (and the clip's poses), the
body skinned with the model's own weights, each garment skinned with weights from the body near it, every
mesh bound so that the fitted pose gives the fitted meshes.

Everything is in the canonical frame (metres, y up, facing +z): glTF's own convention, whatever the scan's
units and up axis were.
"""
from dataclasses import dataclass

import numpy as np
import torch

from ..body import skinning
from ..geometry.transforms import apply_affine, apply_transform

# Bone influences a vertex keeps: what every glTF consumer reads (JOINTS_0 / WEIGHTS_0). On Anny's body the
# four largest carry 99.5 % of the weight on average, 78 % at worst; measured on a fitted pose the dropped
# rest moves the body 0.7 mm at the 99th percentile, 3.5 mm at most.
INFLUENCES = 4


@dataclass
class SkinnedMesh:
    """One mesh of the avatar in the rig's bind pose, with its skin."""

    name: str  # the class: body, upper, pants, ...
    vertices: np.ndarray  # (V, 3) bind pose, canonical frame, metres
    faces: np.ndarray  # (F, 3)
    weights: np.ndarray  # (V, N) skin weights, at most INFLUENCES non-zero a row, rows summing to 1
    colour: tuple  # (3,) sRGB 0-255, the mesh's colour where it has no vertex colours
    vertex_colours: np.ndarray | None = None  # (V, 3) uint8 sRGB


@dataclass
class Avatar:
    """The rig (body.Rig: bones, bind and posed world transforms) and its skinned meshes."""

    rig: object
    meshes: list
    pose_names: list  # (K,) what each of rig.world's poses is: "fitted", "a-pose", ...
    clip: list  # indices into pose_names: the animation's keys in order (it returns to the first)


def influences(weights: np.ndarray, count: int = INFLUENCES):
    """(joints (V, count) bone indices, their weights (V, count)): each row's `count` largest weights (V, N),
    as glTF stores them; unused slots point at bone 0 with weight 0. Equal weights keep the lower bone first."""
    weights = np.asarray(weights)
    if np.signbit(weights).any() or np.isnan(weights).any():  # negatives, -0.0 or NaN: sort every weight
        joints = np.argsort(-weights, axis=1, kind="stable")[:, :count]
        kept = np.take_along_axis(weights, joints, axis=1)
    else:
        # A vertex has a few non-zero weights of the N (Anny: 4 to 8 of 104): sort only those, packed into
        # the first columns of a narrow table in bone order, which gives what sorting all N would.
        rows, bones = np.nonzero(weights)
        per_row = np.bincount(rows, minlength=len(weights))
        slot = np.arange(len(rows)) - np.repeat(np.cumsum(per_row) - per_row, per_row)
        width = max(min(count, weights.shape[1]), int(per_row.max(initial=0)))
        packed = np.zeros((len(weights), width), weights.dtype)
        packed_bones = np.zeros((len(weights), width), np.intp)
        packed[rows, slot] = weights[rows, bones]
        packed_bones[rows, slot] = bones
        order = np.argsort(-packed, axis=1, kind="stable")[:, :count]
        joints = np.take_along_axis(packed_bones, order, axis=1)
        kept = np.take_along_axis(packed, order, axis=1)
    joints[kept == 0.0] = 0
    return joints, kept


def strongest(weights: np.ndarray, count: int = INFLUENCES) -> np.ndarray:
    """Skin weights (V, N) with only the `count` largest of each row kept, renormalised to sum to 1."""
    joints, kept = influences(weights, count)
    out = np.zeros(weights.shape, weights.dtype)  # calloc: no pass of its own over (V, N)
    # Added, not put: a row with fewer than `count` weights has its empty slots on bone 0 too, and putting
    # their zeros there would take bone 0's own weight away (SMPL's pelvis).
    rows = np.repeat(np.arange(len(out)), joints.shape[1])
    np.add.at(out, (rows, joints.ravel()), (kept / kept.sum(1, keepdims=True)).ravel())
    return out


def vertex_maps(rig, weights: np.ndarray, pose: int) -> np.ndarray:
    """(V, 4, 4) blended maps bind pose -> the rig's pose number `pose` for vertices with skin weights (V, N)."""
    bone_maps = rig.world[pose] @ np.linalg.inv(rig.bind_world)  # (N, 4, 4)
    return np.einsum("vn,nij->vij", weights, bone_maps)


def bind(rig, weights: np.ndarray, posed: np.ndarray) -> np.ndarray:
    """Bind-pose vertices (V, 3) that the rig's first pose skins onto `posed` (V, 3) exactly: each vertex's own
    blended map, inverted. So a mesh bound this way is in its fitted place in the fitted pose, to float
    precision, whatever the kept influences or blended weights make of the body model's own maps."""
    maps = vertex_maps(rig, weights, 0)
    return np.linalg.solve(maps[:, :3, :3], (posed - maps[:, :3, 3])[..., None])[..., 0]


def skin(rig, weights: np.ndarray, vertices: np.ndarray, pose: int) -> np.ndarray:
    """Bind-pose vertices (V, 3) skinned into the rig's pose number `pose`: linear blend skinning."""
    return apply_affine(vertex_maps(rig, weights, pose)[:, :3, :], vertices)


def outfit_skins(outfit, body, rig) -> dict:
    """{name: (posed vertices (V, 3) in the canonical frame, skin weights (V, N))} for the body (the model's
    own weights) and each garment (its nearest body vertices' weights, blended at seams:
    `skinning.surface_weights`, taken in the garment's canonical pose where it was made)."""
    shape = torch.as_tensor([outfit.shape], dtype=body.dtype)
    to_canonical = np.linalg.inv(outfit.to_scan)
    skins = {"body": (apply_transform(to_canonical, outfit.body_vertices), rig.weights)}
    with torch.no_grad():
        kinds = {g.canonical_pose for g in outfit.garments}
        canonical = {kind: body.canonical(shape, kind)[0].double().numpy() for kind in kinds}
    for garment in outfit.garments:
        weights = skinning.surface_weights(canonical[garment.canonical_pose], rig.weights,
                                           np.asarray(garment.canonical_vertices, np.float64),
                                           np.asarray(garment.canonical_faces))
        skins[garment.cls] = (apply_transform(to_canonical, garment.vertices), weights)
    return skins


def build_avatar(outfit, body, poses: dict, palette: dict, clip=()) -> Avatar:
    """The avatar of an outfit: poses {name: (1, J, 3)}, the fitted one first (the pose the file opens in);
    `clip` the names of the animation's keys in order; `palette` {class: sRGB}. Each mesh keeps INFLUENCES
    bones a vertex and is bound so that the fitted pose gives the fitted mesh."""
    shape = torch.as_tensor([outfit.shape], dtype=body.dtype)
    translation = torch.as_tensor([outfit.translation], dtype=body.dtype)
    stacked = torch.cat([torch.as_tensor(p, dtype=body.dtype).reshape(1, -1, 3) for p in poses.values()])
    rig = body.rig(shape, stacked, translation)
    colours = {"body": outfit.body_colours, **{g.cls: g.colours for g in outfit.garments}}
    faces = {"body": outfit.body_faces, **{g.cls: g.faces for g in outfit.garments}}
    meshes = []
    for name, (posed, weights) in outfit_skins(outfit, body, rig).items():
        weights = strongest(weights)
        meshes.append(SkinnedMesh(name, bind(rig, weights, posed), np.asarray(faces[name]), weights,
                                  palette["skin" if name == "body" else name], colours[name]))
    return Avatar(rig, meshes, list(poses), [list(poses).index(name) for name in clip])
