"""Rotations and rigid transforms, and the library's one canonical frame.

Canonical frame (every array the library hands out): metres, y up, the body facing +z, its left side
towards +x. This is the frame of SMPL-family files, so they need no conversion; Anny is built z-up
facing -y and is rotated once, inside its body model. A scan's own frame is reached by one 4x4 similarity
transform (`Scan.to_source`), applied with `apply_transform` at the edges only.
"""
import numpy as np
import torch

# A half turn about x: a person upside down in the frame (y and z negated).
HALF_TURN_X = np.diag([1.0, -1.0, -1.0])

AXES = {"+x": (0, 1.0), "-x": (0, -1.0), "+y": (1, 1.0), "-y": (1, -1.0), "+z": (2, 1.0), "-z": (2, -1.0)}


def up_axis_rotation(up: str) -> np.ndarray:
    """Rotation (3, 3) taking a frame whose up axis is `up` ('+x', '-y', ...) to one with +y up.

    The forward direction is not known from the up axis alone; the fitter resolves yaw itself.
    """
    if up not in AXES:
        raise ValueError(f"up axis must be one of {sorted(AXES)}, got {up!r}")
    axis, sign = AXES[up]
    source_up = np.zeros(3)
    source_up[axis] = sign
    return rotation_between(source_up, np.array([0.0, 1.0, 0.0]))


def rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Smallest rotation (3, 3) taking unit vector a to unit vector b (a half turn about x or z if opposite)."""
    a = np.asarray(a, float) / np.linalg.norm(a)
    b = np.asarray(b, float) / np.linalg.norm(b)
    v = np.cross(a, b)
    c = float(np.dot(a, b))
    if c < -1 + 1e-9:
        helper = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
        axis = np.cross(a, helper)
        axis /= np.linalg.norm(axis)
        return 2.0 * np.outer(axis, axis) - np.eye(3)
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + vx + vx @ vx / (1.0 + c)


def rotation_between_torch(a: torch.Tensor, b: torch.Tensor, eps: float = 1e-9) -> torch.Tensor:
    """Differentiable smallest rotations (..., 3, 3) taking directions a (..., 3) to b (..., 3).

    Used for the shape-dependent T-pose, where a and b are never opposite.
    """
    a = a / a.norm(dim=-1, keepdim=True).clamp_min(eps)
    b = b / b.norm(dim=-1, keepdim=True).clamp_min(eps)
    v = torch.linalg.cross(a, b)
    c = (a * b).sum(-1)
    zero = torch.zeros_like(c)
    vx = torch.stack(
        [
            torch.stack([zero, -v[..., 2], v[..., 1]], -1),
            torch.stack([v[..., 2], zero, -v[..., 0]], -1),
            torch.stack([-v[..., 1], v[..., 0], zero], -1),
        ],
        -2,
    )
    eye = torch.eye(3, dtype=a.dtype, device=a.device).expand(vx.shape)
    return eye + vx + vx @ vx / (1.0 + c)[..., None, None].clamp_min(eps)


def apply_transform(matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Points (N, 3) through a 4x4 homogeneous transform (rotation, scale, translation)."""
    matrix = np.asarray(matrix, np.float64)
    return np.asarray(points) @ matrix[:3, :3].T + matrix[:3, 3]


def rotate_about(points, rotation, centre):
    """Points (..., 3) turned by a 3x3 rotation about `centre` (3,): R (p - c) + c; numpy arrays or tensors."""
    return (points - centre) @ rotation.T + centre


def homogeneous(rotation: np.ndarray, translation=(0.0, 0.0, 0.0)) -> np.ndarray:
    """The 4x4 transform of a 3x3 rotation (or rotation-and-scale) and a translation (3,)."""
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    matrix[:3, 3] = translation
    return matrix


# Affine maps as (..., 3, 4) [linear | translation], torch tensors (apply_affine takes numpy arrays too).
def invert_affine(transforms: torch.Tensor) -> torch.Tensor:
    """Inverse of affine maps (..., 3, 4); blended skinning transforms are not rigid, so a full inverse."""
    linear_inv = torch.linalg.inv(transforms[..., :3])
    return torch.cat([linear_inv, -(linear_inv @ transforms[..., 3:])], dim=-1)


def compose_affine(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """a after b, both (..., 3, 4)."""
    return torch.cat([a[..., :3] @ b[..., :3], a[..., :3] @ b[..., 3:] + a[..., 3:]], dim=-1)


def apply_affine(transforms: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """Apply per-point maps (..., 3, 4) to points (..., 3): tensors, or numpy arrays alike."""
    return (transforms[..., :3] @ points[..., None])[..., 0] + transforms[..., 3]


def similarity_transform(source: np.ndarray, target: np.ndarray) -> tuple:
    """(scale, R (3, 3), t (3,)) minimising |scale R source + t - target|^2 over paired points (N, 3) (Umeyama
    1991, Eq. 40-42): how one reconstruction's frame maps onto another's, e.g. cameras onto the true ones."""
    mu_s, mu_t = source.mean(0), target.mean(0)
    a, b = source - mu_s, target - mu_t
    U, S, Vt = np.linalg.svd(b.T @ a / len(a))
    D = np.eye(3)
    D[2, 2] = np.sign(np.linalg.det(U @ Vt))
    R = U @ D @ Vt
    scale = float((S * np.diag(D)).sum() / a.var(0).sum())
    return scale, R, mu_t - scale * R @ mu_s
