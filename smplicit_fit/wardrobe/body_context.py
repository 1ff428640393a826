"""One shaped body in its canonical poses, with the measurements and distance fields garments are built from."""
from dataclasses import dataclass

import numpy as np
import torch
from scipy.spatial import cKDTree

from ..body import JOINT_INDEX, PART_INDEX, BodyModel
from ..body.parts import ARM_PARTS_L, ARM_PARTS_R
from ..geometry.distance import MeshDistance
from .fields import Grid, narrow_band_sdf

ARM_PARTS = ARM_PARTS_L + ARM_PARTS_R


@dataclass
class Landmarks:
    """Heights and positions (metres, canonical frame) read off the posed body."""

    crotch_y: float
    hip_y: float
    waist_y: float
    chest_y: float
    shoulder_y: float
    shoulder_x: float
    neck_y: float
    neck_z: float  # centre of the neck's cross-section
    neck_half_x: float
    neck_half_z: float
    collar_y: float
    head_y: float
    head_z: float
    head_top_y: float
    wrist_x: float
    knee_y: float
    ankle_y: float
    floor_y: float
    front_z: float
    back_z: float


class BodyContext:
    """A body shape with its T-pose and A*-pose meshes; distance grids are computed once and reused."""

    def __init__(self, body: BodyModel, shape: torch.Tensor):
        self.body = body
        self.shape = shape.detach().reshape(1, -1).to(body.dtype)
        self.faces = body.faces
        self.parts = body.part_labels
        self.vertices, self.joints = {}, {}
        with torch.no_grad():
            for kind in ("t_pose", "a_star"):
                out = body.canonical_output(self.shape, kind)
                self.vertices[kind] = out.vertices[0].numpy().astype(np.float64)
                self.joints[kind] = out.joints[0].numpy().astype(np.float64)
        self._grids = {}
        self._distances = {}
        self._trees = {}
        self._landmarks = {}

    def joint(self, name: str, pose: str = "t_pose") -> np.ndarray:
        return self.joints[pose][JOINT_INDEX[name]]

    def distance(self, pose: str) -> MeshDistance:
        if pose not in self._distances:
            self._distances[pose] = MeshDistance(self.vertices[pose], self.faces)
        return self._distances[pose]

    def part_tree(self, pose: str) -> cKDTree:
        if pose not in self._trees:
            self._trees[pose] = cKDTree(self.vertices[pose])
        return self._trees[pose]

    def nearest_part(self, points: np.ndarray, pose: str) -> np.ndarray:
        """Body part (N,) of the nearest body vertex of each point."""
        return self.parts[self.part_tree(pose).query(points, workers=-1)[1]]

    def sdf(self, pose: str, lo, hi, voxel: float) -> Grid:
        """Signed body distance on a grid covering [lo, hi] (snapped to the voxel so boxes share caches)."""
        lo = np.floor(np.asarray(lo) / voxel) * voxel
        hi = np.ceil(np.asarray(hi) / voxel) * voxel
        key = (pose, tuple(np.round(lo, 6)), tuple(np.round(hi, 6)), voxel)
        if key not in self._grids:
            self._grids[key] = narrow_band_sdf(self.distance(pose), lo, hi, voxel)
        return self._grids[key]

    def landmarks(self, pose: str = "t_pose") -> Landmarks:
        if pose not in self._landmarks:
            self._landmarks[pose] = self._measure(pose)
        return self._landmarks[pose]

    def _measure(self, pose: str) -> Landmarks:
        v = self.vertices[pose]
        torso = v[self.parts == PART_INDEX["torso"]]
        midline = torso[np.abs(torso[:, 0]) < 0.025]
        head = v[self.parts == PART_INDEX["head"]]
        feet = v[np.isin(self.parts, [PART_INDEX["foot_l"], PART_INDEX["foot_r"]])]
        j = lambda name: self.joint(name, pose)  # noqa: E731
        trunk = v[(self.parts == PART_INDEX["torso"]) & (np.abs(v[:, 1] - j("spine2")[1]) < 0.1)]
        neck = v[(self.parts == PART_INDEX["neck"]) & (np.abs(v[:, 1] - j("neck")[1]) < 0.025)]
        return Landmarks(
            crotch_y=float(midline[:, 1].min()),
            hip_y=float(j("left_hip")[1]),
            waist_y=float(0.5 * (j("spine1")[1] + j("spine2")[1])),
            chest_y=float(j("spine3")[1]),
            shoulder_y=float(j("left_shoulder")[1]),
            shoulder_x=float(0.5 * (j("left_shoulder")[0] - j("right_shoulder")[0])),
            neck_y=float(j("neck")[1]),
            neck_z=float(0.5 * (neck[:, 2].min() + neck[:, 2].max())),
            neck_half_x=float(0.5 * np.ptp(neck[:, 0])),
            neck_half_z=float(0.5 * np.ptp(neck[:, 2])),
            collar_y=float(j("left_collar")[1]),
            head_y=float(j("head")[1]),
            head_z=float(head[:, 2].mean()),
            head_top_y=float(head[:, 1].max()),
            wrist_x=float(0.5 * (j("left_wrist")[0] - j("right_wrist")[0])),
            knee_y=float(j("left_knee")[1]),
            ankle_y=float(j("left_ankle")[1]),
            floor_y=float(feet[:, 1].min()),
            front_z=float(trunk[:, 2].max()),
            back_z=float(trunk[:, 2].min()),
        )
