"""Meshes from unsigned distance fields: coarse-to-fine evaluation, marching cubes at t_d, light smoothing.

The coarse levels only find where the shell is. Every point of a cell of size v lies within v sqrt(3) / 2 of
one of its corners, so where the smallest corner value exceeds t_d + L v sqrt(3) / 2 the field cannot reach
t_d inside (distance fields change at most 1 per metre, L = 1; the learned one is given some slack). Each child
of a kept cell is tested the same way against its parent's eight corners before its own are evaluated.
The finest level is then traced along the surface, from the level two above it: each of that level's edges
from a point inside the shell (value < t_d) to one outside holds a finest cell the surface cuts, and from
those cells the trace crosses every face whose corners lie on both sides of t_d. So it evaluates the corners
of the cells marching cubes cuts and nothing else, also where the shell is several voxels thick and its
inside holds points no cut cell has. A piece of surface that crosses none of those coarse edges is not found
(`bench/bench_extract.py` compares the result with the dense grid). Marching cubes then runs over the cut
cells only. The points go to the network in chunks of 8192, whose activations stay in cache. Marching cubes
of an unsigned field at t_d > 0 gives a thin closed shell around the garment (paper Sec. 3.4).
"""
from dataclasses import dataclass

import numpy as np
import trimesh
from skimage import measure

from ..geometry.marching_cubes import marching_cubes
from ..geometry.mesh_ops import compact, face_components

CORNERS = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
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
    components: int  # connected pieces found before dropping small ones (only pieces the trace reaches)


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


class _Samples:
    """Field values at finest-grid points, stored densely over the grid padded by one on each side (so that a
    point's or a cell's neighbours are fixed key offsets and never wrap), with scratch for deduplicating keys.
    A cell is keyed by its lowest corner. Six bytes per grid point: 100 MB at 256^3."""

    def __init__(self, points_shape, outside: float):
        self.padded = np.asarray(points_shape) + 2
        self.strides = np.array([self.padded[1] * self.padded[2], self.padded[2], 1])
        self.values = np.full(int(np.prod(self.padded)), np.nan, np.float32)  # NaN: not evaluated
        self.outside = outside
        self._marks = np.zeros(len(self.values), bool)

    def key(self, coords):
        return (np.asarray(coords) + 1) @ self.strides

    def coords(self, keys):
        return np.stack(np.unravel_index(keys, self.padded), -1) - 1

    def unique(self, keys):
        """Sorted unique keys, by marking: faster than sorting the repeats (a point is a corner of 8 cells)."""
        if not len(keys):
            return keys
        first, last = keys.min(), keys.max() + 1
        self._marks[keys] = True
        keys = first + np.flatnonzero(self._marks[first:last])
        self._marks[keys] = False
        return keys

    def evaluate(self, field, keys, lo, voxel, chunk) -> int:
        """Evaluate the field at those of the unique `keys` not yet known; evaluations used."""
        keys = keys[np.isnan(self.values[keys])]
        if len(keys):
            self.values[keys] = _evaluate(field, (lo + self.coords(keys) * voxel).astype(np.float32), chunk)
        return len(keys)

    def volume(self, cmin, cmax):
        """The values at grid points cmin..cmax-1 as a 3-D array, unevaluated points outside the shell."""
        block = self.values.reshape(tuple(self.padded))[tuple(slice(a + 1, b + 1) for a, b in zip(cmin, cmax))]
        return np.nan_to_num(block, nan=self.outside)


def _seed_cells(field, samples: _Samples, step, final_shape, lo, voxel, threshold, chunk):
    """(cells, evaluations): finest cells the shell's surface crosses, found on the coarse grid's edges.

    Every coarse edge (`step` finest cells long) from a known point inside the shell to a known one outside
    holds a finest edge where the field crosses t_d. It is bracketed by regula falsi on the finest points
    along it, two at a time (nearly always one round: both lie where the field is about linear), and the
    four cells around that finest edge are cut by marching cubes' surface."""
    known = np.flatnonzero(~np.isnan(samples.values))
    start = known[samples.values[known] < threshold]
    coords = samples.coords(start)
    cells, evaluations = [], 0
    for axis in range(3):
        others = [k for k in range(3) if k != axis]
        for sign in (1, -1):
            room = (coords[:, axis] + sign * step >= 0) & (coords[:, axis] + sign * step <= final_shape[axis])
            stride = sign * samples.strides[axis]
            a_key = start[room]
            a_key = a_key[samples.values[a_key + step * stride] >= threshold]  # NaN (never evaluated): no
            a, b = np.zeros(len(a_key), np.int64), np.full(len(a_key), step)  # the bracket, in finest cells
            while len(a_key) and (b - a > 1).any():
                open_ = b - a > 1
                va, vb = samples.values[a_key + a * stride], samples.values[a_key + b * stride]
                guess = a + (threshold - va) / (vb - va) * (b - a)
                low = np.clip(np.floor(guess).astype(np.int64), a, b - 1)
                low = np.where(open_, low, a)
                pair = np.concatenate([a_key + low * stride, a_key + (low + 1) * stride])
                evaluations += samples.evaluate(field, samples.unique(pair[np.tile(open_, 2)]), lo, voxel, chunk)
                v_low, v_high = samples.values[a_key + low * stride], samples.values[a_key + (low + 1) * stride]
                bracketed = (v_low < threshold) & (v_high >= threshold)
                a = np.where(open_ & bracketed, low, np.where(open_ & (v_high < threshold), low + 1, a))
                b = np.where(open_ & bracketed, low + 1, np.where(open_ & (v_low >= threshold), low, b))
            # The finest edge from `lower` to `lower + 1` along `axis`; the cells around it lie below it along
            # the other two axes.
            lower = samples.coords(a_key + np.minimum(a * stride, b * stride))
            for j in (0, 1):
                for k in (0, 1):
                    cell = lower.copy()
                    cell[:, others[0]] -= j
                    cell[:, others[1]] -= k
                    cells.append(cell)
    cells = np.concatenate(cells) if cells else np.zeros((0, 3), np.int64)
    cells = cells[np.all((cells >= 0) & (cells < final_shape), axis=1)]
    return samples.unique(samples.key(cells)), evaluations


# Corner offsets of a cell's two faces across each axis: (axis, sign, corners on that face).
FACES = [(axis, sign, np.flatnonzero(CORNERS[:, axis] == (sign > 0))) for axis in range(3) for sign in (1, -1)]


def _trace_surface(field, samples: _Samples, seeds, final_shape, lo, voxel, threshold, chunk):
    """(cut cells, evaluations): every finest cell reachable from `seeds` through faces the surface crosses.

    A face whose corners lie on both sides of t_d is crossed by the surface in both cells that share it, so
    each cell reached is cut and only cut cells' corners are evaluated: exactly what marching cubes reads. A
    piece of surface passes from cell to cell only through such faces (a vertex on an edge lies in the four
    cells around it, which share faces holding that edge), so each seeded piece is traced whole."""
    seen = np.ones(tuple(samples.padded), bool)
    seen[tuple(slice(1, n + 1) for n in final_shape)] = False  # cells of the grid: lowest corner 0..n-1
    seen = seen.ravel()
    corner_offsets = CORNERS @ samples.strides
    frontier = seeds[~seen[seeds]]
    seen[frontier] = True
    cut, evaluations = [], 0
    while len(frontier):
        corner_keys = frontier[:, None] + corner_offsets[None]
        evaluations += samples.evaluate(field, samples.unique(corner_keys.ravel()), lo, voxel, chunk)
        inside = samples.values[corner_keys] < threshold
        cut.append(frontier)
        reached = []
        for axis, sign, face in FACES:
            count = inside[:, face].sum(1)
            reached.append(frontier[(count > 0) & (count < 4)] + sign * samples.strides[axis])
        frontier = np.concatenate(reached)
        frontier = samples.unique(frontier[~seen[frontier]])
        seen[frontier] = True
    return (np.concatenate(cut) if cut else np.zeros(0, np.int64)), evaluations


def extract_mesh(field, lo, hi, threshold, resolution=256, lipschitz=1.2, chunk=8192,
                 smooth_iterations=3, keep_fraction=0.1, clip=None, child_lipschitz=None) -> ExtractedMesh:
    """Iso-surface at `threshold` of `field` (points (N, 3) float32 numpy -> distances (N,)) in box [lo, hi].

    `resolution` cells span the box's longest side (cubic cells); the search starts on a grid of 12-23
    cells (`search_levels`). Components smaller than `keep_fraction` of the largest are dropped.

    clip: the value the field saturates at (a garment's d_max). A saturated corner only says "at least clip",
    so where clip < threshold + reach no cell could be dropped and a field clipped at 1 cm (shoes) would be
    evaluated on the whole fine grid. There a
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
    samples = _Samples(final_shape + 1, outside=threshold + 1.0)
    # Coarsest level: every cell.
    step = 2**levels
    axes = [np.arange(int(np.ceil(final_shape[k] / step))) for k in range(3)]
    cells = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    evaluations, coarse_levels = 0, max(levels - 1, 1)  # down to two above the finest: traced from there
    for level in range(coarse_levels):
        step = 2 ** (levels - level)  # finest-grid units per cell at this level
        corners = (cells[:, None, :] + CORNERS[None]) * step  # (M, 8, 3) finest-grid coordinates
        corner_keys = samples.key(np.minimum(corners.reshape(-1, 3), final_shape))
        evaluations += samples.evaluate(field, samples.unique(corner_keys), lo, voxel, chunk)
        corner_values = samples.values[corner_keys].reshape(-1, 8)
        reach = lipschitz * step * voxel * np.sqrt(3) / 2
        smallest = corner_values.min(1)
        active = smallest < threshold + reach
        if clip is not None and clip < threshold + reach and len(cells):
            active &= _near_flagged(cells, smallest < 0.9 * clip)
        cells = cells[active]
        if level == coarse_levels - 1:
            break
        children = cells[:, None, :] * 2 + CORNERS[None]  # (M, 8, 3); child o holds parent corner o
        if child_lipschitz is not None:
            # A child can reach t_d only if every parent corner c allows it: f >= f(c) - L |c - q| over
            # the child, whose farthest point from c is CHILD_REACH[o, c] child cells away.
            reach_children = child_lipschitz * (step // 2) * voxel * CHILD_REACH[None]
            children = children[(corner_values[active][:, None, :] - reach_children).max(-1) < threshold]
        cells = children.reshape(-1, 3)
        cells = cells[np.all(cells < final_shape, axis=1)]
    seeds, used = _seed_cells(field, samples, step, final_shape, lo, voxel, threshold, chunk)
    cut, traced = _trace_surface(field, samples, seeds, final_shape, lo, voxel, threshold, chunk)
    evaluations += used + traced
    if len(cut) == 0:
        return ExtractedMesh(np.zeros((0, 3)), np.zeros((0, 3), np.int64), evaluations, voxel, 0)
    # Marching cubes over the cut cells only (skimage's mask names a cell by its highest corner).
    cut = samples.coords(cut)
    cmin, cmax = cut.min(0), cut.max(0) + 2
    mask = np.zeros(tuple(cmax - cmin), bool)
    mask[tuple((cut - cmin + 1).T)] = True
    verts, faces = marching_cubes(samples.volume(cmin, cmax), lo + cmin * voxel, voxel, threshold, mask=mask)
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
