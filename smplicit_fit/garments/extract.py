"""Meshes from unsigned distance fields: coarse-to-fine evaluation, marching cubes at t_d, light smoothing.

The coarse levels only find where the shell is. Every point of a cell of size v lies within v sqrt(3) / 2 of
one of its corners, so where the smallest corner value exceeds t_d + L v sqrt(3) / 2 the field cannot reach
t_d inside (distance fields change at most 1 per metre, L = 1; the learned one is given some slack). Each child
of a kept cell is tested the same way against its parent's eight corners before its own are evaluated.
The finest level is then grown from the points already known to lie inside the shell (value < t_d): a cell
with a corner inside is the only kind marching cubes can cut, so each inside point's 26 neighbours are
evaluated, and the neighbours' in turn, until no new point is inside. That evaluates the cut cells' corners and
little else (pants at 256^3: 198k evaluations against 313k from the cells' test alone, the same mesh), and it
starts from the level two above the finest, whose points inside the shell lie 4 voxels apart (the level
between is skipped). A piece of shell that none of them falls in is not found: in 648 extractions of every
prototype and 600 random codes at 128^3-256^3 no piece that would be kept was missed (only specks below
the 10 % kept). The growth keeps two bytes of scratch per grid point (35 MB at 256^3).
The points go to the network in chunks of 8192, whose activations stay in cache (on a 2-core 2.0 GHz Xeon,
0.15 M points/s in chunks of 2048-8192 against 0.12 M in chunks of 16384; pants at 256^3 on an earlier
2-core machine: 1.3 s against 2.1 s in chunks of 131072). Marching cubes of an unsigned field at t_d > 0 gives a thin closed shell around the
garment (paper Sec. 3.4).
"""
from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from skimage import measure

from ..wardrobe.mesh_ops import compact, marching_cubes

CORNERS = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
NEIGHBOURS = np.stack(np.meshgrid(*[np.arange(-1, 2)] * 3, indexing="ij"), -1).reshape(-1, 3)  # with (0, 0, 0)
# Farthest distance, in child-cell sizes, from parent corner c to child o of a cell halved along each axis:
# one along an axis where they agree, two where they differ.
CHILD_REACH = np.sqrt((((CORNERS[:, None, :] != CORNERS[None, :, :]) + 1) ** 2).sum(-1))
# The children's test with slope 1.5: every prototype of upper, pants, skirt and hair came out as without it
# at 192^3 and 256^3 (the same faces, vertices within 1e-7 m). With 1.2, the cells' own slope, the learned
# field is steeper than that in places: the tank's 256^3 shell lost corners of cells it crosses, and 33 of its
# vertices moved by up to 2 mm. It prunes the coarse levels only, so it now saves 2-4 % of a garment's
# evaluations at 256^3 (a quarter when the finest level's cells were picked by the same tests).
CHILD_LIPSCHITZ = 1.5


@dataclass
class ExtractedMesh:
    vertices: np.ndarray  # (V, 3)
    faces: np.ndarray  # (F, 3)
    evaluations: int  # field evaluations used
    voxel: float  # finest cell size, metres
    components: int  # connected pieces found before dropping small ones (only pieces the growth reaches)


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


class _KnownSamples:
    """Field values at finest-grid points, keyed by the point's index in the grid padded by one on each side
    (so that a point's 26 neighbours are fixed key offsets and never wrap), kept sorted for lookups."""

    def __init__(self, points_shape):
        self.padded = np.asarray(points_shape) + 2
        self.keys = np.empty(0, np.int64)
        self.values = np.empty(0, np.float32)
        self.neighbour_offsets = NEIGHBOURS @ np.array([self.padded[1] * self.padded[2], self.padded[2], 1])

    def key(self, coords):
        return np.ravel_multi_index((np.asarray(coords) + 1).T, self.padded)

    def coords(self, keys):
        return np.stack(np.unravel_index(keys, self.padded), -1) - 1

    def add(self, keys, values):
        """Insert new keys (sorted, none known yet) and their values."""
        at = np.searchsorted(self.keys, keys)
        self.keys, self.values = np.insert(self.keys, at, keys), np.insert(self.values, at, values)

    def lookup(self, keys):
        """(found, values) for sorted unique keys; values only where found."""
        if not len(self.keys):
            return np.zeros(len(keys), bool), np.zeros(len(keys), np.float32)
        at = np.minimum(np.searchsorted(self.keys, keys), len(self.keys) - 1)
        return self.keys[at] == keys, self.values[at]


def _grow_shell(field, known: _KnownSamples, lo, voxel, threshold, chunk) -> int:
    """Evaluate every finest-grid neighbour of a point inside the shell, until none is new; evaluations used."""
    unseen = np.zeros(tuple(known.padded), bool)
    unseen[1:-1, 1:-1, 1:-1] = True  # the padding is never evaluated
    unseen = unseen.ravel()
    unseen[known.keys] = False
    picked = np.zeros_like(unseen)
    frontier = known.keys[known.values < threshold]
    evaluations = 0
    while len(frontier):
        keys = (frontier[:, None] + known.neighbour_offsets[None]).ravel()
        keys = keys[unseen[keys]]
        if not len(keys):
            break
        # Sorted and unique by marking, which is faster than sorting the repeats (a point neighbours up to 26).
        first, last = keys.min(), keys.max() + 1
        picked[keys] = True
        keys = first + np.flatnonzero(picked[first:last])
        picked[keys] = False
        unseen[keys] = False
        values = _evaluate(field, (lo + known.coords(keys) * voxel).astype(np.float32), chunk)
        evaluations += len(keys)
        known.add(keys, values)
        frontier = keys[values < threshold]
    return evaluations


def face_components(faces: np.ndarray, n_vertices: int) -> np.ndarray:
    """(F,) component label of each face, faces joined through shared vertices."""
    rows = np.repeat(faces[:, 0], 2)
    cols = faces[:, 1:].ravel()
    graph = coo_matrix((np.ones(len(rows), np.int8), (rows, cols)), shape=(n_vertices, n_vertices))
    return connected_components(graph, directed=False)[1][faces[:, 0]]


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
    known = _KnownSamples(final_shape + 1)
    # Coarsest level: every cell.
    step = 2**levels
    cells = np.stack(np.meshgrid(*[np.arange(int(np.ceil(final_shape[k] / step))) for k in range(3)], indexing="ij"), -1).reshape(-1, 3)
    evaluations = 0
    for level in range(max(levels - 1, 1)):  # down to two above the finest, which `_grow_shell` starts from
        step = 2 ** (levels - level)  # finest-grid units per cell at this level
        corners = (cells[:, None, :] + CORNERS[None]) * step  # (M, 8, 3) finest-grid coordinates
        unique, inverse = np.unique(known.key(np.minimum(corners.reshape(-1, 3), final_shape)), return_inverse=True)
        found, _ = known.lookup(unique)
        if not found.all():
            new_keys = unique[~found]
            known.add(new_keys, _evaluate(field, (lo + known.coords(new_keys) * voxel).astype(np.float32), chunk))
            evaluations += len(new_keys)
        corner_values = known.lookup(unique)[1][inverse].reshape(-1, 8)
        reach = lipschitz * step * voxel * np.sqrt(3) / 2
        smallest = corner_values.min(1)
        active = smallest < threshold + reach
        if clip is not None and clip < threshold + reach and len(cells):
            active &= _near_flagged(cells, smallest < 0.9 * clip)
        cells = cells[active]
        children = cells[:, None, :] * 2 + CORNERS[None]  # (M, 8, 3); child o holds parent corner o
        if child_lipschitz is not None:
            # A child can reach t_d only if every parent corner c allows it: f >= f(c) - L |c - q| over
            # the child, whose farthest point from c is CHILD_REACH[o, c] child cells away.
            reach_children = child_lipschitz * (step // 2) * voxel * CHILD_REACH[None]
            children = children[(corner_values[active][:, None, :] - reach_children).max(-1) < threshold]
        cells = children.reshape(-1, 3)
        cells = cells[np.all(cells < final_shape, axis=1)]
    evaluations += _grow_shell(field, known, lo, voxel, threshold, chunk)
    inside = known.coords(known.keys[known.values < threshold])
    if len(inside) == 0:
        return ExtractedMesh(np.zeros((0, 3)), np.zeros((0, 3), np.int64), evaluations, voxel, 0)
    # Dense volume around the inside points; unknown samples are outside the shell.
    cmin = np.maximum(inside.min(0) - 1, 0)
    cmax = np.minimum(inside.max(0) + 2, final_shape + 1)
    volume = np.full(tuple(cmax - cmin), threshold + 1.0, dtype=np.float32)
    coords = known.coords(known.keys)
    within = np.all((coords >= cmin) & (coords < cmax), axis=1)
    c = coords[within] - cmin
    volume[c[:, 0], c[:, 1], c[:, 2]] = known.values[within]
    verts, faces = marching_cubes(volume, lo + cmin * voxel, voxel, threshold)
    if len(faces) == 0:
        return ExtractedMesh(np.zeros((0, 3)), np.zeros((0, 3), np.int64), evaluations, voxel, 0)
    labels = face_components(faces, len(verts))
    sizes = np.bincount(labels)
    mesh = trimesh.Trimesh(*compact(verts, faces[(sizes >= keep_fraction * sizes.max())[labels]]), process=False)
    if smooth_iterations:
        trimesh.smoothing.filter_taubin(mesh, iterations=smooth_iterations)
    return ExtractedMesh(np.asarray(mesh.vertices), np.asarray(mesh.faces), evaluations, voxel, len(sizes))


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
