"""The outfit's world frame for a photo set: z up, the floor at z = 0, the person at the origin, metres.

Structure from motion leaves an arbitrary similarity. The floor is the dominant plane of the sparse points
below the cameras whose normal agrees with the cameras' up direction (RANSAC plane fit, open3d); the person
stands where the cameras look (the point nearest every optical axis). The scale is set later, from the
subject's height (`with_scale`)."""
from typing import NamedTuple

import numpy as np
import open3d as o3d

from ..geometry.transforms import rotation_between

FLOOR_MAX_TILT_DEG = 30.0  # the floor's normal is within this of the cameras' mean up direction
FLOOR_TRIES = 4  # planes tried, the largest first, before giving up on a floor


class WorldFrame(NamedTuple):
    """X_world = scale * rotation @ X_sfm + translation. floor_found: whether a floor plane was found (else
    the up direction is the cameras' and the floor is put at the person's lowest point later)."""

    scale: float
    rotation: np.ndarray
    translation: np.ndarray
    floor_found: bool

    def apply(self, points: np.ndarray) -> np.ndarray:
        return self.scale * points @ self.rotation.T + self.translation

    def with_scale(self, factor: float, lift: float = 0.0) -> "WorldFrame":
        """The frame scaled by `factor` about the origin, then raised by `lift` (world units after scaling)."""
        return WorldFrame(self.scale * factor, self.rotation, factor * self.translation + np.array([0, 0, lift]),
                          self.floor_found)


    def turned(self, yaw: float) -> "WorldFrame":
        """The frame turned by `yaw` radians about its z axis (through the origin)."""
        turn = yaw_rotation(yaw)
        return WorldFrame(self.scale, turn @ self.rotation, turn @ self.translation, self.floor_found)


def yaw_rotation(yaw: float) -> np.ndarray:
    """The rotation (3, 3) by `yaw` radians about z."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def facing_yaw(joints: dict) -> float | None:
    """The turn about z (radians) after which a person with these world joints (z up) faces -y, as the body
    model's rest pose does; None without both shoulders or both hips. Facing = left x up: a person's left
    is up x facing."""
    lefts = [joints[f"left_{p}"] - joints[f"right_{p}"] for p in ("shoulder", "hip")
             if f"left_{p}" in joints and f"right_{p}" in joints]
    if not lefts:
        return None
    left = np.mean(lefts, axis=0)
    facing = np.cross(left, [0.0, 0.0, 1.0])
    if np.linalg.norm(facing[:2]) < 1e-9:
        return None
    return float(-np.pi / 2 - np.arctan2(facing[1], facing[0]))


def cameras_up(views) -> np.ndarray:
    """The mean up direction (3,) of upright photos: minus each camera's image y axis, in world coordinates."""
    up = -np.mean([view.R[1] for view in views], axis=0)
    return up / np.linalg.norm(up)


def look_point(views) -> np.ndarray:
    """The point (3,) nearest, in least squares, to every camera's optical axis."""
    A, b = np.zeros((3, 3)), np.zeros(3)
    for view in views:
        axis = view.R[2]
        projector = np.eye(3) - np.outer(axis, axis)
        A += projector
        b += projector @ view.center
    return np.linalg.lstsq(A, b, rcond=None)[0]


def level_frame(views, points: np.ndarray, seed: int = 0) -> WorldFrame:
    """The frame (in SfM units) where the floor is z = 0, z points up and the look point is above the origin."""
    up = cameras_up(views)
    target = look_point(views)
    distance = float(np.median([np.linalg.norm(view.center - target) for view in views]))
    floor = _floor_plane(points, up, target, distance, seed)
    floor_found = floor is not None
    if floor_found:
        normal, offset = floor  # normal . x + offset = 0, normal pointing up
        up = normal
    rotation = rotation_between(up, np.array([0.0, 0.0, 1.0]))
    levelled_target = rotation @ target
    floor_z = -offset if floor_found else 0.0  # the floor's height along the new z before translating
    translation = -np.array([levelled_target[0], levelled_target[1], floor_z])
    return WorldFrame(1.0, rotation, translation, floor_found)


def _floor_plane(points, up, target, distance, seed):
    """(unit normal facing up, offset) of the floor, or None."""
    if len(points) < 50:
        return None
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points.astype(np.float64)))
    o3d.utility.random.seed(seed)
    remaining = cloud
    for _ in range(FLOOR_TRIES):
        if len(remaining.points) < 50:
            return None
        plane, inliers = remaining.segment_plane(distance_threshold=0.01 * distance, ransac_n=3,
                                                 num_iterations=1000)
        normal, offset = np.asarray(plane[:3]), float(plane[3])
        scale = np.linalg.norm(normal)
        normal, offset = normal / scale, offset / scale
        if normal @ up < 0:
            normal, offset = -normal, -offset
        below_target = normal @ target + offset > 0.1 * distance
        if np.degrees(np.arccos(np.clip(normal @ up, -1, 1))) < FLOOR_MAX_TILT_DEG and below_target \
                and len(inliers) >= 30:
            return normal, offset
        remaining = remaining.select_by_index(inliers, invert=True)
    return None
