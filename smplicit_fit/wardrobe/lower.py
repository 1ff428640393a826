"""Pants and skirts on the A*-posed body (legs opened slightly, as the garment model expects).

Pants: the body's offset surface, with a thin wall along the plane that bisects the two legs below the
crotch, so that even loose legs stay two separate tubes. Skirts: the offset of the convex hull of hips
and legs, so the cloth bridges between the legs, flaring towards the hem.
"""
from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from ..body import PART_INDEX
from ..body.parts import LEG_PARTS_L, LEG_PARTS_R
from ..geometry.distance import MeshDistance
from ..geometry.marching_cubes import marching_cubes
from .body_context import BodyContext
from .fields import narrow_band_sdf, smoothstep
from .garment import Garment, finish_surface, params_dict, wrinkle_field

VOXEL = 0.01
POSE = "a_star"


@dataclass
class PantsParams:
    length: float  # 0 short shorts (upper thigh) ... 1 ankle
    waist: float  # 0 low (hips) ... 1 high (navel)
    loose: float  # 0 tight ... 1 wide legs
    flare: float  # 0 straight ... 1 widening towards the hem
    wrinkle: float
    wrinkle_seed: int


@dataclass
class SkirtParams:
    length: float  # 0 mini ... 1 ankle
    waist: float  # 0 low ... 1 high
    loose: float  # 0 tight at the hips ... 1 loose
    flare: float  # 0 pencil ... 1 strongly flared
    wrinkle: float
    wrinkle_seed: int


PANTS_TYPES = {
    "shorts": dict(length=(0.0, 0.4)), "capri": dict(length=(0.4, 0.75)), "trousers": dict(length=(0.75, 1.0))
}
SKIRT_TYPES = {
    "mini": dict(length=(0.0, 0.35), flare=(0.0, 0.6)),
    "midi": dict(length=(0.35, 0.65), flare=(0.0, 0.6)),
    "long": dict(length=(0.65, 1.0), flare=(0.0, 0.5)),
    "flared": dict(length=(0.2, 0.8), flare=(0.6, 1.0)),
}


def sample_pants(type_name, rng) -> PantsParams:
    lo, hi = PANTS_TYPES[type_name]["length"]
    return PantsParams(
        length=float(rng.uniform(lo, hi)),
        waist=float(rng.uniform(0, 1)),
        loose=float(rng.uniform(0, 1) ** 1.3),
        flare=float(rng.uniform(0, 1) ** 2),
        wrinkle=float(rng.uniform(0, 1)),
        wrinkle_seed=int(rng.integers(2**31)),
    )


def sample_skirt(type_name, rng) -> SkirtParams:
    ranges = SKIRT_TYPES[type_name]
    return SkirtParams(
        length=float(rng.uniform(*ranges["length"])),
        waist=float(rng.uniform(0, 1)),
        loose=float(rng.uniform(0, 1)),
        flare=float(rng.uniform(*ranges["flare"])),
        wrinkle=float(rng.uniform(0, 1)),
        wrinkle_seed=int(rng.integers(2**31)),
    )


def region_box(ctx: BodyContext):
    lm = ctx.landmarks(POSE)
    v = ctx.vertices[POSE]
    legs = v[np.isin(ctx.parts, LEG_PARTS_L + LEG_PARTS_R + [PART_INDEX["torso"]])]
    half_x = np.abs(legs[:, 0]).max() + 0.2
    return (
        np.array([-half_x, lm.floor_y - 0.05, legs[:, 2].min() - 0.15]),
        np.array([half_x, lm.waist_y + 0.2, legs[:, 2].max() + 0.15]),
    )


def waist_height(lm, waist: float) -> float:
    return float(lm.hip_y + 0.02 + waist * (lm.waist_y + 0.03 - lm.hip_y - 0.02))


def _leg_gap(ctx: BodyContext, like, y_max):
    """|d_left - d_right| on the grid below y_max and near the body (large elsewhere): the distances to each
    leg's vertices, equal on the plane between the legs."""
    key = ("leg-gap", tuple(np.round(like.lo, 6)), like.shape)
    if key not in ctx._grids:
        v = ctx.vertices[POSE]
        points = like.points()
        where = (points[:, 1] < y_max) & (like.values.reshape(-1) < 0.15)
        d_left = cKDTree(v[np.isin(ctx.parts, LEG_PARTS_L)]).query(points[where], workers=-1)[0]
        d_right = cKDTree(v[np.isin(ctx.parts, LEG_PARTS_R)]).query(points[where], workers=-1)[0]
        gap = np.full(len(points), 1.0, dtype=np.float32)
        gap[where] = np.abs(d_left - d_right)
        ctx._grids[key] = gap.reshape(like.shape)
    return ctx._grids[key]


def _lower_hull(ctx: BodyContext, like, y_hem):
    """Signed distance to the convex hull of hips and legs down to a little below the hem: the shape a skirt
    drapes over. Three hull depths per body (thigh, knee, ankle) so that skirts share the computation."""
    lm = ctx.landmarks(POSE)
    levels = [lm.crotch_y - 0.25, lm.knee_y - 0.12, lm.floor_y]
    y_low = max([level for level in levels if level <= y_hem - 0.08] or [levels[-1]])
    key = ("lower-hull", tuple(np.round(like.lo, 6)), like.shape, round(y_low, 3))
    if key not in ctx._grids:
        v = ctx.vertices[POSE]
        region = np.isin(ctx.parts, LEG_PARTS_L + LEG_PARTS_R + [PART_INDEX["torso"]])
        band = (v[:, 1] > y_low) & (v[:, 1] < lm.waist_y + 0.08)
        hull = trimesh.convex.convex_hull(v[region & band])
        ctx._grids[key] = narrow_band_sdf(
            MeshDistance(hull.vertices, hull.faces), like.lo, None, like.voxel, band=(-0.02, 0.21), shape=like.shape
        )
    return ctx._grids[key]


def _block(grid, y_low, y_high):
    axes = [grid.axis(k) for k in range(3)]
    sel = [np.ones(len(axes[0]), bool), (axes[1] >= y_low) & (axes[1] <= y_high), np.ones(len(axes[2]), bool)]
    x, y, z = np.meshgrid(axes[0], axes[1][sel[1]], axes[2], indexing="ij")
    origin = np.array([axes[0][0], axes[1][sel[1]][0], axes[2][0]])
    return np.ix_(*sel), x, y, z, origin


def build_pants(ctx: BodyContext, params: PantsParams, type_name: str) -> Garment:
    lm = ctx.landmarks(POSE)
    lo, hi = region_box(ctx)
    body = ctx.sdf(POSE, lo, hi, VOXEL)
    gap = _leg_gap(ctx, body, y_max=lm.crotch_y + 0.01)
    y_waist = waist_height(lm, params.waist)
    short_y, long_y = lm.crotch_y - 0.06, lm.ankle_y - 0.02
    y_hem = short_y + params.length * (long_y - short_y)
    block, x, y, z, origin = _block(body, y_hem - 0.06, y_waist + 0.05)

    ease = 0.006 + 0.045 * params.loose
    below_knee = smoothstep(lm.knee_y + 0.1, lm.ankle_y, y)
    offset = ease + 0.05 * params.flare * below_knee
    points = np.stack([x, y, z], -1).reshape(-1, 3)
    offset = offset + wrinkle_field(points, 0.005 * params.wrinkle, params.wrinkle_seed).reshape(offset.shape)
    field = body.values[block] - np.maximum(offset, 0.005)
    # The wall between the legs starts just below the crotch, so the seat stays one piece.
    wall_strength = smoothstep(lm.crotch_y + 0.005, lm.crotch_y - 0.03, y)
    wall = 0.006 - gap[block]
    field = np.maximum(field, wall_strength * wall - (1 - wall_strength))

    vertices, faces = marching_cubes(field, origin, body.voxel)
    keep = np.minimum(y_waist - vertices[:, 1], vertices[:, 1] - y_hem)
    vertices, faces = finish_surface(vertices, faces, keep)
    return Garment("pants", type_name, params_dict(params), vertices, faces, pose=POSE)


def build_skirt(ctx: BodyContext, params: SkirtParams, type_name: str) -> Garment:
    lm = ctx.landmarks(POSE)
    lo, hi = region_box(ctx)
    body = ctx.sdf(POSE, lo, hi, VOXEL)
    y_waist = waist_height(lm, params.waist)
    mini_y, long_y = lm.crotch_y - 0.1, lm.ankle_y + 0.05
    y_hem = mini_y + params.length * (long_y - mini_y)
    hull = _lower_hull(ctx, body, y_hem)
    block, x, y, z, origin = _block(body, y_hem - 0.06, y_waist + 0.05)

    drop = np.clip((y_waist - y) / max(y_waist - y_hem, 0.05), 0, 1)
    ease = 0.006 + 0.03 * params.loose * smoothstep(0.0, 0.4, drop) + 0.16 * params.flare * drop**1.5
    points = np.stack([x, y, z], -1).reshape(-1, 3)
    ease = ease + drop * wrinkle_field(points, 0.008 * params.wrinkle, params.wrinkle_seed).reshape(ease.shape)
    # Below the hips the skirt follows the hull (it bridges the legs); at the waist it hugs the body.
    to_hull = smoothstep(lm.hip_y + 0.04, lm.hip_y - 0.06, y)
    d_body = body.values[block]
    draped = d_body + to_hull * (np.minimum(d_body, hull.values[block]) - d_body)
    field = draped - np.maximum(ease, 0.005)

    vertices, faces = marching_cubes(field, origin, body.voxel)
    keep = np.minimum(y_waist - vertices[:, 1], vertices[:, 1] - y_hem)
    vertices, faces = finish_surface(vertices, faces, keep)
    return Garment("skirt", type_name, params_dict(params), vertices, faces, pose=POSE)
