"""A fitted outfit in another pose: the body posed by its model, every garment moved by the rig that avatar.glb
carries (`avatar.rigging`), bound in the fitted pose, so that posing to the fitted pose gives the outfit back
and a viewer animating avatar.glb shows the same meshes as a re-posed outfit folder."""
import dataclasses
import os

import numpy as np
import torch

from ..avatar import rigging
from ..body import load_body_model
from ..body.poses import load_pose
from ..errors import InputError
from ..geometry.distance import MeshDistance
from ..geometry.transforms import apply_transform
from .history import with_step

GAP = 0.002  # metres: how far above the skin a garment vertex pushed out of the body comes to rest


def repose(outfit, pose, body=None, push: bool = True):
    """The outfit in `pose`: a pose name or pose file (`body.poses.load_pose`) or a (1, J, 3) tensor (radians,
    canonical frame, relative to the T-pose). Meshes stay in the scan's frame; canonical meshes, codes and
    metrics and the scan's labels are kept (they describe the fit). push: garment vertices the pose put inside
    the body brought out (`push_outside`); False gives the skinning alone (the benchmark measures both)."""
    body = load_body_model(outfit.body_model) if body is None else body
    shape = torch.as_tensor([outfit.shape], dtype=body.dtype)
    if isinstance(pose, (str, os.PathLike)):
        spec, new_pose = os.fspath(pose), load_pose(os.fspath(pose), body, shape)
    else:
        spec, new_pose = "tensor", torch.as_tensor(pose, dtype=body.dtype).reshape(1, -1, 3)
    if not torch.isfinite(new_pose).all():
        raise InputError("the pose has values that are not finite numbers")
    if new_pose.shape[1] != len(outfit.pose):
        raise InputError(f"the pose has {new_pose.shape[1]} joints; this body has {len(outfit.pose)}")
    fitted = torch.as_tensor([outfit.pose], dtype=body.dtype)
    translation = torch.as_tensor([outfit.translation], dtype=body.dtype)
    rig = body.rig(shape, torch.cat([fitted, new_pose]), translation)
    skins = rigging.outfit_skins(outfit, body, rig)
    posed = {name: rigging.skin(rig, weights, rigging.bind(rig, weights, vertices), 1)
             for name, (vertices, weights) in skins.items() if name != "body"}
    # The body by the model itself: its own skinning, and the pose-dependent offsets (SMPL's correctives) a
    # skin lacks; the garments' skins are the body's weights, so they move with it.
    with torch.no_grad():
        posed["body"] = body.forward(shape, new_pose, translation).vertices[0].double().numpy()
    fitted_inside = MeshDistance(skins["body"][0], outfit.body_faces)
    already = {g.cls: fitted_inside.inside(skins[g.cls][0]) for g in outfit.garments}
    pushed = push_outside({g.cls: posed[g.cls] for g in outfit.garments}, posed["body"], outfit.body_faces,
                          already if push else {g.cls: np.ones(len(posed[g.cls]), bool) for g in outfit.garments})
    garments = [dataclasses.replace(g, vertices=apply_transform(outfit.to_scan, posed[g.cls] + pushed[g.cls]))
                for g in outfit.garments]
    moved = {cls: round(float(np.mean(np.any(move != 0, axis=1))), 4) for cls, move in pushed.items()}
    info = with_step(outfit, {"repose": spec, "pose": new_pose[0].tolist(), "pushed_out_share": moved})
    return dataclasses.replace(outfit, pose=new_pose[0].tolist(),
                               body_vertices=apply_transform(outfit.to_scan, posed["body"]), garments=garments,
                               info=info)


def push_outside(garments: dict, body_vertices: np.ndarray, body_faces: np.ndarray, already: dict,
                 gap: float = GAP) -> dict:
    """{class: (V, 3) displacement} that brings each garment vertex the pose put inside the body (canonical
    frame, metres) out to `gap` above the body's surface, along the normal of the nearest face; those inside
    as fitted (already: {class: (V,) bool}) stay as the fit left them. Skinning
    moves cloth and skin alike and knows nothing of their thickness, so a sleeve at the side of a lowered arm,
    or the cloth in the crease of a bent hip, passes into the body where the cloth would rest on it."""
    distance = MeshDistance(body_vertices, body_faces)
    moves = {}
    for cls, vertices in garments.items():
        move = np.zeros_like(vertices)
        inside = distance.inside(vertices) & ~already[cls]
        if inside.any():
            surface, normals = distance.closest(vertices[inside])
            move[inside] = surface + gap * normals - vertices[inside]
        moves[cls] = move
    return moves


def inside_share(outfit, depth: float = 0.003) -> dict:
    """{class: share of its vertices more than `depth` (metres, canonical units) inside the body}: how much of
    each garment a pose pushed into the body."""
    to_canonical = np.linalg.inv(outfit.to_scan)
    distance = MeshDistance(apply_transform(to_canonical, outfit.body_vertices), outfit.body_faces)
    return {g.cls: float(np.mean(distance.signed(apply_transform(to_canonical, g.vertices)) < -depth))
            for g in outfit.garments}
