import numpy as np
import pytest

from smplicit_fit.photogrammetry.triangulate import (
    named_points,
    projection_matrices,
    triangulate_joints,
)

WIDTH, HEIGHT = 1500, 2000


def ring_cameras(n_views=12, radius=2.5, focal=2000.0):
    """Cameras (V, 3, 4) on a horizontal ring around the origin (y up), all looking at it, images y down."""
    K = np.array([[focal, 0, WIDTH / 2], [0, focal, HEIGHT / 2], [0, 0, 1.0]])
    rotations, translations = [], []
    for angle in np.linspace(0, 2 * np.pi, n_views, endpoint=False):
        eye = np.array([radius * np.sin(angle), 0.2 * np.cos(3 * angle), radius * np.cos(angle)])
        forward = -eye / np.linalg.norm(eye)
        right = np.cross(forward, [0.0, 1.0, 0.0])
        right /= np.linalg.norm(right)
        down = np.cross(forward, right)
        R = np.stack([right, down, forward])
        rotations.append(R)
        translations.append(-R @ eye)
    return projection_matrices(K, np.array(rotations), np.array(translations))


def project(P, X):
    h = np.einsum("vij,nj->vni", P[:, :, :3], X) + P[:, None, :, 3]
    return h[..., :2] / h[..., 2:]


@pytest.fixture
def scene():
    rng = np.random.default_rng(3)
    X = rng.uniform(-0.4, 0.4, (33, 3)) * [1.0, 2.0, 1.0]
    P = ring_cameras()
    return P, X, rng


def test_projection_matrices_map_world_to_pixels():
    K = np.array([[100.0, 0, 50], [0, 100, 40], [0, 0, 1]])
    P = projection_matrices(K, np.eye(3)[None], np.array([[0.0, 0.0, 2.0]]))
    assert P.shape == (1, 3, 4)
    h = P[0] @ np.array([0.2, -0.2, 0.0, 1.0])
    np.testing.assert_allclose(h[:2] / h[2], [60.0, 30.0])


def test_exact_points_come_back(scene):
    P, X, _ = scene
    result = triangulate_joints(P, project(P, X))
    np.testing.assert_allclose(result.points, X, atol=1e-6)
    assert (result.inlier_views == len(P)).all()
    assert result.reprojection_error_px.max() < 1e-6


def test_outliers_and_noise(scene):
    _, X, rng = scene
    P = ring_cameras(20)
    points2d = project(P, X) + rng.normal(0, 1.0, (len(P), len(X), 2))
    wrong = rng.random(points2d.shape[:2]) < 0.3
    with_outliers = points2d.copy()
    with_outliers[wrong] = rng.uniform([0, 0], [WIDTH, HEIGHT], (int(wrong.sum()), 2))
    result = triangulate_joints(P, with_outliers, threshold_px=5.0)
    error = np.linalg.norm(result.points - X, axis=1)
    assert error.max() < 2e-3, error.max()
    # As good as a fit told which views are right (1 px is about 1.2 mm at 2.5 m here).
    oracle = triangulate_joints(P, np.where(wrong[..., None], np.nan, points2d), threshold_px=50.0)
    assert np.abs(error - np.linalg.norm(oracle.points - X, axis=1)).max() < 5e-4
    correct = (~wrong).sum(axis=0)
    assert (result.inlier_views >= correct - 1).all() and (result.inlier_views <= correct + 1).all()
    assert result.reprojection_error_px.max() < 2.0


def test_weights_and_missing_views(scene):
    P, X, rng = scene
    points2d = project(P, X)
    weights = rng.uniform(0.2, 1.0, points2d.shape[:2])
    points2d[1:, 0] = np.nan  # joint 0 seen in view 0 only
    weights[:, 1] = 0.0
    weights[[2, 7], 1] = 1.0  # joint 1 weighted in two views only
    points2d[:, 2] = np.nan  # joint 2 seen nowhere
    result = triangulate_joints(P, points2d, weights)
    assert np.isnan(result.points[[0, 2]]).all()
    assert result.inlier_views[0] == 0 and np.isnan(result.reprojection_error_px[0])
    assert result.inlier_views[1] == 2
    np.testing.assert_allclose(result.points[1:2], X[1:2], atol=1e-6)
    np.testing.assert_allclose(result.points[3:], X[3:], atol=1e-6)
    assert named_points([f"j{i}" for i in range(len(X))], result).keys() == {f"j{i}" for i in range(len(X))} - {
        "j0",
        "j2",
    }


def test_points_behind_cameras_are_rejected():
    # Two cameras looking along +z from z = 0 and x = +-0.5; a "point" whose images put it behind both.
    K = np.array([[500.0, 0, 320], [0, 500, 240], [0, 0, 1]])
    R = np.stack([np.eye(3), np.eye(3)])
    t = np.array([[0.5, 0.0, 0.0], [-0.5, 0.0, 0.0]])
    P = projection_matrices(K, R, t)
    in_front = np.array([[0.1, 0.2, 3.0]])
    behind = np.array([[0.1, 0.2, -3.0]])
    points2d = np.concatenate([project(P, in_front), project(P, behind)], axis=1)
    result = triangulate_joints(P, points2d)
    np.testing.assert_allclose(result.points[0], in_front[0], atol=1e-9)
    assert np.isnan(result.points[1]).all() and result.inlier_views[1] == 0


def test_many_views_use_random_pairs(scene):
    _, X, rng = scene
    P = ring_cameras(40)
    points2d = project(P, X[:4]) + rng.normal(0, 0.5, (40, 4, 2))
    points2d[::3] = rng.uniform([0, 0], [WIDTH, HEIGHT], points2d[::3].shape)
    first = triangulate_joints(P, points2d, threshold_px=3.0, rng=1)
    again = triangulate_joints(P, points2d, threshold_px=3.0, rng=1)
    np.testing.assert_array_equal(first.points, again.points)
    assert np.linalg.norm(first.points - X[:4], axis=1).max() < 2e-3


def test_bad_shapes_raise():
    P = ring_cameras(3)
    with pytest.raises(ValueError, match="points2d"):
        triangulate_joints(P, np.zeros((2, 5, 2)))
    with pytest.raises(ValueError, match="min_views"):
        triangulate_joints(P, np.zeros((3, 5, 2)), min_views=1)
