"""The scan as a fitting target: subsampled points with normals and labels, nearest-point queries, and the
free-space samples with their distances that garment stages use (paper Eq. 5)."""
from dataclasses import dataclass, field

import numpy as np
import torch
import trimesh
from scipy.spatial import cKDTree

from ..body.skinning import QUERY_WORKERS
from ..garment_classes import D_MAX, LABELS
from ..geometry.normals import estimate_point_normals, unit_vectors

LEG_CLASSES = ("pants", "skirt")  # garments that may end anywhere down the legs
ARM_CLASSES = ("upper",)  # garments whose sleeves may end anywhere along the arms


@dataclass
class ScanTarget:
    """The scan points a fit is scored on, canonical frame (metres, y up): at most a recipe's `max_points`,
    area-uniform samples of a mesh or a subset of a cloud, with unit outward normals, labels (0 skin, 1-5
    garments, 255 ignore) once known, colours where the scan has them, and KD-trees for nearest queries."""

    points: np.ndarray  # (N, 3) canonical frame, metres
    normals: np.ndarray  # (N, 3) unit, outwards
    labels: np.ndarray | None  # (N,) uint8 or None
    tree: cKDTree
    colors: np.ndarray | None = None  # (N, 3) uint8 when the scan has colours
    class_trees: dict = field(default_factory=dict)

    @classmethod
    def from_scan(cls, scan, max_points: int, seed: int = 0) -> "ScanTarget":
        points = np.asarray(scan.points, np.float64)
        normals = scan.normals
        if normals is None or not np.isfinite(normals).all() or np.allclose(normals, 0):
            normals = estimate_point_normals(points)
        colors = scan.colors
        if scan.faces is not None and len(scan.faces) and len(points) > max_points:
            # Area-uniform samples of a mesh keep its surface evenly covered, unlike a vertex subset.
            mesh = trimesh.Trimesh(points, scan.faces, process=False)
            sampled, face = trimesh.sample.sample_surface(mesh, max_points, seed=seed)
            keep = mesh.faces[face][:, 0]  # attributes from a corner of the sampled face
            normals = mesh.face_normals[face]
            points = sampled
        elif len(points) > max_points:
            keep = np.sort(np.random.default_rng(seed).choice(len(points), max_points, replace=False))
            points, normals = points[keep], normals[keep]
        else:
            keep = slice(None)
        labels = scan.labels[keep] if scan.labels is not None else None
        colors = colors[keep] if colors is not None else None
        return cls(points.astype(np.float64), unit_vectors(normals), labels, cKDTree(points), colors)

    def with_labels(self, labels: np.ndarray) -> "ScanTarget":
        return ScanTarget(self.points, self.normals, labels, self.tree, self.colors)

    def subset(self, keep: np.ndarray) -> "ScanTarget":
        points = self.points[keep]
        return ScanTarget(points, self.normals[keep], None if self.labels is None else self.labels[keep],
                          cKDTree(points), None if self.colors is None else self.colors[keep])

    def rotated(self, rotation: np.ndarray) -> "ScanTarget":
        points = self.points @ rotation.T
        return ScanTarget(points, self.normals @ rotation.T, self.labels, cKDTree(points), self.colors)

    def class_points(self, cls: str) -> np.ndarray:
        if self.labels is None:
            return np.zeros(0, dtype=np.int64)
        return np.nonzero(self.labels == LABELS[cls])[0]

    def class_tree(self, cls: str) -> cKDTree:
        if cls not in self.class_trees:
            self.class_trees[cls] = cKDTree(self.points[self.class_points(cls)])
        return self.class_trees[cls]

    def nearest(self, query: torch.Tensor) -> np.ndarray:
        """Index (N,) of the scan point nearest to each query point (N, 3) (a step's few thousand: one thread)."""
        return self.tree.query(query.detach().cpu().numpy(), workers=QUERY_WORKERS)[1]

    def signed_offsets(self, query: torch.Tensor, index=None) -> torch.Tensor:
        """Signed distance (N,) of query points (N, 3) to the scan's tangent plane at their nearest scan
        point (`index`, when the caller has it): positive outside the scan. Differentiable in the queries."""
        if index is None:
            index = self.nearest(query)
        anchor = torch.as_tensor(self.points[index], dtype=query.dtype)
        normal = torch.as_tensor(self.normals[index], dtype=query.dtype)
        return ((query - anchor) * normal).sum(-1)

    def free_space_samples(self, cls: str, count: int, rng: np.random.Generator, sigmas=(0.01, 0.03), elsewhere=0.3,
                           reach=0.15):
        """Points near the class's scan surface with their distance to it, clipped at the class's d_max.

        The distance is to the scan points of that class only: the garment is what the scanner saw of it. A
        share `elsewhere` of the samples lies just off the scan's other points (skin, other garments) within
        `reach` of the class's bounds: there the garment is known to be absent, which is what stops a tank
        top from growing sleeves over bare arms. Below pants and skirts that region reaches down to the
        soles, and beside upper garments out to the hands: nothing else tells a pair of shorts from
        trousers, or a T-shirt from a long-sleeved top, whose legs or sleeves the bare skin does not touch."""
        index = self.class_points(cls)
        if len(index) == 0:
            return np.zeros((0, 3)), np.zeros(0)
        scale = D_MAX[cls] / 0.1
        others = np.nonzero((self.labels != LABELS[cls]) & self._near_class(cls, reach))[0]
        n_else = int(round(count * elsewhere)) if len(others) else 0
        base = np.concatenate([self.points[index[rng.integers(0, len(index), count - n_else)]],
                               self.points[others[rng.integers(0, max(1, len(others)), n_else)]]])
        sigma = np.where(rng.random(count) < 0.5, sigmas[0], sigmas[1]) * scale
        sigma[count - n_else :] = sigmas[0] * scale
        samples = base + rng.normal(size=(count, 3)) * sigma[:, None]
        return samples, self._clipped_distance(cls, samples)

    def _clipped_distance(self, cls: str, samples: np.ndarray) -> np.ndarray:
        """Distance (N,) of samples to the class's scan points, clipped at its d_max as the field is."""
        distance, _ = self.class_tree(cls).query(samples, workers=-1)
        return np.minimum(distance, D_MAX[cls])

    def _near_class(self, cls: str, reach: float) -> np.ndarray:
        """Which scan points lie within `reach` of the class's bounds (to the soles below leg garments, out to
        the hands beside upper ones): the region where the class's absence is informative."""
        index = self.class_points(cls)
        scale = D_MAX[cls] / 0.1
        lo, hi = self.points[index].min(0) - reach * scale, self.points[index].max(0) + reach * scale
        if cls in LEG_CLASSES:
            lo[1] = self.points[:, 1].min()
        if cls in ARM_CLASSES:
            lo[[0, 2]], hi[[0, 2]] = self.points[:, [0, 2]].min(0), self.points[:, [0, 2]].max(0)
        return np.all((self.points > lo) & (self.points < hi), axis=1)

    def seen_through_samples(self, cls: str, count: int, rng: np.random.Generator, depth=0.01, outwards=0.03,
                             reach=0.15):
        """Points in front of bare skin near the class, `depth` plus a half-normal of scale `outwards` out
        along the skin's normals, with their distance to the class's scan points (clipped at d_max).

        The scanner saw the skin through them, so no garment lies there: where a jacket hangs open over a
        bare chest, its closing film would lie a few centimetres in front of the skin, where the free-space
        samples around the scan's surfaces seldom fall."""
        if len(self.class_points(cls)) == 0 or count == 0:
            return np.zeros((0, 3)), np.zeros(0)
        skin = np.nonzero((self.labels == LABELS["skin"]) & self._near_class(cls, reach))[0]
        if len(skin) == 0:
            return np.zeros((0, 3)), np.zeros(0)
        scale = D_MAX[cls] / 0.1
        base = skin[rng.integers(0, len(skin), count)]
        offset = (depth + np.abs(rng.normal(size=count)) * outwards) * scale
        samples = self.points[base] + self.normals[base] * offset[:, None]
        return samples, self._clipped_distance(cls, samples)


class GarmentSamples:
    """Per garment: scan points of its class (d = 0), free-space samples (d from the scan) and, given
    `seen_rng`, as many samples in front of bare skin (`seen`, for the false-cloth term), drawn once.

    The seen samples come from their own generator, so that a stage without the false-cloth term draws
    the same surface and free-space samples as one with it."""

    def __init__(self, target, cls, rng, ratio, limit=30000, seen_rng=None):
        surface = target.class_points(cls)
        if len(surface) > limit:
            surface = surface[rng.choice(len(surface), limit, replace=False)]
        self.surface = target.points[surface]
        self.free, self.free_distance = target.free_space_samples(cls, int(len(self.surface) * ratio) + 1, rng)
        self.seen, self.seen_distance = np.zeros((0, 3)), np.zeros(0)
        if seen_rng is not None:
            self.seen, self.seen_distance = target.seen_through_samples(cls, len(self.free), seen_rng)

    def unpose(self, body, shape, pose, translation, kind):
        """The surface, free-space and seen samples unposed."""
        points = np.concatenate([self.surface, self.free, self.seen])
        unposed = body.unpose_points(torch.as_tensor(points, dtype=body.dtype)[None], shape, pose, translation,
                                     kind=kind)[0]
        ends = np.cumsum([len(self.surface), len(self.free)])
        return unposed[: ends[0]], unposed[ends[0] : ends[1]], unposed[ends[1] :]

    def canonical_targets(self, body, shape, pose, translation, kind):
        """All samples unposed (N, 3) float32 with the distances (N,) the garment should have there."""
        with torch.no_grad():
            surface, free, _ = self.unpose(body, shape, pose, translation, kind)
        distances = torch.cat([torch.zeros(len(surface)), torch.as_tensor(self.free_distance, dtype=torch.float32)])
        return torch.cat([surface, free]).float(), distances

    def rows(self, surface: np.ndarray, free: np.ndarray, seen: np.ndarray) -> torch.Tensor:
        """Indices into the concatenation [surface, free, seen] (as `unpose` orders them) of picked samples."""
        return torch.as_tensor(np.concatenate([surface, len(self.surface) + free,
                                               len(self.surface) + len(self.free) + seen]))
