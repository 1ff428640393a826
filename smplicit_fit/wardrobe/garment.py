"""What every wardrobe garment is: an open surface on a canonical body, with its class, type and parameters."""
from dataclasses import asdict, dataclass, field

import numpy as np

from ..garment_classes import CANONICAL_POSE, CLASSES, D_MAX  # noqa: F401  (re-exported for the wardrobe)
from ..geometry import mesh_ops

# Boundary loops each garment type must have (its topology), by (class, type).
EXPECTED_LOOPS = {
    ("upper", "tank"): 4,  # neck, hem, two armholes
    ("upper", "tshirt"): 4,  # neck, hem, two sleeve ends
    ("upper", "longsleeve"): 4,
    ("upper", "hoodie"): 4,  # face opening, hem, two cuffs
    ("upper", "jacket"): 3,  # the front opening joins neck and hem
    ("pants", "shorts"): 3,  # waist, two legs
    ("pants", "capri"): 3,
    ("pants", "trousers"): 3,
    ("skirt", "mini"): 2,  # waist, hem
    ("skirt", "midi"): 2,
    ("skirt", "long"): 2,
    ("skirt", "flared"): 2,
    ("shoes", "sneaker"): 1,  # the collar
    ("shoes", "boot"): 1,
}


@dataclass
class Garment:
    """An open triangle surface (canonical frame, metres) on the body it was built for."""

    cls: str
    type: str
    params: dict
    vertices: np.ndarray
    faces: np.ndarray
    pose: str = "t_pose"
    notes: list = field(default_factory=list)

    @property
    def boundary_loops(self) -> int:
        return len(mesh_ops.boundary_loops(self.faces))

    def describe(self) -> dict:
        return {"class": self.cls, "type": self.type, "params": self.params, "pose": self.pose}


def params_dict(params) -> dict:
    return {k: (float(v) if isinstance(v, (float, np.floating)) else v) for k, v in asdict(params).items()}


def wrinkle_field(points: np.ndarray, amplitude: float, seed: int, wavelengths=(0.09, 0.22)) -> np.ndarray:
    """Low-frequency bumps (N,) in metres: a few random plane waves whose phases come from `seed`."""
    if amplitude <= 0:
        return np.zeros(len(points))
    rng = np.random.default_rng(seed)
    total = np.zeros(len(points))
    waves = 5
    for _ in range(waves):
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        direction[1] *= 0.4  # folds run mostly around the body, not up it
        wavelength = rng.uniform(*wavelengths)
        total += np.sin(2 * np.pi * (points @ direction) / wavelength + rng.uniform(0, 2 * np.pi))
    return amplitude * total / np.sqrt(waves / 2)


def finish_surface(vertices, faces, keep, smooth_iterations=4):
    """Cut a closed iso-surface along `keep` > 0, keep the main piece, smooth it lightly."""
    vertices, faces = mesh_ops.cut_by_field(vertices, faces, keep)
    vertices, faces = mesh_ops.weld_slivers(vertices, faces)
    vertices, faces = mesh_ops.largest_component(vertices, faces)
    if smooth_iterations:
        vertices, faces = mesh_ops.taubin_smooth(vertices, faces, iterations=smooth_iterations)
    return vertices, faces
