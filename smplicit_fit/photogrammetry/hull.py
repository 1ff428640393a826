"""The person's visual hull: the voxels whose projection lies inside the person mask in the views that see
them, coarse to fine, and its surface by marching cubes. A visual hull contains the person and is exact on
the silhouettes' rims; it bulges in concavities no view sees into (between close legs, under arms held to
the sides), which the benchmark measures.

Frame: the world frame of `frame.WorldFrame` (z up, floor at z = 0, person above the origin)."""
from typing import NamedTuple

import numpy as np
import open3d as o3d
from scipy import ndimage

from ..geometry.marching_cubes import marching_cubes
from ..geometry.mesh_ops import largest_component

COARSE_CELLS = 48  # cells along the search box's longest side
# Views whose mask may leave a voxel out before it is carved, as a share of the views that see it (at least
# one is always allowed): a detector's masks miss a forearm or a foot in a few views, and carving by every
# view would cut it off. Measured on a 24-view synthetic set: exact masks carve best with none (4.0 mm mean
# surface error; 8.5 mm at 0.15); detected ones lose an arm with none and keep it at 0.1.
DETECTED_MISSES_SHARE = 0.1
MIN_SEEN = 3  # views a voxel must be inside the image of to be kept


class Hull(NamedTuple):
    """Surface (V, 3), (F, 3) in world units; occupied voxel centres (N, 3); the voxel size."""

    vertices: np.ndarray
    faces: np.ndarray
    voxels: np.ndarray
    voxel: float


def carve(views, masks, lo: np.ndarray, hi: np.ndarray, voxel: float, keep=None, misses_share: float = 0.0):
    """Occupancy (nx, ny, nz) bool of the grid of cells of size `voxel` from `lo` to `hi`.

    masks: per view (H, W) bool. keep: optional (nx, ny, nz) bool, cells to test (the others are empty).
    misses_share: the share of the views seeing a cell whose masks may leave it out (at least one view)."""
    shape = np.maximum(np.ceil((hi - lo) / voxel).astype(int), 1)
    axes = [lo[i] + voxel * (np.arange(shape[i]) + 0.5) for i in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    alive = np.ones(len(grid), bool) if keep is None else keep.reshape(-1).copy()
    index = np.flatnonzero(alive)
    misses = np.zeros(len(index), np.int16)
    seen = np.zeros(len(index), np.int16)
    allowed_at_most = _misses_allowed(len(views), misses_share)
    for view, mask in zip(views, masks):
        row, column, inside, _ = view.pixel_indices(grid[index], mask.shape)
        seen += inside
        hit = np.zeros(len(index), bool)
        hit[inside] = mask[row[inside], column[inside]]
        misses += inside & ~hit
        survivors = misses <= allowed_at_most
        index, misses, seen = index[survivors], misses[survivors], seen[survivors]
    occupied = np.zeros(len(grid), bool)
    occupied[index[(seen >= MIN_SEEN) & (misses <= _misses_allowed(seen, misses_share))]] = True
    return occupied.reshape(shape), axes


def _misses_allowed(seen, share: float):
    return np.maximum(1, np.floor(share * np.asarray(seen))).astype(int)


def visual_hull(views, masks, centre_xy: np.ndarray, radius: float, top: float, cells: int,
                misses_share: float = 0.0) -> Hull | None:
    """The hull inside the box |xy - centre| <= radius, 0 <= z <= top, with `cells` voxels along the person's
    height: a coarse pass finds the person's box first. None when no voxel survives. misses_share: `carve`'s."""
    lo = np.array([centre_xy[0] - radius, centre_xy[1] - radius, 0.0])
    hi = np.array([centre_xy[0] + radius, centre_xy[1] + radius, top])
    coarse = float(np.max(hi - lo)) / COARSE_CELLS
    # A coarse cell stays where any of it may be inside: each mask grown by a cell's projected half-diagonal,
    # or thin parts (forearms, ankles) narrower than a cell would be carved away before the fine pass.
    grown = [_grown(view, mask, 0.87 * coarse, 0.5 * (lo + hi)) for view, mask in zip(views, masks)]
    occupied, axes = carve(views, grown, lo, hi, coarse, misses_share=misses_share)
    if not occupied.any():
        return None
    occupied = _largest_blob(occupied)
    corners = np.argwhere(occupied)
    margin = 2 * coarse
    fine_lo = np.array([axes[i][corners[:, i].min()] for i in range(3)]) - margin
    fine_hi = np.array([axes[i][corners[:, i].max()] for i in range(3)]) + margin
    fine_lo[2] = max(fine_lo[2], 0.0)
    voxel = float(fine_hi[2] - fine_lo[2]) / cells
    # Only fine cells within a coarse cell of the coarse hull are tested.
    near = ndimage.binary_dilation(occupied, iterations=1)
    shape = np.maximum(np.ceil((fine_hi - fine_lo) / voxel).astype(int), 1)
    centres = [fine_lo[i] + voxel * (np.arange(shape[i]) + 0.5) for i in range(3)]
    coarse_index = [np.clip(((centres[i] - lo[i]) / coarse).astype(int), 0, occupied.shape[i] - 1) for i in range(3)]
    keep = near[np.ix_(*coarse_index)]
    fine, fine_axes = carve(views, masks, fine_lo, fine_hi, voxel, keep, misses_share)
    fine = _largest_blob(fine)
    smooth = ndimage.gaussian_filter(fine.astype(np.float32), 1.0)
    padded = np.pad(smooth, 1)
    origin = fine_lo + voxel * 0.5 - voxel
    vertices, faces = marching_cubes(padded, origin, voxel, level=0.5)
    faces = faces[:, ::-1]  # an occupancy rises inwards: marching cubes winds its triangles facing in
    vertices, faces = largest_component(vertices, faces)
    vertices[:, 2] = np.maximum(vertices[:, 2], 0.0)
    voxels = np.stack([fine_axes[i][c] for i, c in enumerate(np.nonzero(fine))], 1)
    return Hull(vertices, faces, voxels, voxel)


def _grown(view, mask: np.ndarray, radius: float, centre: np.ndarray) -> np.ndarray:
    """The mask grown by `radius` (world units) as seen at the distance of `centre`."""
    _, depth = view.project(centre[None])
    pixels = view.K[0, 0] * radius / max(float(depth[0]), 1e-6)
    return ndimage.distance_transform_edt(~mask) <= pixels + 1


def _largest_blob(occupied: np.ndarray) -> np.ndarray:
    labels, count = ndimage.label(occupied)
    if count <= 1:
        return occupied
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    return labels == sizes.argmax()


def simplified(vertices, faces, target_faces: int):
    """The mesh decimated to about `target_faces` (quadric error, open3d) and lightly smoothed (Taubin)."""
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(vertices), o3d.utility.Vector3iVector(faces))
    if len(faces) > target_faces:
        mesh = mesh.simplify_quadric_decimation(target_faces)
    mesh = mesh.filter_smooth_taubin(number_of_iterations=5)
    mesh.remove_degenerate_triangles()
    mesh.remove_unreferenced_vertices()
    return np.asarray(mesh.vertices), np.asarray(mesh.triangles)


def consistent_masks(views, masks, hull: Hull, dilate_px: int = 2) -> list:
    """Each mask less its pixels whose rays miss the hull carved from all the views: a pixel the other views
    rule out (a chair, a second person in one photo) is not the person's."""
    result = []
    for view, mask in zip(views, masks):
        row, column, ok, depth = view.pixel_indices(hull.voxels, mask.shape)
        covered = np.zeros(mask.shape, bool)
        covered[row[ok], column[ok]] = True
        # Voxels project a few pixels apart: close the gaps between their centres.
        focal = view.K[0, 0]
        mean_depth = float(np.median(depth[ok])) if ok.any() else 1.0
        spread = int(np.ceil(focal * hull.voxel / mean_depth)) + dilate_px
        covered = ndimage.binary_dilation(covered, iterations=spread)
        result.append(mask & covered)
    return result
