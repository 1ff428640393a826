"""Meshes from unsigned distance fields: coarse-to-fine evaluation, marching cubes at t_d, light smoothing.

Only cells that can hold the iso-surface are refined: every point of a cell of size v lies within
v * sqrt(3) / 2 of one of its corners, so where the smallest corner value exceeds t_d + L v sqrt(3) / 2
the field cannot reach t_d inside (distance fields change at most 1 per metre, L = 1; the learned one is
given some slack). Each child of a kept cell is tested the same way against its parent's eight corners before
its own are evaluated. So a 256^3-effective grid costs a few hundred thousand evaluations. They go to the network
in chunks of 8192 points, whose activations stay in cache (pants at 256^3: 1.3 s against 2.1 s in chunks of
131072 on an earlier 2-core machine; 4.2 s against 4.7 s, medians of 3, on a 2-core 2.0 GHz Xeon).
Marching cubes of an unsigned field at t_d > 0 gives a thin closed shell around the garment (paper Sec. 3.4).
"""
from dataclasses import dataclass

import numpy as np
import trimesh
from skimage import measure

CORNERS = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
# Farthest distance, in child-cell sizes, from parent corner c to child o of a cell halved along each axis:
# one along an axis where they agree, two where they differ.
CHILD_REACH = np.sqrt((((CORNERS[:, None, :] != CORNERS[None, :, :]) + 1) ** 2).sum(-1))
# The children's test with slope 1.5 leaves 0.76 of the evaluations, and every prototype of upper, pants,
# skirt and hair came out as without it at 192^3 and 256^3 (the same faces, vertices within 1e-7 m). With
# 1.2, the cells' own slope, it leaves 0.62 but the learned field is steeper than that in places: the tank's
# 256^3 shell lost corners of cells it crosses, and 33 of its vertices moved by up to 2 mm.
CHILD_LIPSCHITZ = 1.5


@dataclass
class ExtractedMesh:
    vertices: np.ndarray  # (V, 3)
    faces: np.ndarray  # (F, 3)
    evaluations: int  # field evaluations used
    voxel: float  # finest cell size, metres
    components: int  # connected pieces before dropping small ones


def _evaluate(field, points, chunk):
    out = np.empty(len(points), dtype=np.float32)
    for start in range(0, len(points), chunk):
        out[start : start + chunk] = field(points[start : start + chunk])
    return out


def search_levels(resolution: int, coarsest: int = 12):
    """(coarse cells, halvings) with coarse * 2**halvings as close to `resolution` as the grid allows and the
    coarse grid at least `coarsest` cells wide: 256 -> (16, 4), 192 -> (12, 4), 160 -> (20, 3), 96 -> (12, 3)."""
    levels = max(0, int(np.floor(np.log2(resolution / coarsest))))
    return max(1, int(round(resolution / 2**levels))), levels


def _near_flagged(cells: np.ndarray, flagged: np.ndarray, reach: int = 2) -> np.ndarray:
    """(M,) bool: which cells (M, 3) lie within `reach` cells of a flagged one (along each axis)."""
    size = cells.max(0) + 2 * reach + 1
    offsets = np.stack(np.meshgrid(*[np.arange(-reach, reach + 1)] * 3, indexing="ij"), -1).reshape(-1, 3)
    near = (cells[flagged][:, None, :] + reach + offsets[None]).reshape(-1, 3)
    return np.isin(np.ravel_multi_index((cells + reach).T, size), np.ravel_multi_index(near.T, size))


def extract_mesh(field, lo, hi, threshold, resolution=256, lipschitz=1.2, chunk=8192,
                 smooth_iterations=3, keep_fraction=0.1, clip=None, child_lipschitz=None) -> ExtractedMesh:
    """Iso-surface at `threshold` of `field` (points (N, 3) float32 numpy -> distances (N,)) in box [lo, hi].

    `resolution` cells span the box's longest side (cubic cells); the search starts on a grid of 12-23
    cells (`search_levels`). Components smaller than `keep_fraction` of the largest are dropped.

    clip: the value the field saturates at (a garment's d_max). A saturated corner only says "at least clip",
    so where clip < threshold + reach no cell could be dropped and a field clipped at 1 cm (shoes) would be
    evaluated on the whole fine grid (933k evaluations at 128^3 against 59k for an upper garment). There a
    cell is kept only when a cell within two of it has a corner below 0.9 clip: a surface reaches a cell
    through neighbours that it passes near corners of. Two, not one: the learned shoe field rises twice as
    fast as a distance near its surface, and with one neighbour a few cells of a 192^3 shoe were lost.

    child_lipschitz: also test each child of a kept cell before evaluating its corners. A child holds one
    of its parent's corners and lies one or two child cells from each of the others along each axis, so the
    parent's eight values bound it more tightly than they bound the parent (None: children are not tested).
    See `CHILD_LIPSCHITZ`.
    """
    lo = np.asarray(lo, np.float64)
    hi = np.asarray(hi, np.float64)
    coarse, levels = search_levels(resolution)
    voxel = float((hi - lo).max() / (coarse * 2**levels))
    final_shape = np.ceil((hi - lo) / voxel).astype(int)  # cells per axis at the finest level
    # Coarsest level: every cell.
    step = 2**levels
    cells = np.stack(np.meshgrid(*[np.arange(int(np.ceil(final_shape[k] / step))) for k in range(3)], indexing="ij"), -1).reshape(-1, 3)
    known_keys = np.empty(0, np.int64)  # sorted linear indices of evaluated finest-grid corners
    known_values = np.empty(0, np.float32)
    evaluations = 0
    for level in range(levels + 1):
        step = 2 ** (levels - level)  # finest-grid units per cell at this level
        corners = (cells[:, None, :] + CORNERS[None]) * step  # (M, 8, 3) finest-grid coordinates
        key = np.ravel_multi_index(corners.reshape(-1, 3).T, final_shape + 1, mode="clip")
        unique, inverse = np.unique(key, return_inverse=True)
        pos = np.minimum(np.searchsorted(known_keys, unique), max(len(known_keys) - 1, 0))
        found = (known_keys[pos] == unique) if len(known_keys) else np.zeros(len(unique), bool)
        if not found.all():
            new_keys = unique[~found]
            coords = np.stack(np.unravel_index(new_keys, final_shape + 1), -1)
            new_values = _evaluate(field, (lo + coords * voxel).astype(np.float32), chunk)
            evaluations += len(new_keys)
            known_keys = np.concatenate([known_keys, new_keys])
            known_values = np.concatenate([known_values, new_values])
            order = np.argsort(known_keys, kind="stable")
            known_keys, known_values = known_keys[order], known_values[order]
        corner_values = known_values[np.searchsorted(known_keys, unique)][inverse].reshape(-1, 8)
        reach = lipschitz * step * voxel * np.sqrt(3) / 2
        smallest = corner_values.min(1)
        active = smallest < threshold + reach
        if clip is not None and clip < threshold + reach and len(cells):
            active &= _near_flagged(cells, smallest < 0.9 * clip)
        cells = cells[active]
        if level < levels:
            children = cells[:, None, :] * 2 + CORNERS[None]  # (M, 8, 3); child o holds parent corner o
            if child_lipschitz is not None:
                # A child can reach t_d only if every parent corner c allows it: f >= f(c) - L |c - q| over
                # the child, whose farthest point from c is CHILD_REACH[o, c] child cells away.
                reach_children = child_lipschitz * (step // 2) * voxel * CHILD_REACH[None]
                children = children[(corner_values[active][:, None, :] - reach_children).max(-1) < threshold]
            cells = children.reshape(-1, 3)
            cells = cells[np.all(cells < final_shape, axis=1)]
    if len(cells) == 0:
        return ExtractedMesh(np.zeros((0, 3)), np.zeros((0, 3), np.int64), evaluations, voxel, 0)
    # Dense volume over the active cells' bounding box; unknown samples are far from the surface.
    cmin = cells.min(0)
    cmax = cells.max(0) + 2
    volume = np.full(tuple(cmax - cmin), threshold + 1.0, dtype=np.float32)
    vals = known_values
    coords = np.stack(np.unravel_index(known_keys, final_shape + 1), -1)
    inside = np.all((coords >= cmin) & (coords < cmax), axis=1)
    c = coords[inside] - cmin
    volume[c[:, 0], c[:, 1], c[:, 2]] = vals[inside]
    if not (volume.min() < threshold):
        return ExtractedMesh(np.zeros((0, 3)), np.zeros((0, 3), np.int64), evaluations, voxel, 0)
    verts, faces, _, _ = measure.marching_cubes(volume, level=threshold, spacing=(voxel,) * 3, allow_degenerate=False)
    verts = verts + lo + cmin * voxel
    mesh = trimesh.Trimesh(verts, faces, process=False)
    pieces = mesh.split(only_watertight=False)
    sizes = np.array([len(p.faces) for p in pieces])
    kept = [p for p, s in zip(pieces, sizes) if s >= keep_fraction * sizes.max()]
    mesh = trimesh.util.concatenate(kept) if len(kept) > 1 else kept[0]
    if smooth_iterations:
        trimesh.smoothing.filter_taubin(mesh, iterations=smooth_iterations)
    return ExtractedMesh(np.asarray(mesh.vertices), np.asarray(mesh.faces), evaluations, voxel, len(pieces))


def dense_extract(field, lo, hi, threshold, resolution=256, chunk=8192):
    """The same iso-surface from the full dense grid: the baseline extraction is measured against."""
    lo = np.asarray(lo, np.float64)
    hi = np.asarray(hi, np.float64)
    voxel = float((hi - lo).max() / resolution)
    shape = np.ceil((hi - lo) / voxel).astype(int) + 1
    axes = [lo[k] + voxel * np.arange(shape[k]) for k in range(3)]
    points = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3).astype(np.float32)
    volume = _evaluate(field, points, chunk).reshape(tuple(shape))
    verts, faces, _, _ = measure.marching_cubes(volume, level=threshold, spacing=(voxel,) * 3)
    return ExtractedMesh(verts + lo, faces, len(points), voxel, 0)
