"""Shoes and hair on the T-posed body.

A shoe is the foot's offset surface with a flat sole of some thickness, opened at the collar (low shoe
to ankle boot); only the left one is made, the right is its mirror. Hair is the head's offset surface
(volume) above a hairline, optionally falling behind the neck and shoulders (length).
"""
from dataclasses import dataclass

import numpy as np
import trimesh

from ..body import PART_INDEX
from ..geometry.distance import MeshDistance
from ..geometry.marching_cubes import marching_cubes
from .body_context import BodyContext
from .fields import smooth_max, smoothstep
from .garment import Garment, finish_surface, params_dict, wrinkle_field

POSE = "t_pose"
SHOE_VOXEL = 0.005
HAIR_VOXEL = 0.008


@dataclass
class ShoeParams:
    height: float  # 0 low shoe ... 1 ankle boot
    sole: float  # 0 thin ... 1 thick sole
    loose: float  # 0 snug ... 1 roomy (toe box)
    throat: float  # 0 closed top (boot) ... 1 open instep (low shoe, sneaker)


@dataclass
class HairParams:
    length: float  # 0 short cap ... 1 long, falling behind neck and shoulders
    volume: float  # 0 flat ... 1 voluminous
    hairline: float  # 0 low forehead ... 1 high forehead
    wave: float  # 0 straight ... 1 wavy
    wave_seed: int
    lift: float = 0.0  # 0 lying on the skin ... 1 lying over a loose garment (the falling part)


SHOE_TYPES = {
    "sneaker": dict(height=(0.0, 0.35), throat=(0.5, 1.0)),
    "boot": dict(height=(0.65, 1.0), throat=(0.0, 0.3)),
}
HAIR_TYPES = {"short": dict(length=(0.0, 0.3)), "long": dict(length=(0.6, 1.0))}


def sample_shoe(type_name, rng) -> ShoeParams:
    r = SHOE_TYPES[type_name]
    return ShoeParams(
        height=float(rng.uniform(*r["height"])),
        sole=float(rng.uniform(0, 1)),
        loose=float(rng.uniform(0, 1)),
        throat=float(rng.uniform(*r["throat"])),
    )


def sample_hair(type_name, rng) -> HairParams:
    return HairParams(
        length=float(rng.uniform(*HAIR_TYPES[type_name]["length"])),
        volume=float(rng.uniform(0, 1)),
        hairline=float(rng.uniform(0, 1)),
        wave=float(rng.uniform(0, 1)),
        wave_seed=int(rng.integers(2**31)),
        lift=float(rng.uniform(0, 1)),
    )


def shoe_box(ctx: BodyContext):
    v = ctx.vertices[POSE]
    foot = v[ctx.parts == PART_INDEX["foot_l"]]
    lm = ctx.landmarks(POSE)
    return (
        np.array([foot[:, 0].min() - 0.05, lm.floor_y - 0.04, foot[:, 2].min() - 0.05]),
        np.array([foot[:, 0].max() + 0.05, lm.ankle_y + 0.2, foot[:, 2].max() + 0.05]),
    )


def build_shoe(ctx: BodyContext, params: ShoeParams, type_name: str) -> Garment:
    lm = ctx.landmarks(POSE)
    lo, hi = shoe_box(ctx)
    grid = ctx.sdf(POSE, lo, hi, SHOE_VOXEL)
    x, y, z = np.meshgrid(*[grid.axis(k) for k in range(3)], indexing="ij")
    sole = 0.006 + 0.02 * params.sole
    side = 0.004 + 0.008 * params.loose
    # A smooth toe box: the foot's distance blended towards its convex hull's, below the ankle.
    foot_points = ctx.vertices[POSE][ctx.parts == PART_INDEX["foot_l"]]
    hull = trimesh.convex.convex_hull(foot_points)
    hull_values = MeshDistance(hull.vertices, hull.faces).signed(grid.points()).reshape(grid.shape)
    toe_box = 0.85 * smoothstep(lm.ankle_y, lm.ankle_y - 0.03, y)
    values = grid.values + toe_box * (np.minimum(grid.values, hull_values) - grid.values)
    # The foot swept down by the sole thickness, then offset: a flat, thick sole without a bulge.
    swept = values.copy()
    for k in range(1, int(round(sole / grid.voxel)) + 1):
        swept[:, :-k, :] = np.minimum(swept[:, :-k, :], values[:, k:, :])
    field = np.maximum(swept - side, (lm.floor_y - sole) - y)
    vertices, faces = marching_cubes(field, grid.lo, grid.voxel)
    foot = ctx.vertices[POSE][ctx.parts == PART_INDEX["foot_l"]]
    heel_z, toe_z = foot[:, 2].min(), foot[:, 2].max()
    low, boot = lm.floor_y + 0.055, lm.ankle_y + 0.12
    collar = low + params.height * (boot - low)
    along = (vertices[:, 2] - heel_z) / (toe_z - heel_z)
    # The throat: the opening dips towards the toes over the instep.
    instep = lm.floor_y + 0.05
    collar_line = collar - params.throat * smoothstep(0.3, 0.62, along) * max(collar - instep, 0.0)
    keep = (smooth_max(collar_line - vertices[:, 1], along - 0.72, 0.02) if params.throat > 0
            else collar_line - vertices[:, 1])
    vertices, faces = finish_surface(vertices, faces, keep, smooth_iterations=3)
    return Garment("shoes", type_name, params_dict(params), vertices, faces, pose=POSE)


def hair_box(ctx: BodyContext):
    lm = ctx.landmarks(POSE)
    head = ctx.vertices[POSE][ctx.parts == PART_INDEX["head"]]
    return (
        np.array([-0.24, lm.shoulder_y - 0.3, lm.back_z - 0.2]),
        np.array([0.24, lm.head_top_y + 0.08, head[:, 2].max() + 0.06]),
    )


def build_hair(ctx: BodyContext, params: HairParams, type_name: str) -> Garment:
    lm = ctx.landmarks(POSE)
    lo, hi = hair_box(ctx)
    grid = ctx.sdf(POSE, lo, hi, HAIR_VOXEL)
    x, y, z = np.meshgrid(*[grid.axis(k) for k in range(3)], indexing="ij")
    head = ctx.vertices[POSE][ctx.parts == PART_INDEX["head"]]
    head_mid_z = 0.5 * (head[:, 2].min() + head[:, 2].max())
    nape_y = lm.head_y - 0.02
    end_y = nape_y - params.length * (nape_y - (lm.shoulder_y - 0.25))

    volume = 0.008 + 0.035 * params.volume
    fall = 0.006 + 0.015 * params.volume + 0.06 * params.lift
    offset = fall + (volume - fall) * smoothstep(nape_y - 0.04, nape_y + 0.04, y)
    points = np.stack([x, y, z], -1).reshape(-1, 3)
    offset = offset + wrinkle_field(points, 0.005 * params.wave, params.wave_seed, (0.04, 0.1)).reshape(offset.shape)
    field = grid.values - np.maximum(offset, 0.004)

    vertices, faces = marching_cubes(field, grid.lo, grid.voxel)
    vx, vy, vz = vertices[:, 0], vertices[:, 1], vertices[:, 2]
    hairline_y = lm.head_y + 0.07 + 0.06 * params.hairline
    keeps = [
        np.maximum(vy - hairline_y, head_mid_z - 0.01 - vz),  # the face stays free below the hairline
        np.maximum(vy - nape_y, head_mid_z - 0.03 - vz),  # below the nape, hair only falls behind
        vy - end_y - 0.06 * params.length * (vx / 0.15) ** 2,  # the ends curve up at the sides
        # width of the fall
        0.1 + 0.07 * params.volume - np.abs(vx) + 0.2 * smoothstep(nape_y - 0.02, nape_y + 0.03, vy),
    ]
    keep = np.min(np.stack(keeps), axis=0)
    vertices, faces = finish_surface(vertices, faces, keep, smooth_iterations=3)
    return Garment("hair", type_name, params_dict(params), vertices, faces, pose=POSE)
