"""Global placement on the shipped example scan: which way the person faces, and what they stand on."""
import dataclasses
import os

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from smplicit_fit.fitting.fit import without_support
from smplicit_fit.fitting.global_init import global_fit
from smplicit_fit.fitting.support import support_top
from smplicit_fit.fitting.target import ScanTarget
from smplicit_fit.scans import read_scan

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "examples", "scan.ply")


@pytest.fixture(scope="module")
def example():
    return read_scan(EXAMPLE)


def _slab(points: np.ndarray, height: float, rng) -> np.ndarray:
    """Surface points of a 0.8 m x 0.8 m block of `height` under the scan's feet, its top where the soles are."""
    floor = points[:, 1].min()
    centre = np.median(points[:, [0, 2]], axis=0)
    top = rng.uniform(-0.4, 0.4, (4000, 2)) + centre
    sides = rng.uniform(-0.4, 0.4, (3000, 2)) + centre
    side = rng.integers(0, 4, 3000)
    sides[side == 0, 0], sides[side == 1, 0] = centre[0] - 0.4, centre[0] + 0.4
    sides[side == 2, 1], sides[side == 3, 1] = centre[1] - 0.4, centre[1] + 0.4
    return np.concatenate([
        np.column_stack([top[:, 0], np.full(4000, floor), top[:, 1]]),
        np.column_stack([sides[:, 0], floor - rng.uniform(0, height, 3000), sides[:, 1]]),
    ])


def test_a_person_alone_stands_on_no_support(example):
    assert support_top(example.points) is None


@pytest.mark.parametrize("height", [0.06, 0.15, 0.3])
def test_a_pedestal_is_found_at_its_top(example, height):
    rng = np.random.default_rng(3)
    floor = example.points[:, 1].min()
    points = np.concatenate([example.points, _slab(example.points, height, rng)])
    top = support_top(points)
    assert top is not None and -0.001 <= top - floor <= 0.011  # the cut above it keeps the soles


def test_pedestal_points_are_left_out_and_reported(example):
    rng = np.random.default_rng(4)
    slab = _slab(example.points, 0.15, rng)
    points = np.concatenate([example.points, slab])
    labels = np.concatenate([example.labels, np.zeros(len(slab), np.uint8)])
    scan = dataclasses.replace(example, points=points, normals=None, faces=None, labels=labels, colors=None)
    target = ScanTarget.from_scan(scan, len(points), 0)
    notes = []
    kept, support = without_support(scan, target, notes)
    assert support[len(example.points):].mean() > 0.95  # the slab's vertices
    assert support[: len(example.points)].mean() < 0.01  # hardly any of the person's
    assert len(kept.points) < len(points) - 0.95 * len(slab)
    assert len(notes) == 1 and "support" in notes[0]


@pytest.mark.parametrize("yaw,upside_down", [(0.0, False), (np.pi, False), (0.5 * np.pi, True), (2.66, True)])
def test_placement_faces_the_way_the_toes_point(anny_body, example, yaw, upside_down):
    """Front and back give nearly the same silhouette; the placement must still face the way the scan does,
    also when the file has the person upside down."""
    turn = Rotation.from_rotvec([0.0, yaw, 0.0]) * (Rotation.from_rotvec([np.pi, 0.0, 0.0]) if upside_down else Rotation.identity())
    points = turn.apply(example.points)
    fit = global_fit(anny_body, points, starts=12, evaluations=40)
    facing = Rotation.from_rotvec(fit.orientation).apply([0.0, 0.0, 1.0])
    expected = turn.apply([0.0, 0.0, 1.0])
    assert fit.flipped == upside_down
    assert facing @ expected > np.cos(np.radians(35))
    # Soles on the scan's floor: the body is neither shrunk nor floated into the middle of the scan.
    pose = torch.as_tensor(fit.pose)[None].clone()
    pose[0, 0] = torch.as_tensor(fit.orientation)
    with torch.no_grad():
        vertices = anny_body.forward(torch.as_tensor(fit.shape)[None], pose).vertices[0].numpy() + fit.translation
    soles = (vertices[:, 1].max() - points[:, 1].max()) if upside_down else (vertices[:, 1].min() - points[:, 1].min())
    assert abs(soles) < 0.05
    assert abs(np.ptp(vertices[:, 1]) - np.ptp(points[:, 1])) < 0.12
