"""Upper-body garments on the T-posed body: tank, T-shirt, long sleeves, hoodie, open jacket.

The surface is a level set of the body's signed distance, blended towards the distance to the convex
hull of the trunk as the garment loosens (loose cloth bridges the body's hollows and hangs), offset by
the garment's ease plus low-frequency wrinkles. Openings are cut along smooth fields: neckline, hem,
sleeve ends or armholes, the front opening of a jacket and the face opening of a hood.
"""
from dataclasses import dataclass

import numpy as np

from ..body import PART_INDEX
from ..geometry.distance import MeshDistance
from ..geometry.marching_cubes import marching_cubes
from .body_context import ARM_PARTS, BodyContext
from .fields import narrow_band_sdf, smooth_max, smoothstep
from .garment import Garment, finish_surface, params_dict, wrinkle_field

VOXEL = 0.01


@dataclass
class UpperParams:
    sleeve: float  # 0 sleeveless ... 1 to the wrist (fraction of shoulder -> wrist)
    hem: float  # 0 crop (above the navel) ... 0.5 hip ... 1 mid-thigh
    neck_depth: float  # 0 crew ... 1 deep front neckline
    neck_width: float  # 0 close to the neck ... 1 wide
    loose: float  # 0 tight ... 1 loose
    armhole: float  # sleeveless only: 0 shallow ... 1 deep armholes
    hood: float  # 0 or 1
    open_front: float  # 0 closed; > 0 an open front, its width (0..1)
    wrinkle: float  # 0 smooth ... 1 strong low-frequency folds
    wrinkle_seed: int


TYPE_RANGES = {
    "tank": dict(sleeve=(0, 0), hem=(0.0, 0.7), neck_depth=(0.3, 1), neck_width=(0.4, 1), loose=(0, 0.6),
                 armhole=(0.2, 1)),
    "tshirt": dict(sleeve=(0.12, 0.45), hem=(0.0, 0.75), neck_depth=(0, 0.5), neck_width=(0, 0.5), loose=(0, 0.85)),
    "longsleeve": dict(sleeve=(0.8, 1), hem=(0.3, 0.8), neck_depth=(0, 0.4), neck_width=(0, 0.4), loose=(0, 0.6)),
    "hoodie": dict(sleeve=(0.85, 1), hem=(0.45, 0.85), neck_depth=(0, 0.2), neck_width=(0, 0.3), loose=(0.4, 1),
                   hood=(1, 1)),
    "jacket": dict(sleeve=(0.8, 1), hem=(0.45, 0.95), neck_depth=(0.2, 0.6), neck_width=(0.2, 0.6), loose=(0.35, 0.9),
                   open_front=(0.3, 1)),
}


def sample_params(type_name: str, rng: np.random.Generator) -> UpperParams:
    ranges = TYPE_RANGES[type_name]
    draw = lambda key: float(rng.uniform(*ranges[key])) if key in ranges else 0.0  # noqa: E731
    return UpperParams(
        sleeve=draw("sleeve"),
        hem=draw("hem"),
        neck_depth=draw("neck_depth"),
        neck_width=draw("neck_width"),
        loose=draw("loose"),
        armhole=draw("armhole"),
        hood=draw("hood"),
        open_front=draw("open_front"),
        wrinkle=float(rng.uniform(0, 1)),
        wrinkle_seed=int(rng.integers(2**31)),
    )


def region_box(ctx: BodyContext):
    """The fixed grid box of all upper garments on this body (shared, so its distance grid is reused)."""
    lm = ctx.landmarks("t_pose")
    v = ctx.vertices["t_pose"]
    return (
        np.array([-(lm.wrist_x + 0.14), lm.crotch_y - 0.32, v[:, 2].min() - 0.12]),
        np.array([lm.wrist_x + 0.14, lm.head_top_y + 0.1, v[:, 2].max() + 0.12]),
    )


def hull_distance(ctx: BodyContext, like):
    """Signed distance, on the lattice of grid `like`, to the convex hull of the trunk and upper thighs (what
    loose cloth drapes over)."""
    key = ("upper-hull", tuple(np.round(like.lo, 6)), like.shape)
    if key not in ctx._grids:
        import trimesh

        lm = ctx.landmarks("t_pose")
        v = ctx.vertices["t_pose"]
        trunk = np.isin(ctx.parts, [PART_INDEX[p] for p in ("torso", "upperleg_l", "upperleg_r")])
        band = (v[:, 1] > lm.crotch_y - 0.3) & (v[:, 1] < lm.shoulder_y - 0.01)
        hull = trimesh.convex.convex_hull(v[trunk & band])
        ctx._grids[key] = narrow_band_sdf(
            MeshDistance(hull.vertices, hull.faces), like.lo, None, like.voxel, band=(-0.02, 0.08), shape=like.shape
        )
    return ctx._grids[key]


def hem_height(lm, hem: float) -> float:
    crop, hip, thigh = lm.waist_y + 0.05, lm.hip_y - 0.03, lm.crotch_y - 0.17
    return float(np.interp(hem, [0.0, 0.5, 1.0], [crop, hip, thigh]))


def build(ctx: BodyContext, params: UpperParams, type_name: str) -> Garment:
    lm = ctx.landmarks("t_pose")
    lo, hi = region_box(ctx)
    body = ctx.sdf("t_pose", lo, hi, VOXEL)
    hull = hull_distance(ctx, body)
    is_sleeveless = params.sleeve <= 0
    hooded = params.hood > 0.5

    ease = 0.007 + 0.05 * params.loose
    sleeve_ease = 0.006 + 0.035 * params.loose
    y_hem = hem_height(lm, params.hem)
    x_sleeve = lm.shoulder_x + max(params.sleeve, 0.12) * (lm.wrist_x - lm.shoulder_x) + 0.01 * (params.sleeve >= 1)
    x_outer = (lm.shoulder_x + 0.12) if is_sleeveless else x_sleeve + 0.06
    y_top = lm.head_top_y + 0.08 if hooded else lm.neck_y + 0.1

    # Only the part of the shared grid the garment can reach is meshed.
    axes = [body.axis(k) for k in range(3)]
    sel = [
        (axes[0] >= -x_outer) & (axes[0] <= x_outer),
        (axes[1] >= y_hem - 0.05) & (axes[1] <= y_top),
        np.ones(len(axes[2]), bool),
    ]
    block = np.ix_(*sel)
    x, y, z = np.meshgrid(axes[0][sel[0]], axes[1][sel[1]], axes[2][sel[2]], indexing="ij")
    d_body = body.values[block]
    d_hull = hull.values[block]

    # Looser garments follow the hull; below the hips every garment bridges the legs.
    blend = np.maximum(0.9 * params.loose**0.7, smoothstep(lm.hip_y, lm.crotch_y - 0.04, y))
    blend = blend * (1 - smoothstep(lm.shoulder_x - 0.03, lm.shoulder_x + 0.05, np.abs(x)))
    draped = d_body + blend * (np.minimum(d_body, d_hull) - d_body)

    arm_weight = smoothstep(lm.shoulder_x - 0.02, lm.shoulder_x + 0.08, np.abs(x))
    offset = ease + arm_weight * (sleeve_ease - ease)
    near_head = smoothstep(lm.shoulder_y + 0.02, lm.neck_y, y) * (np.abs(x) < lm.shoulder_x)
    if hooded:
        offset = offset + near_head * (0.035 + 0.02 * params.loose - offset)
    else:
        offset = offset + near_head * (np.minimum(offset, 0.025) - offset)
    points = np.stack([x, y, z], -1).reshape(-1, 3)
    offset = offset + wrinkle_field(points, 0.006 * params.wrinkle, params.wrinkle_seed).reshape(offset.shape)
    field = draped - np.maximum(offset, 0.005)

    voxel = body.voxel
    origin = np.array([axes[0][sel[0]][0], axes[1][sel[1]][0], axes[2][0]])
    vertices, faces = marching_cubes(field, origin, voxel)
    keep = _openings(ctx, vertices, params, lm, y_hem, x_sleeve, ease, is_sleeveless, hooded)
    vertices, faces = finish_surface(vertices, faces, keep)
    return Garment("upper", type_name, params_dict(params), vertices, faces, pose="t_pose")


def _openings(ctx, v, params, lm, y_hem, x_sleeve, ease, is_sleeveless, hooded):
    """Per-vertex field, positive where the garment keeps cloth: the intersection of every opening's rule."""
    x, y, z = v[:, 0], v[:, 1], v[:, 2]
    keeps = [y - y_hem]
    if is_sleeveless:
        x_hole = lm.shoulder_x - 0.01 - 0.035 * params.armhole
        y_hole = lm.shoulder_y - 0.08 - 0.08 * params.armhole - ease
        keeps.append(smooth_max(x_hole - np.abs(x), y_hole - y, 0.03))
    else:
        on_arm = np.isin(ctx.nearest_part(v, "t_pose"), ARM_PARTS)
        keeps.append(np.where(on_arm, x_sleeve - np.abs(x), 1.0))
    if hooded:
        face_y = lm.head_y + 0.03
        ellipse = np.sqrt((x / 0.085) ** 2 + ((y - face_y) / 0.12) ** 2)
        keeps.append(np.maximum((ellipse - 1) * 0.085, (lm.head_z + 0.015) - z))
    else:
        half_x = lm.neck_half_x + 0.01 + 0.05 * params.neck_width + min(ease, 0.025)
        if is_sleeveless:  # straps at least 3.5 cm wide
            half_x = min(half_x, lm.shoulder_x - 0.01 - 0.035 * params.armhole - 0.035)
        half_z = lm.neck_half_z + 0.015 + 0.03 * params.neck_width + min(ease, 0.025)
        ellipse = np.sqrt((x / half_x) ** 2 + ((z - lm.neck_z) / half_z) ** 2)
        back_y = lm.neck_y - 0.01
        front_y = lm.collar_y - 0.015 - 0.16 * params.neck_depth
        y_neckline = back_y + (front_y - back_y) * smoothstep(lm.neck_z - half_z, lm.neck_z + half_z, z)
        keeps.append(np.maximum((ellipse - 1) * min(half_x, half_z), y_neckline - y))
        # Whatever of the neck tube the ellipse misses ends as a short collar, never climbing to the chin.
        keeps.append(np.maximum(np.abs(x) - (lm.shoulder_x - 0.02), lm.neck_y + 0.03 - y))
    if params.open_front > 0:
        half_gap = 0.01 + 0.04 * params.open_front
        middle_z = 0.5 * (lm.front_z + lm.back_z)
        keeps.append(np.maximum(np.abs(x) - half_gap, middle_z - z))
    return np.min(np.stack(keeps), axis=0)
