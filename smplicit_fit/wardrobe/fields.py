"""Distance fields on regular grids: the material garments are carved from.

A garment surface is a level set of a field derived from the body's signed distance, so it never
intersects itself and stays a chosen distance outside the body. Exact distances are only needed near
the levels garments use; far from the body a coarse, interpolated value keeps the right sign.
"""
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import map_coordinates

from ..geometry.distance import MeshDistance


@dataclass
class Grid:
    """Samples `values` (nx, ny, nz) of a field at lo + voxel * (i, j, k), canonical frame, metres."""

    values: np.ndarray
    lo: np.ndarray
    voxel: float

    @property
    def shape(self):
        return self.values.shape

    def points(self) -> np.ndarray:
        """(nx * ny * nz, 3) sample positions in C order."""
        return grid_points(self.lo, self.voxel, self.values.shape)

    def axis(self, k: int) -> np.ndarray:
        return self.lo[k] + self.voxel * np.arange(self.values.shape[k])

    def sample(self, points: np.ndarray, outside: float = 1.0) -> np.ndarray:
        """Trilinear interpolation at points (N, 3); `outside` beyond the grid."""
        coords = ((np.asarray(points) - self.lo) / self.voxel).T
        return map_coordinates(self.values, coords, order=1, mode="constant", cval=outside)


def grid_points(lo, voxel, shape) -> np.ndarray:
    axes = [lo[k] + voxel * np.arange(shape[k]) for k in range(3)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)


def grid_shape(lo, hi, voxel):
    return tuple(int(np.ceil((hi[k] - lo[k]) / voxel)) + 1 for k in range(3))


def narrow_band_sdf(distance: MeshDistance, lo, hi, voxel, band=(-0.02, 0.11), coarse_factor=3, shape=None) -> Grid:
    """Signed distance on a grid, exact within `band` (metres) and interpolated from a coarse grid elsewhere.

    The grid starts at `lo` and has `shape` samples (default: enough to reach `hi`).
    The coarse grid is `coarse_factor` times sparser; fine samples whose interpolated value could lie in
    the band (widened by the coarse interpolation error, at most a coarse cell diagonal) are computed exactly.
    """
    lo = np.asarray(lo, float)
    shape = tuple(shape) if shape is not None else grid_shape(lo, hi, voxel)
    coarse_voxel = voxel * coarse_factor
    coarse_shape = tuple(int(np.ceil((s - 1) / coarse_factor)) + 2 for s in shape)
    coarse = Grid(distance.signed(grid_points(lo, coarse_voxel, coarse_shape)).reshape(coarse_shape), lo, coarse_voxel)
    fine_points = grid_points(lo, voxel, shape)
    values = coarse.sample(fine_points, outside=band[1] + 1.0)
    slack = coarse_voxel * np.sqrt(3)
    near = (values > band[0] - slack) & (values < band[1] + slack)
    inside = distance.inside(fine_points)
    values = np.where(inside, -np.abs(values), np.abs(values))
    exact = distance.unsigned(fine_points[near])
    values[near] = np.where(inside[near], -exact, exact)
    return Grid(values.reshape(shape).astype(np.float32), lo, voxel)


def smooth_min(a, b, radius):
    """Union of two fields with the crease rounded over `radius` (polynomial smooth minimum)."""
    h = np.clip(0.5 + 0.5 * (b - a) / radius, 0.0, 1.0)
    return b * (1 - h) + a * h - radius * h * (1 - h)


def smooth_max(a, b, radius):
    return -smooth_min(-a, -b, radius)


def smoothstep(edge0, edge1, x):
    t = np.clip((x - edge0) / (edge1 - edge0), 0.0, 1.0)
    return t * t * (3 - 2 * t)
