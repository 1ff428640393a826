"""The avatar's files in an outfit folder: avatar.glb (rigged), viewer.html (opens offline with a double-click)
and turntable.gif (the dressed avatar turning once)."""
import os

import torch

from .. import render
from ..body import load_body_model
from ..body.poses import load_pose
from . import gltf, rigging, turntable, viewer

# The animation clip's keys, in order (it loops back to the first): from the fitted pose, so that a viewer
# that opens on the clip's first frame (Blender does) shows the fit, to the A-pose people are scanned in,
# back, and a step.
CLIP = ("fitted", "a-pose", "fitted", "walk")
TURNTABLE_VIEWS = 12
TURNTABLE_HEIGHT = 320


def outfit_avatar(outfit, body=None) -> rigging.Avatar:
    """The outfit as a rigged avatar in its fitted pose, with the CLIP poses for its animation."""
    body = load_body_model(outfit.body_model) if body is None else body
    shape = torch.as_tensor([outfit.shape], dtype=body.dtype)
    poses = {"fitted": torch.as_tensor([outfit.pose], dtype=body.dtype)}
    poses.update({name: load_pose(name, body, shape) for name in dict.fromkeys(CLIP) if name != "fitted"})
    return rigging.build_avatar(outfit, body, poses, render.PALETTE, clip=CLIP)


def write_avatar_files(outfit, folder: str, title: str, body=None, fit=None) -> None:
    """avatar.glb, viewer.html and turntable.gif of an outfit into `folder`. fit: `outfit.fit_drawables()` as a
    `render.Scene`, where the caller has one to draw again (`Outfit.save` draws the preview from it too)."""
    avatar = outfit_avatar(outfit, body)
    data = gltf.avatar_glb(avatar)
    with open(os.path.join(folder, "avatar.glb"), "wb") as handle:
        handle.write(data)
    viewer.write_viewer(os.path.join(folder, "viewer.html"), data, title)
    # The avatar in its fitted pose is the fitted meshes (`rigging.bind`, to float precision): drawn from those,
    # without skinning every vertex again.
    turntable.save_turntable(os.path.join(folder, "turntable.gif"), outfit.fit_drawables() if fit is None else fit,
                             views=TURNTABLE_VIEWS, height=TURNTABLE_HEIGHT)
