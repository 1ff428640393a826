"""The one interface every body model implements; garments, fitting and posing talk only to it."""
from typing import NamedTuple

import numpy as np
import torch

from ..geometry.transforms import compose_affine, invert_affine
from . import skinning
from .joints import FITTING_JOINTS, JOINT_INDEX
from .prior import PosePrior

POSE_KINDS = ("t_pose", "a_star", "a_pose", "rest")

# Hip opening of the A*-pose (radians, each leg outwards about the forward axis): the original release
# opens SMPL's hips by 0.04; the value is the same here so that pant legs and skirts sit on separated legs.
A_STAR_HIP_ANGLE = 0.04
# Arms lowered from the T-pose for the generic A-pose (radians): a common scanning stance.
A_POSE_SHOULDER_ANGLE = 0.8


class BodyOutput(NamedTuple):
    """Result of a body model's forward pass, all in the canonical frame (metres, y up, facing +z)."""

    vertices: torch.Tensor  # (B, V, 3) posed vertices
    joints: torch.Tensor  # (B, J, 3) posed fitting joints, in FITTING_JOINTS order
    transforms: torch.Tensor  # (B, V, 3, 4) per-vertex skinning maps from the shaped rest pose to this pose


class Rig(NamedTuple):
    """A body as a skeleton and skin weights, the way a glTF or Blender character is built: every vertex is
    sum_b weights[v, b] * world[b] @ inv(bind_world[b]) @ bind_vertices[v], with bones in parent-first order.
    All in the canonical frame (metres, y up, facing +z); `world` carries the translation."""

    bone_names: list  # (N,) the body model's own bone (joint) names, sides as Blender reads them
    parents: list  # (N,) index of each bone's parent, -1 for the root
    bind_world: np.ndarray  # (N, 4, 4) rigid world transforms of the bones in the bind pose
    world: np.ndarray  # (K, N, 4, 4) rigid world transforms of the bones in each of K poses
    weights: np.ndarray  # (V, N) skin weights of the body's vertices, rows summing to 1
    bind_vertices: np.ndarray  # (V, 3) the shaped body in the bind pose: where `forward`'s maps start


class UVLayout(NamedTuple):
    coords: np.ndarray  # (T, 2) texture coordinates in [0, 1], v up
    faces: np.ndarray  # (F, 3) texture-coordinate indices of each mesh face


class BodyModel(torch.nn.Module):
    """Differentiable body: shape (B, S) and pose (B, J, 3) axis-angles relative to the T-pose.

    Subclasses set `name`, `shape_names`, `faces`, `uv`, `part_labels` and implement `forward`.
    """

    name: str
    shape_names: tuple
    bounded_shape = False  # True where every shape parameter lies in [0, 1] (Anny's phenotypes)
    joint_names = FITTING_JOINTS
    faces: np.ndarray
    uv: UVLayout
    part_labels: np.ndarray

    def __init__(self):
        super().__init__()
        self.prior = PosePrior()

    # --- to implement -------------------------------------------------------------------------------------
    def forward(self, shape: torch.Tensor, pose: torch.Tensor, transl: torch.Tensor | None = None) -> BodyOutput:
        """The posed body, canonical frame, metres: shape (B, S) and pose (B, J, 3) axis-angles relative to the
        T-pose in FITTING_JOINTS order (a batch of 1 broadcasts against the other), transl (B, 3) added last.
        Differentiable in all three."""
        raise NotImplementedError

    def default_shape(self, batch: int = 1) -> torch.Tensor:
        raise NotImplementedError

    def rest_pose(self, shape: torch.Tensor) -> torch.Tensor:
        """The model's own rest pose as a pose (B, J, 3); zeros where the rest pose is the T-pose."""
        return self.zero_pose(shape.shape[0])

    def rig(self, shape: torch.Tensor, poses: torch.Tensor, transl: torch.Tensor | None = None) -> Rig:
        """The shaped body (1, S) as a skeleton, posed in each of poses (K, J, 3) with transl (1, 3): what a
        rigged avatar file holds. It is bound where `forward`'s per-vertex maps start (BodyOutput.transforms),
        so that a surface unposed with those maps is in the bind pose; the first pose is reproduced exactly."""
        raise NotImplementedError

    # --- shared -------------------------------------------------------------------------------------------
    @property
    def num_vertices(self) -> int:
        return int(self.part_labels.shape[0])

    @property
    def dtype(self) -> torch.dtype:
        return self.prior.lower.dtype

    def zero_pose(self, batch: int = 1) -> torch.Tensor:
        return torch.zeros(batch, len(FITTING_JOINTS), 3, dtype=self.dtype)

    def shape_from_dict(self, values: dict[str, float]) -> torch.Tensor:
        """Shape (1, S) from named values; unnamed ones keep their default."""
        unknown = set(values) - set(self.shape_names)
        if unknown:
            raise ValueError(f"unknown shape parameter(s) {sorted(unknown)}; this body has {list(self.shape_names)}")
        shape = self.default_shape(1).clone()
        for key, value in values.items():
            shape[0, self.shape_names.index(key)] = float(value)
        return shape

    def pose_preset(self, kind: str, shape: torch.Tensor) -> torch.Tensor:
        """Named poses (B, J, 3): 't_pose', 'a_star' (T-pose, hips opened), 'a_pose' (arms lowered), 'rest'."""
        batch = shape.shape[0]
        if kind == "rest":
            return self.rest_pose(shape)
        pose = self.zero_pose(batch).to(shape)
        if kind == "t_pose":
            return pose
        if kind == "a_star":
            pose[:, JOINT_INDEX["left_hip"], 2] = A_STAR_HIP_ANGLE
            pose[:, JOINT_INDEX["right_hip"], 2] = -A_STAR_HIP_ANGLE
            return pose
        if kind == "a_pose":
            pose[:, JOINT_INDEX["left_shoulder"], 2] = -A_POSE_SHOULDER_ANGLE
            pose[:, JOINT_INDEX["right_shoulder"], 2] = A_POSE_SHOULDER_ANGLE
            return pose
        raise ValueError(f"unknown pose kind {kind!r}; expected one of {POSE_KINDS}")

    def canonical_output(self, shape: torch.Tensor, kind: str = "t_pose") -> BodyOutput:
        return self.forward(shape, self.pose_preset(kind, shape))

    def canonical(self, shape: torch.Tensor, kind: str = "t_pose") -> torch.Tensor:
        """Vertices (B, V, 3) of the shaped body in a canonical pose: 't_pose' or 'a_star'."""
        return self.canonical_output(shape, kind).vertices

    def posed_and_canonical(self, shape, pose, transl, kinds):
        """forward(shape, pose, transl) and canonical_output(shape, kind) for each of `kinds`, as one batch: the
        shape's own part of the model (Anny: blend shapes, rest skeleton, T-pose frames) is computed once."""
        if shape.shape[0] != 1 or pose.shape[0] != 1:
            return self.forward(shape, pose, transl), {kind: self.canonical_output(shape, kind) for kind in kinds}
        poses = torch.cat([pose.to(self.dtype)] + [self.pose_preset(kind, shape).to(self.dtype) for kind in kinds])
        shift = torch.zeros(len(poses), 3, dtype=self.dtype)
        if transl is not None:
            shift = torch.cat([transl.to(self.dtype).reshape(1, 3), shift[1:]])
        out = self.forward(shape, poses, shift)
        parts = [BodyOutput(*(t[i : i + 1] for t in out)) for i in range(len(poses))]
        return parts[0], dict(zip(kinds, parts[1:]))

    def _canonical_to_posed(self, shape, pose, transl, kind, posed=None, canonical=None):
        canonical = self.canonical_output(shape, kind) if canonical is None else canonical
        posed = self.forward(shape, pose, transl) if posed is None else posed
        maps = compose_affine(posed.transforms, invert_affine(canonical.transforms))
        return canonical, posed, maps

    def pose_maps(self, shape, pose, transl=None, kind: str = "t_pose"):
        """(canonical vertices (B, V, 3), per-vertex maps canonical pose `kind` -> posed (B, V, 3, 4))."""
        canonical, _, maps = self._canonical_to_posed(shape, pose, transl, kind)
        return canonical.vertices, maps

    def pose_points(self, points_canonical, shape, pose, transl=None, kind: str = "t_pose"):
        """Points (B, N, 3) on or near the body in the canonical pose `kind` -> the posed body's frame.

        Each point follows the skinning of its nearest canonical body vertex; differentiable in shape and pose.
        """
        canonical, _, maps = self._canonical_to_posed(shape, pose, transl, kind)
        return skinning.pose_with_nearest_vertex(points_canonical, canonical.vertices, maps)

    def surface_pose_maps(self, vertices: np.ndarray, faces: np.ndarray, shape, pose, transl=None,
                          kind: str = "t_pose") -> np.ndarray:
        """Maps (V, 3, 4) that pose a canonical surface (a garment) from the canonical pose `kind`: each
        vertex its nearest body vertex's, blended where that would tear the surface (`skinning.surface_pose_maps`)."""
        with torch.no_grad():
            canonical, maps = self.pose_maps(shape, pose, transl, kind)
        return skinning.surface_pose_maps(canonical[0], maps[0], vertices, faces)

    def unpose_points(self, points_posed, shape, pose, transl=None, kind: str = "t_pose", posed=None, canonical=None,
                      posed_inverse=None):
        """Inverse of `pose_points`: posed points (B, N, 3) -> the canonical pose `kind`. posed, canonical: this
        body's forward(shape, pose, transl) and canonical_output(shape, kind), and posed_inverse:
        invert_affine(posed.transforms), where the caller has them already (one inversion serves every kind).

        The maps back, C P^-1 per vertex (P: rest -> posed, C: rest -> canonical), take one batched inversion of
        the posed body's maps, not two (of C, then of P C^-1): a step that unposes for two canonical poses
        inverts 13k matrices once instead of four times, and back-propagates through one inversion."""
        canonical = self.canonical_output(shape, kind) if canonical is None else canonical
        posed = self.forward(shape, pose, transl) if posed is None else posed
        inverse = invert_affine(posed.transforms) if posed_inverse is None else posed_inverse
        to_canonical = compose_affine(canonical.transforms, inverse)
        return skinning.unpose_with_nearest_vertex(points_posed, canonical.vertices, posed.vertices, to_canonical)
