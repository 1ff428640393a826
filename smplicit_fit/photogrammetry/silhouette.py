"""The multi-view silhouette terms of the photos recipe (after paper Eq. 6, with person masks for the
garment masks): fitted points that project outside a view's person mask are pulled back inside it, and
mask pixels that no fitted point covers pull the nearest projected point out to them.

Both are in cm^2 as the body terms are: a pixel distance becomes metres at the point's depth (d * z / f).
Masks are kept at a reduced size (about LONG_SIDE pixels) so that a step over every view stays cheap."""
import numpy as np
import torch
from scipy import ndimage

LONG_SIDE = 256  # pixels: the masks' longer side for the silhouette terms
COVER_PIXELS = 400  # mask pixels per view per step for the coverage term
CM2 = 1e4
ROBUST_SCALE = 0.03  # metres: farther residuals count less (Geman-McClure), as for the body terms


class Silhouettes:
    """Registered views as the fit sees them: per view the map from the fit's canonical frame to the camera
    (3, 4), intrinsics at the reduced mask size, the distance (pixels) from each pixel to the mask, and the
    mask's pixel centres."""

    def __init__(self, to_camera, focal, centre, k1, outside_distance, mask_pixels, sizes):
        self.to_camera = to_camera  # (V, 3, 4) float64: canonical point -> camera coordinates
        self.focal = focal  # (V,) pixels at the reduced size
        self.centre = centre  # (V, 2)
        self.k1 = k1  # (V,)
        self.outside_distance = outside_distance  # list of (h, w) float32 tensors, pixels
        self.mask_pixels = mask_pixels  # list of (M, 2) float64 pixel centres inside the mask
        self.sizes = sizes  # list of (w, h)

    @classmethod
    def from_views(cls, views, masks, to_source: np.ndarray) -> "Silhouettes":
        """views: `sfm.View`s in the world frame; masks: (H, W) bool each; to_source (4, 4): the fit's canonical
        frame -> the world frame (the Scan's)."""
        to_camera, focal, centre, k1, distances, pixels, sizes = [], [], [], [], [], [], []
        for view, mask in zip(views, masks):
            factor = LONG_SIDE / max(mask.shape)
            small = _downsized(mask, factor)
            world_to_camera = np.concatenate([view.R, view.t[:, None]], 1)
            to_camera.append(world_to_camera @ to_source)
            focal.append(view.K[0, 0] * factor)
            centre.append(view.K[:2, 2] * factor)
            k1.append(view.k1)
            distances.append(torch.as_tensor(ndimage.distance_transform_edt(~small), dtype=torch.float32))
            rows, columns = np.nonzero(small)
            pixels.append(np.stack([columns + 0.5, rows + 0.5], 1))
            sizes.append((small.shape[1], small.shape[0]))
        return cls(np.array(to_camera), np.array(focal), np.array(centre), np.array(k1), distances, pixels, sizes)

    def __len__(self):
        return len(self.focal)

    def project(self, points: torch.Tensor, view: int) -> tuple:
        """Pixels (N, 2) at the reduced size and depths (N,) of canonical points (N, 3) in one view."""
        A = torch.as_tensor(self.to_camera[view], dtype=points.dtype)
        camera = points @ A[:, :3].T + A[:, 3]
        depth = camera[:, 2].clamp_min(1e-6)
        xy = camera[:, :2] / depth[:, None]
        xy = xy * (1 + float(self.k1[view]) * xy.square().sum(1, keepdim=True))
        return xy * float(self.focal[view]) + torch.as_tensor(self.centre[view], dtype=points.dtype), depth

    def outside(self, points: torch.Tensor) -> torch.Tensor:
        """Mean over views and points of the squared, robust distance (cm^2) by which points (N, 3) project
        outside the person mask."""
        total = points.new_zeros(())
        for view in range(len(self)):
            pixels, depth = self.project(points, view)
            metres = _sample(self.outside_distance[view], pixels, self.sizes[view]).to(points.dtype) * depth \
                / float(self.focal[view])
            total = total + _robust(metres).mean()
        return CM2 * total / len(self)

    def coverage(self, points: torch.Tensor, rng: np.random.Generator) -> torch.Tensor:
        """Mean over views of the robust squared distance (cm^2) from sampled mask pixels to the nearest
        projected point: parts of the silhouette the fit leaves uncovered."""
        total = points.new_zeros(())
        for view in range(len(self)):
            inside = self.mask_pixels[view]
            if len(inside) == 0:
                continue
            pick = torch.as_tensor(inside[rng.integers(0, len(inside), min(COVER_PIXELS, len(inside)))],
                                   dtype=points.dtype)
            pixels, depth = self.project(points, view)
            nearest = torch.cdist(pick, pixels).min(1)
            metres = nearest.values * depth[nearest.indices] / float(self.focal[view])
            total = total + _robust(metres).mean()
        return CM2 * total / len(self)


def _downsized(mask: np.ndarray, factor: float) -> np.ndarray:
    """The mask at `factor` of its size: a reduced pixel is in the mask when most of what it covers is."""
    from PIL import Image

    height, width = mask.shape
    size = (max(1, round(width * factor)), max(1, round(height * factor)))
    small = Image.fromarray(mask.astype(np.uint8) * 255).resize(size, Image.Resampling.BILINEAR)
    return np.asarray(small) > 127


def _sample(distance: torch.Tensor, pixels: torch.Tensor, size) -> torch.Tensor:
    """Bilinear samples (N,) of a (h, w) map at pixel positions (N, 2); outside the image, the distance to it
    plus the border's value (a point outside the frame is outside the mask)."""
    width, height = size
    grid = torch.stack([pixels[:, 0] / width * 2 - 1, pixels[:, 1] / height * 2 - 1], 1).float()
    inside = torch.nn.functional.grid_sample(distance[None, None], grid[None, None], mode="bilinear",
                                             padding_mode="border", align_corners=False)[0, 0, 0]
    beyond = torch.relu(-pixels[:, 0]) + torch.relu(pixels[:, 0] - width) + torch.relu(-pixels[:, 1]) \
        + torch.relu(pixels[:, 1] - height)
    return inside + beyond.float()


def _robust(metres: torch.Tensor) -> torch.Tensor:
    squared = metres.square()
    return squared * ROBUST_SCALE**2 / (squared + ROBUST_SCALE**2)
