"""Robust multi-view triangulation of 2D joints: RANSAC over pairs of views, then a weighted refit on the inliers.

Linear triangulation (DLT) follows Hartley & Zisserman, "Multiple View Geometry in Computer Vision" (2nd ed.),
§12.2; the refit divides each view's equations by the point's depth so that the algebraic error it minimises
approaches the reprojection error in pixels (the iterative linear method of Hartley & Sturm 1997, "Triangulation",
§5.1). A point is in front of a camera when its depth (H&Z Eq. 6.15) is positive. The hypothesis with the most
inliers wins; ties go to the lower truncated squared error (MSAC: Torr & Zisserman 2000, Eq. 7).

Projections are P = K [R | t], mapping homogeneous world points to pixels (x right, y down); the triangulated
points are in the same world frame and units as the cameras' translations.
"""
from typing import NamedTuple

import numpy as np

# MediaPipe landmarks are off by about 1-2% of the image height (10-25 px at 1152 px, on a person filling most of
# it); 16 px suits photos of about 800-1200 px. Scale it with the image size.
DEFAULT_THRESHOLD_PX = 16.0
# Above this many pairs of views, a random subset of this size is tried (all pairs up to 25 views).
MAX_PAIRS = 300
REFIT_ROUNDS = 4
_MIN_DEPTH = 1e-9


class TriangulatedJoints(NamedTuple):
    """points (J, 3) world frame (NaN where not triangulated); inlier_views (J,) int: the views that agree with
    each point (0 where NaN); reprojection_error_px (J,): root mean square over those views (NaN where NaN)."""

    points: np.ndarray
    inlier_views: np.ndarray
    reprojection_error_px: np.ndarray


def projection_matrices(K: np.ndarray, R: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Camera matrices P = K [R | t] (V, 3, 4) from intrinsics K (3, 3) or (V, 3, 3), world-to-camera rotations
    R (V, 3, 3) and translations t (V, 3) (x_camera = R x_world + t)."""
    R = np.asarray(R, dtype=np.float64)
    t = np.asarray(t, dtype=np.float64)
    if R.ndim == 2:
        R, t = R[None], t.reshape(1, 3)
    K = np.broadcast_to(np.asarray(K, dtype=np.float64), (len(R), 3, 3))
    if R.shape[1:] != (3, 3) or t.shape != (len(R), 3):
        raise ValueError(f"expected R (V, 3, 3) and t (V, 3), got {R.shape} and {t.shape}")
    return K @ np.concatenate([R, t[:, :, None]], axis=2)


def _depths(projections: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Depths (..., V) of points (..., 3) in front of cameras (V, 3, 4): positive in front (H&Z Eq. 6.15)."""
    M = projections[:, :, :3]
    sign = np.sign(np.linalg.det(M))
    scale = np.linalg.norm(M[:, 2], axis=1)
    w = np.einsum("vk,...k->...v", projections[:, 2, :3], points) + projections[:, 2, 3]
    return sign * w / scale


def _project(projections: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Pixels (..., V, 2) of points (..., 3) in cameras (V, 3, 4)."""
    h = np.einsum("vij,...j->...vi", projections[:, :, :3], points) + projections[:, :, 3]
    with np.errstate(divide="ignore", invalid="ignore"):
        return h[..., :2] / h[..., 2:]


def _dlt(projections: np.ndarray, points2d: np.ndarray, row_weights: np.ndarray) -> np.ndarray:
    """Linear triangulation (H&Z §12.2) of a batch: projections (..., N, 3, 4), points2d (..., N, 2), row_weights
    (..., N) -> points (..., 3); NaN where the solution is at infinity."""
    x = points2d[..., 0:1]
    y = points2d[..., 1:2]
    rows = np.concatenate(
        [x * projections[..., 2, :] - projections[..., 0, :], y * projections[..., 2, :] - projections[..., 1, :]],
        axis=-2,
    )  # (..., 2N, 4): both equations of view 0, then ... (order does not matter)
    rows = rows * np.concatenate([row_weights, row_weights], axis=-1)[..., None]
    _, _, vt = np.linalg.svd(rows)
    homogeneous = vt[..., -1, :]
    w = homogeneous[..., 3:]
    with np.errstate(divide="ignore", invalid="ignore"):
        points = homogeneous[..., :3] / w
    return np.where(np.abs(w) > 1e-12 * np.abs(homogeneous).max(axis=-1, keepdims=True), points, np.nan)


def _refit(projections, points2d, weights, point):
    """Weighted DLT with each view's rows divided by its depth (Hartley & Sturm §5.1), from a first guess."""
    row_scale = np.linalg.norm(projections[:, 2, :3], axis=1)
    for _ in range(3):
        depth = np.abs(_depths(projections, point)) * row_scale
        refined = _dlt(projections, points2d, np.sqrt(weights) / np.maximum(depth, _MIN_DEPTH))
        if not np.isfinite(refined).all():
            break
        point = refined
    return point


def _errors(projections, points2d, point):
    """Reprojection errors (..., V) in pixels of point(s) (..., 3), inf behind a camera or where undefined."""
    errors = np.linalg.norm(_project(projections, point) - points2d, axis=-1)
    errors = np.where(_depths(projections, point) > 0, errors, np.inf)
    return np.where(np.isfinite(errors), errors, np.inf)


def _triangulate_one(projections, points2d, weights, min_views, threshold_px, rng):
    """(point (3,), inlier views (V,) bool) of one joint seen in V views (all observed, weights > 0)."""
    n = len(projections)
    first, second = np.triu_indices(n, k=1)
    if len(first) > MAX_PAIRS:
        pick = rng.choice(len(first), MAX_PAIRS, replace=False)
        first, second = first[pick], second[pick]
    pairs = np.stack([first, second], axis=1)  # (P, 2)
    candidates = _dlt(projections[pairs], points2d[pairs], np.ones(pairs.shape))  # (P, 3)
    errors = _errors(projections, points2d, candidates)  # (P, V)
    in_pair = np.take_along_axis(errors, pairs, axis=1)
    valid = np.isfinite(candidates).all(axis=1) & (in_pair < threshold_px).all(axis=1)
    if not valid.any():
        return None, np.zeros(n, dtype=bool)
    inliers = errors < threshold_px
    count = np.where(valid, inliers.sum(axis=1), -1)
    cost = np.minimum(errors, threshold_px) ** 2 @ np.ones(n)
    best = np.lexsort((cost, -count))[0]
    point, best_inliers = candidates[best], inliers[best]
    for _ in range(REFIT_ROUNDS):
        refined = _refit(projections[best_inliers], points2d[best_inliers], weights[best_inliers], point)
        refined_inliers = _errors(projections, points2d, refined) < threshold_px
        if refined_inliers.sum() < best_inliers.sum():
            break  # the refit drifted from the consensus: keep the last point that all of it agreed with
        point = refined
        if (refined_inliers == best_inliers).all():
            break
        best_inliers = refined_inliers
    best_inliers = _errors(projections, points2d, point) < threshold_px
    if best_inliers.sum() < min_views:
        return None, np.zeros(n, dtype=bool)
    return point, best_inliers


def triangulate_joints(
    projections: np.ndarray,
    points2d: np.ndarray,
    weights: np.ndarray | None = None,
    min_views: int = 2,
    threshold_px: float = DEFAULT_THRESHOLD_PX,
    rng: np.random.Generator | int | None = 0,
) -> TriangulatedJoints:
    """Triangulate J joints seen in V views, robust to wrong detections.

    projections (V, 3, 4) world -> pixel; points2d (V, J, 2) pixels, NaN where a view has no detection;
    weights (V, J) confidences >= 0 (0: missing; None: all 1) weighting each view's squared error in the
    refit; min_views: the fewest agreeing views for a point; threshold_px: the reprojection error (pixels)
    under which a view agrees; rng: a Generator or seed, only used with more than MAX_PAIRS pairs of views.

    Per joint, every pair of views (or MAX_PAIRS random pairs) gives a candidate point by DLT; the candidate
    in front of both its cameras that the most views see within threshold_px (and in front of them) wins and
    is refitted on those views by weighted DLT, which is repeated while the set of agreeing views changes.
    """
    projections = np.asarray(projections, dtype=np.float64)
    points2d = np.asarray(points2d, dtype=np.float64)
    if projections.ndim != 3 or projections.shape[1:] != (3, 4):
        raise ValueError(f"expected projections (V, 3, 4), got {projections.shape}")
    if points2d.ndim != 3 or points2d.shape[0] != len(projections) or points2d.shape[2] != 2:
        raise ValueError(f"expected points2d (V, J, 2) with V = {len(projections)}, got {points2d.shape}")
    weights = np.ones(points2d.shape[:2]) if weights is None else np.asarray(weights, dtype=np.float64)
    if weights.shape != points2d.shape[:2]:
        raise ValueError(f"expected weights (V, J) = {points2d.shape[:2]}, got {weights.shape}")
    if min_views < 2:
        raise ValueError(f"min_views must be at least 2, got {min_views}")
    if not threshold_px > 0:
        raise ValueError(f"threshold_px must be positive, got {threshold_px}")
    rng = np.random.default_rng(rng)

    n_joints = points2d.shape[1]
    points = np.full((n_joints, 3), np.nan)
    inlier_views = np.zeros(n_joints, dtype=np.int64)
    errors = np.full(n_joints, np.nan)
    observed = np.isfinite(points2d).all(axis=2) & np.isfinite(weights) & (weights > 0)
    for j in range(n_joints):
        views = np.flatnonzero(observed[:, j])
        if len(views) < min_views:
            continue
        point, inliers = _triangulate_one(
            projections[views], points2d[views, j], weights[views, j], min_views, threshold_px, rng
        )
        if point is None:
            continue
        points[j] = point
        inlier_views[j] = int(inliers.sum())
        residuals = _errors(projections[views[inliers]], points2d[views[inliers], j], point)
        errors[j] = float(np.sqrt(np.mean(residuals**2)))
    return TriangulatedJoints(points, inlier_views, errors)


def named_points(names, triangulated: TriangulatedJoints) -> dict:
    """{name: [x, y, z]} of the triangulated points (NaN ones left out): the joints file format that
    smplicit_fit.fitting.inputs.read_joints reads, in the cameras' world frame."""
    return {
        name: [float(v) for v in point]
        for name, point in zip(names, triangulated.points)
        if np.isfinite(point).all()
    }
